swell_add_plugin(eos
  SOURCES tait_equation_of_state.cpp linear_equation_of_state.cpp register_eos.cpp
  PROVIDES eos:tait eos:linear)
