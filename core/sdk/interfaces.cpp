// Out-of-line destructors: the key functions that make the core the one home
// of these classes' vtables and type information, so that dynamic_cast and
// exceptions work across plugin libraries loaded with RTLD_LOCAL.
#include "swell/boundary_condition.hpp"
#include "swell/controller.hpp"
#include "swell/equation_of_state.hpp"
#include "swell/kernel.hpp"
#include "swell/registrar.hpp"
#include "swell/rigid_integrator.hpp"

namespace swell {
PluginObject::~PluginObject() = default;
Registrar::~Registrar() = default;
Kernel::~Kernel() = default;
EquationOfState::~EquationOfState() = default;
BoundaryCondition::~BoundaryCondition() = default;
RigidIntegrator::~RigidIntegrator() = default;
Controller::~Controller() = default;
}  // namespace swell
