#include "fluid/kernel_table.hpp"

namespace swell {

KernelTable::KernelTable(const Kernel& kernel, double h, int dimension, int intervals)
    : h_(h), radius_(kernel.support() * h), intervals_(intervals) {
    const double dr = radius_ / intervals;
    inverse_dr_ = 1.0 / dr;
    const double scale = 1.0 / std::pow(h, dimension);  // psi_h(r) = h^-n psi(r/h)
    w_.resize(intervals + 2, 0.0);
    f_.resize(intervals + 2, 0.0);
    for (int k = 0; k <= intervals; ++k) {
        const double r = k * dr;
        // At r = 0, W'(r)/r is taken at a quarter interval; it is finite for
        // every smooth kernel (W'(0) = 0) and this keeps the table monotone.
        const double r_eval = k == 0 ? 0.25 * dr : r;
        w_[k] = scale * kernel.value(r / h);
        f_[k] = scale * kernel.derivative(r_eval / h) / h / r_eval;
    }
    w_[intervals] = 0;
    f_[intervals] = 0;
    inverse_dr_single_ = static_cast<float>(inverse_dr_);
    f_single_.assign(f_.begin(), f_.end());  // each sample rounded to the nearest float
}

double KernelTable::first_non_finite_q() const {
    for (int k = 0; k <= intervals_; ++k)
        if (!std::isfinite(w_[k]) || !std::isfinite(f_[k]))
            return k * radius_ / intervals_ / h_;
    return -1;
}

}  // namespace swell
