// The Wendland C2 kernel (plugin type "wendland_c2").
#pragma once

#include <swell/swell.hpp>

namespace swell::plugins {

class WendlandC2Kernel final : public Kernel {
  public:
    static constexpr const char* type_name = "wendland_c2";
    static constexpr const char* summary = "Wendland C2 kernel; support 2h, no pairing instability";
    static std::vector<ParameterSpec> parameters();
    WendlandC2Kernel(const Parameters&, const PluginContext& context);

    double support() const override { return 2.0; }
    double value(double q) const override;
    double derivative(double q) const override;

  private:
    int dimension_;
    double alpha_;
};

}  // namespace swell::plugins
