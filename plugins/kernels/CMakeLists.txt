swell_add_plugin(kernels
  SOURCES cubic_spline_kernel.cpp wendland_c2_kernel.cpp register_kernels.cpp
  PROVIDES kernel:cubic_spline kernel:wendland_c2)
