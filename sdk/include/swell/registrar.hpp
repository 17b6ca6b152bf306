// How a plugin library makes its types known to the core.
//
// Inside SWELL_PLUGIN (abi.hpp) a library calls registrar.add<T>() once per
// type. T derives from one category interface (Kernel, EquationOfState, ...)
// and provides:
//   static constexpr const char* type_name = "tait";        // the name scenes use
//   static constexpr const char* summary = "Tait equation of state ...";
//   static std::vector<ParameterSpec> parameters();
//   T(const Parameters&, const PluginContext&);              // may throw to refuse
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "swell/parameters.hpp"
#include "swell/plugin_object.hpp"

namespace swell {

using Factory =
    std::function<std::unique_ptr<PluginObject>(const Parameters&, const PluginContext&)>;

struct TypeInfo {
    std::string category;  // "kernel", "eos", "boundary", "rigid_integrator", "controller"
    std::string name;      // "cubic_spline"
    std::string summary;   // one line for listings
    std::vector<ParameterSpec> parameters;
    Factory factory;
};

class Registrar {
  public:
    virtual ~Registrar();
    virtual void add_type(TypeInfo info) = 0;

    template <class T>
    void add() {
        add_type(TypeInfo{T::category_name, T::type_name, T::summary, T::parameters(),
                          [](const Parameters& p, const PluginContext& c) {
                              return std::unique_ptr<PluginObject>(std::make_unique<T>(p, c));
                          }});
    }
};

}  // namespace swell
