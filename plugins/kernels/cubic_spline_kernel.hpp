// The cubic spline kernel (plugin type "cubic_spline").
#pragma once

#include <swell/swell.hpp>

namespace swell::plugins {

class CubicSplineKernel final : public Kernel {
  public:
    static constexpr const char* type_name = "cubic_spline";
    static constexpr const char* summary =
        "cubic spline (M4) kernel of the paper, eq. (7); support 2h";
    static std::vector<ParameterSpec> parameters();
    CubicSplineKernel(const Parameters&, const PluginContext& context);

    double support() const override { return 2.0; }
    double value(double q) const override;
    double derivative(double q) const override;

  private:
    double alpha_;  // a_n / 6
};

}  // namespace swell::plugins
