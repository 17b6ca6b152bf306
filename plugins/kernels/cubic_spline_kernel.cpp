// The cubic spline (M4) kernel of Monaghan & Lattanzio (1985), as written in
// the paper (eq. 7): support 2h, normalisation 1, 15/(7 pi), 3/(2 pi) for 1, 2, 3 dimensions.
#include <cmath>
#include <stdexcept>

#include "cubic_spline_kernel.hpp"

namespace swell::plugins {

namespace {
double cubic_spline_normalisation(int dimension) {
    switch (dimension) {
        case 1:
            return 1.0;
        case 2:
            return 15.0 / (7.0 * M_PI);
        case 3:
            return 3.0 / (2.0 * M_PI);
    }
    throw std::invalid_argument(
        "the cubic spline kernel is defined for 1, 2 or 3 dimensions, not " +
        std::to_string(dimension));
}
}  // namespace

CubicSplineKernel::CubicSplineKernel(const Parameters&, const PluginContext& context)
    : alpha_(cubic_spline_normalisation(context.dimension) / 6.0) {}

std::vector<ParameterSpec> CubicSplineKernel::parameters() {
    return {};
}

double CubicSplineKernel::value(double q) const {
    if (q >= 2.0)
        return 0.0;
    const double a = 2.0 - q;
    if (q >= 1.0)
        return alpha_ * a * a * a;
    const double b = 1.0 - q;
    return alpha_ * (a * a * a - 4.0 * b * b * b);
}

double CubicSplineKernel::derivative(double q) const {
    if (q >= 2.0)
        return 0.0;
    const double a = 2.0 - q;
    if (q >= 1.0)
        return -3.0 * alpha_ * a * a;
    const double b = 1.0 - q;
    return alpha_ * (-3.0 * a * a + 12.0 * b * b);
}

}  // namespace swell::plugins
