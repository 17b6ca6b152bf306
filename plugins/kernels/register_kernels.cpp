// The library's one entry point: every type it provides, registered explicitly.
#include "cubic_spline_kernel.hpp"
#include "wendland_c2_kernel.hpp"

SWELL_PLUGIN("kernels", "1.0") {
    registrar.add<swell::plugins::CubicSplineKernel>();
    registrar.add<swell::plugins::WendlandC2Kernel>();
}
