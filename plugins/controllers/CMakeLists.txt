swell_add_plugin(controllers
  SOURCES surfer_feet.cpp ode_inclination_controller.cpp fixed_force_controller.cpp register_controllers.cpp
  PROVIDES controller:ode_inclination controller:none)
