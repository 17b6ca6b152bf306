swell_add_plugin(boundaries
  SOURCES periodic_boundary.cpp register_boundaries.cpp
  PROVIDES boundary:periodic)
