// A kernel plugin sampled once into a table and evaluated inline.
//
// This is how the pair loops avoid a virtual call per particle pair: the
// plugin is asked for psi(q) and psi'(q) only while the table is built.
// Linear interpolation on 4096 intervals of q in [0, support] keeps the error
// below 1e-7 of the kernel's peak for the cubic spline (error ~ dq^2/8 max|psi''|).
#pragma once

#include <cmath>
#include <type_traits>
#include <vector>

#include "swell/kernel.hpp"

namespace swell {

class KernelTable {
  public:
    KernelTable() = default;
    KernelTable(const Kernel& kernel, double h, int dimension, int intervals = 4096);

    double radius() const { return radius_; }  // support radius [m] = support * h
    double h() const { return h_; }
    // The q = r/h of the first sample that is NaN or infinite (the kernel
    // returned one), or -1 when every sample is finite.
    double first_non_finite_q() const;

    // W(r) and F(r) = W'(r)/r, so that grad_i W(r_i - r_j) = F * (r_i - r_j).
    void evaluate(double r, double& w, double& f) const {
        const double x = r * inverse_dr_;
        // Compare before converting: a far point (x beyond INT_MAX) must not overflow the index.
        if (!(x < intervals_)) {
            w = 0;
            f = 0;
            return;
        }
        const int k = static_cast<int>(x);
        const double t = x - k;
        w = w_[k] + t * (w_[k + 1] - w_[k]);
        f = f_[k] + t * (f_[k + 1] - f_[k]);
    }

    // F(r) alone for a pair known to lie within the support (a neighbour list's
    // pairs), in double or single precision: no range test, so the loops over
    // neighbours have no branch. A pair just inside the radius may round to
    // k = intervals, which the table's padding (two entries past the end,
    // both 0) covers. A pair loop takes this small value (the samples of its
    // precision and 1/dr) once, before its loop.
    template <class Real>
    struct GradientFactor {
        const Real* samples;
        Real inverse_dr;
        Real operator()(Real r) const {
            const Real x = r * inverse_dr;
            const int k = static_cast<int>(x);
            const Real t = x - static_cast<Real>(k);
            return samples[k] + t * (samples[k + 1] - samples[k]);
        }
    };
    template <class Real>
    GradientFactor<Real> gradient_factor() const {
        if constexpr (std::is_same_v<Real, float>)
            return {f_single_.data(), inverse_dr_single_};
        else
            return {f_.data(), inverse_dr_};
    }
    double gradient_factor_within(double r) const { return gradient_factor<double>()(r); }

  private:
    double h_ = 0, radius_ = 0, inverse_dr_ = 0;
    int intervals_ = 0;
    std::vector<double> w_, f_;
    float inverse_dr_single_ = 0;
    std::vector<float> f_single_;
};

}  // namespace swell
