swell_add_plugin(boundaries
  SOURCES periodic_boundary.cpp inflow_boundary.cpp free_boundary.cpp wall_patch.cpp drain_boundary.cpp
          piston_wavemaker.cpp damping_zone.cpp domain_face.cpp register_boundaries.cpp
  PROVIDES boundary:periodic boundary:inflow boundary:free boundary:wall_patch boundary:drain
           boundary:piston_wavemaker boundary:damping_zone)
