// The Wendland C2 kernel (Wendland 1995; Dehnen & Aly 2012 normalisation),
// support 2h: psi(q) = a_n (1 - q/2)^4 (2q + 1) in 2 and 3 dimensions and
// a_1 (1 - q/2)^3 (1.5 q + 1) in 1 dimension.
#include <cmath>
#include <stdexcept>

#include "wendland_c2_kernel.hpp"

namespace swell::plugins {

WendlandC2Kernel::WendlandC2Kernel(const Parameters&, const PluginContext& context)
    : dimension_(context.dimension) {
    switch (dimension_) {
        case 1:
            alpha_ = 5.0 / 8.0;
            break;
        case 2:
            alpha_ = 7.0 / (4.0 * M_PI);
            break;
        case 3:
            alpha_ = 21.0 / (16.0 * M_PI);
            break;
        default:
            throw std::invalid_argument(
                "the Wendland C2 kernel is defined for 1, 2 or 3 dimensions, not " +
                std::to_string(dimension_));
    }
}

std::vector<ParameterSpec> WendlandC2Kernel::parameters() {
    return {};
}

double WendlandC2Kernel::value(double q) const {
    if (q >= 2.0)
        return 0.0;
    const double s = 1.0 - 0.5 * q;
    if (dimension_ == 1)
        return alpha_ * s * s * s * (1.5 * q + 1.0);
    return alpha_ * s * s * s * s * (2.0 * q + 1.0);
}

double WendlandC2Kernel::derivative(double q) const {
    if (q >= 2.0)
        return 0.0;
    const double s = 1.0 - 0.5 * q;
    // d/dq [s^3 (1.5 q + 1)] = -1.5 s^2 (1.5 q + 1) + 1.5 s^3 = -3 q s^2
    if (dimension_ == 1)
        return alpha_ * (-3.0 * q * s * s);
    // d/dq [s^4 (2q + 1)] = -2 s^3 (2q + 1) + 2 s^4 = -5 q s^3
    return alpha_ * (-5.0 * q * s * s * s);
}

}  // namespace swell::plugins
