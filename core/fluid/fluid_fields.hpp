// Names of the particle fields the fluid phases declare. A scene without
// fluid declares none of them.
#pragma once

namespace swell::field {
constexpr const char* position = "position";
constexpr const char* velocity = "velocity";            // u(t), the full-step velocity
constexpr const char* velocity_half = "velocity_half";  // u(t - tau/2)
constexpr const char* acceleration = "acceleration";    // du/dt(t)
constexpr const char* density = "density";              // rho(t)
constexpr const char* density_rate = "density_rate";    // drho/dt(t)
constexpr const char* pressure = "pressure";
constexpr const char* mass = "mass";
}  // namespace swell::field
