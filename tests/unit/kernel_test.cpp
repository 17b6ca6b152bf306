// The real kernel and equation-of-state plugins, loaded the way a run loads
// them: through the plugin registry, from the build's plugin folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "errors.hpp"
#include "fluid/kernel_table.hpp"
#include "plugin/plugin_registry.hpp"
#include "swell/equation_of_state.hpp"
#include "swell/kernel.hpp"

#ifndef SWELL_TEST_PLUGIN_DIR
#error "SWELL_TEST_PLUGIN_DIR must name the build's plugin folder (see tests/unit/CMakeLists.txt)"
#endif

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double eps = std::numeric_limits<double>::epsilon();

swell::PluginRegistry& registry() {
    static swell::PluginRegistry instance({std::filesystem::path(SWELL_TEST_PLUGIN_DIR)});
    return instance;
}

std::unique_ptr<swell::Kernel> make_kernel(const std::string& name, int dimension) {
    static const swell::Json no_parameters = swell::Json::object();
    swell::PluginContext context;
    context.dimension = dimension;
    context.pointer = "/fluid/kernel";
    return registry().create<swell::Kernel>(name, swell::Parameters(no_parameters, "/fluid/kernel"),
                                            context);
}

std::unique_ptr<swell::EquationOfState> make_eos(const std::string& name, const swell::Json& json,
                                                 double rest_density) {
    swell::PluginContext context;
    context.dimension = 2;
    context.rest_density = rest_density;
    context.pointer = "/fluid/eos";
    return registry().create<swell::EquationOfState>(name, swell::Parameters(json, "/fluid/eos"),
                                                     context);
}

// Composite Simpson rule on [a, b] with n (even) intervals.
template <class F>
double simpson(F f, double a, double b, int n) {
    const double step = (b - a) / n;
    double sum = f(a) + f(b);
    for (int k = 1; k < n; ++k)
        sum += (k % 2 ? 4.0 : 2.0) * f(a + k * step);
    return sum * step / 3.0;
}

// The integral of a radial function psi(|x|) over R^n, as a radial integral over [0, support].
double integral_over_space(const swell::Kernel& kernel, int dimension) {
    // 4000 intervals: a multiple of 4, so q = 1 (the cubic spline's change of
    // polynomial) is the boundary of two Simpson panels and each panel
    // integrates a single polynomial.
    const int n = 4000;
    const double s = kernel.support();
    switch (dimension) {
        case 1:
            return 2.0 * simpson([&](double q) { return kernel.value(q); }, 0.0, s, n);
        case 2:
            return 2.0 * pi * simpson([&](double q) { return q * kernel.value(q); }, 0.0, s, n);
        default:
            return 4.0 * pi * simpson([&](double q) { return q * q * kernel.value(q); }, 0.0, s, n);
    }
}

using KernelCase = std::tuple<std::string, int>;  // type name, dimension

class KernelPlugin : public ::testing::TestWithParam<KernelCase> {
  protected:
    void SetUp() override { kernel = make_kernel(name(), dimension()); }
    const std::string& name() const { return std::get<0>(GetParam()); }
    int dimension() const { return std::get<1>(GetParam()); }
    std::unique_ptr<swell::Kernel> kernel;
};

std::string case_name(const ::testing::TestParamInfo<KernelCase>& info) {
    return std::get<0>(info.param) + "_" + std::to_string(std::get<1>(info.param)) + "d";
}

}  // namespace

TEST_P(KernelPlugin, SupportIsTwo) {
    ASSERT_NE(kernel, nullptr);
    EXPECT_EQ(kernel->support(), 2.0);
}

TEST_P(KernelPlugin, IntegratesToOneOverSpace) {
    // Simpson's error on each polynomial piece is (b - a) step^4 max|f''''| / 180
    // ~ 2 * (5e-4)^4 * O(10) / 180 < 1e-14, and rounding over 4000 terms is
    // ~1e-13, so 1e-10 leaves a wide margin while a wrong normalisation constant
    // (even a wrong digit in pi) would show up far above it.
    EXPECT_NEAR(integral_over_space(*kernel, dimension()), 1.0, 1e-10);
}

TEST_P(KernelPlugin, IsPositiveAndNonIncreasingInsideTheSupport) {
    for (int k = 0; k < 200; ++k) {
        const double q = 0.01 * k;  // [0, 1.99]
        EXPECT_GT(kernel->value(q), 0.0) << "q = " << q;
        EXPECT_LE(kernel->derivative(q), 0.0) << "q = " << q;
    }
}

TEST_P(KernelPlugin, VanishesAtAndBeyondTheSupport) {
    for (double q : {2.0, 2.0 + 1e-12, 2.5, 10.0}) {
        EXPECT_EQ(kernel->value(q), 0.0) << "q = " << q;
        EXPECT_EQ(kernel->derivative(q), 0.0) << "q = " << q;
    }
    // Continuous at the edge of the support: both kernels vanish there like
    // (2 - q)^3 or faster, so at 1e-4 from the edge the values are ~1e-12.
    EXPECT_LT(kernel->value(2.0 - 1e-4), 1e-11);
    EXPECT_LT(std::abs(kernel->derivative(2.0 - 1e-4)), 1e-7);
}

TEST_P(KernelPlugin, HasZeroSlopeAtTheOrigin) {
    // psi'(0) = 0: psi is smooth at r = 0, which KernelTable relies on to form psi'/r there.
    EXPECT_EQ(kernel->derivative(0.0), 0.0);
}

TEST_P(KernelPlugin, DerivativeMatchesCentralDifferenceOfValue) {
    // Central difference with step e: truncation e^2/6 max|psi'''| ~ 1e-10 * O(1),
    // rounding eps * max|psi| / e ~ 2e-11. The grid q = 0.005 + 0.01 k stays
    // 0.005 away from the cubic spline's joins at q = 1 and q = 2.
    const double e = 1e-5;
    for (int k = 0; k < 200; ++k) {
        const double q = 0.005 + 0.01 * k;
        const double difference = (kernel->value(q + e) - kernel->value(q - e)) / (2.0 * e);
        EXPECT_NEAR(kernel->derivative(q), difference, 1e-8) << "q = " << q;
    }
}

INSTANTIATE_TEST_SUITE_P(RealPlugins, KernelPlugin,
                         ::testing::Combine(::testing::Values(std::string("cubic_spline"),
                                                              std::string("wendland_c2")),
                                            ::testing::Values(1, 2, 3)),
                         case_name);

TEST(CubicSplineKernel, ValuesOfTheM4Spline) {
    // psi = a_n (1 - 3/2 q^2 + 3/4 q^3) * 2/3 on [0, 1], a_n/6 (2 - q)^3 on [1, 2]
    // with a_n = 1, 15/(7 pi), 3/(2 pi): the textbook constants 2/3, 10/(7 pi), 1/pi at q = 0.
    const double sigma[] = {2.0 / 3.0, 10.0 / (7.0 * pi), 1.0 / pi};
    for (int n = 1; n <= 3; ++n) {
        auto k = make_kernel("cubic_spline", n);
        const double s = sigma[n - 1];
        // Tolerance: a few roundings of values of order 1.
        EXPECT_NEAR(k->value(0.0), s, 4 * eps) << n << "D";
        EXPECT_NEAR(k->value(0.5), s * (1.0 - 1.5 * 0.25 + 0.75 * 0.125), 4 * eps) << n << "D";
        EXPECT_NEAR(k->value(1.0), s / 4.0, 4 * eps) << n << "D";
        EXPECT_NEAR(k->value(1.5), s / 4.0 * 0.125, 4 * eps) << n << "D";
    }
}

TEST(CubicSplineKernel, ValueAndSlopeAreContinuousAtQEqualsOne) {
    // The two polynomial pieces meet with matching value and slope (the M4
    // spline is C2), so 1e-12 either side of the join they differ by
    // ~ 1e-12 * |psi'| plus rounding.
    for (int n = 1; n <= 3; ++n) {
        auto k = make_kernel("cubic_spline", n);
        EXPECT_NEAR(k->value(1.0 - 1e-12), k->value(1.0 + 1e-12), 1e-11) << n << "D";
        EXPECT_NEAR(k->derivative(1.0 - 1e-12), k->derivative(1.0 + 1e-12), 1e-11) << n << "D";
    }
}

TEST(WendlandC2Kernel, PeakValues) {
    // Dehnen & Aly (2012) with support H = 2h: 5/(4H), 7/(pi H^2), 21/(2 pi H^3) at q = 0.
    EXPECT_NEAR(make_kernel("wendland_c2", 1)->value(0.0), 5.0 / 8.0, 4 * eps);
    EXPECT_NEAR(make_kernel("wendland_c2", 2)->value(0.0), 7.0 / (4.0 * pi), 4 * eps);
    EXPECT_NEAR(make_kernel("wendland_c2", 3)->value(0.0), 21.0 / (16.0 * pi), 4 * eps);
}

namespace {
// sum over the cubic lattice r = spacing * (i, j, k) of psi_h(|r|) * spacing^3,
// with psi_h(r) = h^-3 psi(r / h), and the number of lattice points with |r| < 2h.
double lattice_sum_3d(const swell::Kernel& kernel, double h, double spacing, int& inside) {
    const int reach = static_cast<int>(std::ceil(kernel.support() * h / spacing)) + 1;
    double sum = 0;
    inside = 0;
    for (int i = -reach; i <= reach; ++i)
        for (int j = -reach; j <= reach; ++j)
            for (int k = -reach; k <= reach; ++k) {
                const double r = spacing * std::sqrt(double(i * i + j * j + k * k));
                sum += kernel.value(r / h) / (h * h * h) * spacing * spacing * spacing;
                if (r < kernel.support() * h * (1 - 1e-12))
                    ++inside;
            }
    return sum;
}
}  // namespace

TEST(CubicSplineKernel, LatticeSumWithSpacingHHas27NeighboursAndIsTheExactValue) {
    // With spacing = h the points within 2h are the centre, 6 at h, 12 at sqrt(2) h
    // and 8 at sqrt(3) h: 27, self included (the points at 2h contribute 0).
    // psi(0) = 4a, psi(1) = a, psi(sqrt 2) = a (20 - 14 sqrt 2),
    // psi(sqrt 3) = a (26 - 15 sqrt 3) with a = 1/(4 pi), so
    //   sum m psi_h / rho0 = (458 - 168 sqrt 2 - 120 sqrt 3) / (4 pi) = 0.99997247...
    // This is a Riemann sum of the unit integral, not the integral itself: it is
    // 1 only to 2.8e-5, so the closed form is what can be checked to 1e-12.
    auto kernel = make_kernel("cubic_spline", 3);
    const double h = 0.026;  // any h: the sum is scale free
    int inside = 0;
    const double sum = lattice_sum_3d(*kernel, h, h, inside);
    EXPECT_EQ(inside, 27);
    const double exact = (458.0 - 168.0 * std::sqrt(2.0) - 120.0 * std::sqrt(3.0)) / (4.0 * pi);
    // 1e-12 relative: ~100 terms of order 1, each a handful of roundings, with
    // the cancellation in 458 - 445.4 costing a factor ~40 in the closed form.
    EXPECT_NEAR(sum, exact, 1e-12);
    // The physical statement of the paper, sum of m psi_h = rho0, to its actual
    // accuracy: 2.75e-5 below 1 (bounded here by 3e-5).
    EXPECT_NEAR(sum, 1.0, 3e-5);
    EXPECT_LT(sum, 1.0);
}

TEST(KernelPlugins, UnknownTypeSuggestsTheClosestName) {
    try {
        make_kernel("cubic_splin", 3);
        FAIL() << "an unknown kernel type was accepted";
    } catch (const swell::InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("did you mean 'cubic_spline'"), std::string::npos) << message;
        EXPECT_NE(message.find("wendland_c2"), std::string::npos) << message;  // lists known types
    }
}

TEST(KernelPlugins, TypeOfAnotherCategoryIsUnknown) {
    // "tait" exists, but as an eos, not a kernel.
    EXPECT_THROW(make_kernel("tait", 3), swell::InputError);
}

TEST(KernelPlugins, UnsupportedDimensionIsRefusedAsAnInputError) {
    // The factory's std::invalid_argument becomes an InputError that names the
    // type and the library and keeps the plugin's reason. (The scene pointer is
    // added by the caller, Simulation's create_at, not by the registry.)
    for (const char* name : {"cubic_spline", "wendland_c2"}) {
        try {
            make_kernel(name, 4);
            FAIL() << name << " accepted dimension 4";
        } catch (const swell::InputError& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find(std::string("'") + name + "'"), std::string::npos) << message;
            EXPECT_NE(message.find("kernels"), std::string::npos) << message;
            EXPECT_NE(message.find("not 4"), std::string::npos) << message;
        }
    }
}

// ---------------------------------------------------------------------------
// KernelTable: the sampled kernel the pair loops use.

namespace {
using TableCase = std::tuple<std::string, int>;
class KernelTableTest : public ::testing::TestWithParam<TableCase> {};
std::string table_case_name(const ::testing::TestParamInfo<TableCase>& info) {
    return std::get<0>(info.param) + "_" + std::to_string(std::get<1>(info.param)) + "d";
}
}  // namespace

TEST_P(KernelTableTest, MatchesTheScaledKernelAndItsGradient) {
    const auto& [name, dimension] = GetParam();
    auto kernel = make_kernel(name, dimension);
    const double h = 0.026;
    const swell::KernelTable table(*kernel, h, dimension);
    EXPECT_EQ(table.h(), h);
    EXPECT_DOUBLE_EQ(table.radius(), 2.0 * h);

    const double scale = 1.0 / std::pow(h, dimension);
    const double w_peak = scale * kernel->value(0.0);
    double g_peak = 0;         // max |W'(r)|, found on the same samples
    const int samples = 9973;  // prime, so samples fall everywhere inside the table's intervals
    std::vector<double> r(samples);
    for (int k = 0; k < samples; ++k) {
        r[k] = table.radius() * (k + 0.37) / samples;
        g_peak = std::max(g_peak, std::abs(scale * kernel->derivative(r[k] / h) / h));
    }
    ASSERT_GT(g_peak, 0.0);

    // Linear interpolation on 4096 intervals of q in [0, 2]: error <= dq^2/8 max|g''|
    // with dq = 4.9e-4, i.e. 3e-8 * max|g''| / max|g|, a few 1e-7 of the peak for
    // these kernels (about 2e-7 is what they reach). 1e-6 of the peak keeps a
    // margin of 5 while a table off by one interval or mis-scaled by h would
    // miss it by orders of magnitude.
    double w_error = 0, g_error = 0;
    for (double rk : r) {
        double w = 0, f = 0;
        table.evaluate(rk, w, f);
        const double w_exact = scale * kernel->value(rk / h);
        const double g_exact = scale * kernel->derivative(rk / h) / h;  // dW/dr
        w_error = std::max(w_error, std::abs(w - w_exact));
        g_error = std::max(g_error, std::abs(f * rk - g_exact));  // F = W'/r
        EXPECT_LE(f, 0.0) << "r = " << rk;                        // the gradient points inwards
    }
    EXPECT_LT(w_error, 1e-6 * w_peak);
    EXPECT_LT(g_error, 1e-6 * g_peak);
}

TEST_P(KernelTableTest, IsExactlyZeroFromTheSupportRadiusOn) {
    const auto& [name, dimension] = GetParam();
    auto kernel = make_kernel(name, dimension);
    const swell::KernelTable table(*kernel, 0.05, dimension);
    for (double r : {table.radius(), table.radius() * (1 + 1e-9), 0.2, 100 * table.radius()}) {
        double w = -1, f = -1;
        table.evaluate(r, w, f);
        EXPECT_EQ(w, 0.0) << "r = " << r;
        EXPECT_EQ(f, 0.0) << "r = " << r;
    }
}

TEST_P(KernelTableTest, IsZeroFarBeyondTheSupport) {
    // evaluate() holds for any r: W = F = 0 outside the support, even where r/dr
    // is beyond the range of an int (a regression test for an overflow).
    const auto& [name, dimension] = GetParam();
    auto kernel = make_kernel(name, dimension);
    const swell::KernelTable table(*kernel, 0.05, dimension);
    double w = -1, f = -1;
    table.evaluate(1e6, w, f);
    EXPECT_EQ(w, 0.0);
    EXPECT_EQ(f, 0.0);
}

TEST_P(KernelTableTest, ValueAtTheOriginIsThePeak) {
    const auto& [name, dimension] = GetParam();
    auto kernel = make_kernel(name, dimension);
    const double h = 0.05;
    const swell::KernelTable table(*kernel, h, dimension);
    double w = 0, f = 0;
    table.evaluate(0.0, w, f);
    // The table's first node is exact: a rounding of h^-n psi(0).
    EXPECT_NEAR(w, kernel->value(0.0) / std::pow(h, dimension),
                8 * eps * kernel->value(0.0) / std::pow(h, dimension));
    EXPECT_TRUE(std::isfinite(f));
    EXPECT_LT(f, 0.0);
}

INSTANTIATE_TEST_SUITE_P(RealPlugins, KernelTableTest,
                         ::testing::Combine(::testing::Values(std::string("cubic_spline"),
                                                              std::string("wendland_c2")),
                                            ::testing::Values(2, 3)),
                         table_case_name);

// ---------------------------------------------------------------------------
// Equations of state.

TEST(TaitEquationOfState, PressureFollowsTheTaitLaw) {
    const swell::Json json = {{"c", 20}, {"gamma", 7.0}};
    const double rho0 = 1000, c = 20;
    auto eos = make_eos("tait", json, rho0);
    EXPECT_EQ(eos->sound_speed(), c);

    const double b = c * c * rho0 / 7.0;
    const double density[] = {rho0, 1.01 * rho0};
    double pressure[] = {-1, -1};
    eos->pressure(density, pressure, 2);
    // At rho0 the only error is the rounding of rho / rho0 (one ulp), amplified by gamma = 7.
    EXPECT_NEAR(pressure[0], 0.0, 1e-12 * b);
    const double expected = c * c * rho0 / 7.0 * (std::pow(1.01, 7) - 1.0);
    // 1e-12 relative: r^7 by multiplication vs std::pow differ by a few ulps of
    // r^7 ~ 1.07, and the subtraction of 1 leaves 0.072: ~1e-14 relative.
    EXPECT_NEAR(pressure[1], expected, 1e-12 * expected);
}

TEST(TaitEquationOfState, WholeArraysAndTension) {
    const swell::Json json = {{"c", 20}, {"gamma", 7.0}};
    const double rho0 = 1000, c = 20;
    auto eos = make_eos("tait", json, rho0);
    const std::vector<double> density{950, 990, 1000, 1003, 1050, 1200};
    std::vector<double> pressure(density.size(), std::nan(""));
    eos->pressure(density.data(), pressure.data(), density.size());
    for (std::size_t i = 0; i < density.size(); ++i) {
        const double expected = c * c * rho0 / 7.0 * (std::pow(density[i] / rho0, 7.0) - 1.0);
        EXPECT_NEAR(pressure[i], expected, 1e-12 * c * c * rho0) << "rho = " << density[i];
        // Compression gives pressure, expansion gives tension.
        if (density[i] > rho0) {
            EXPECT_GT(pressure[i], 0.0);
        } else if (density[i] < rho0) {
            EXPECT_LT(pressure[i], 0.0);
        }
    }
}

TEST(TaitEquationOfState, SlopeAtRestDensityIsTheSquareOfTheSoundSpeed) {
    // dp/drho (rho0) = c^2, the definition of the sound speed the time step uses.
    const swell::Json json = {{"c", 20}, {"gamma", 7.0}};
    const double rho0 = 1000, c = 20, e = 1e-6;
    auto eos = make_eos("tait", json, rho0);
    const double density[] = {rho0 * (1 - e), rho0 * (1 + e)};
    double pressure[2];
    eos->pressure(density, pressure, 2);
    const double slope = (pressure[1] - pressure[0]) / (density[1] - density[0]);
    // Truncation (gamma-1)(gamma-2) e^2 / 6 ~ 5e-12, rounding eps * c^2 rho0 / (rho0 e) / c^2 ~
    // 2e-10.
    EXPECT_NEAR(slope, c * c, 1e-8 * c * c);
}

TEST(TaitEquationOfState, NonIntegerExponentUsesTheGeneralLaw) {
    const swell::Json json = {{"c", 30}, {"gamma", 7.5}};
    const double rho0 = 998, c = 30, gamma = 7.5;
    auto eos = make_eos("tait", json, rho0);
    const double density[] = {1010.0, 980.0};
    double pressure[2];
    eos->pressure(density, pressure, 2);
    for (int i = 0; i < 2; ++i) {
        const double expected = c * c * rho0 / gamma * (std::pow(density[i] / rho0, gamma) - 1.0);
        EXPECT_NEAR(pressure[i], expected, 1e-12 * std::abs(expected)) << "rho = " << density[i];
    }
}

TEST(TaitEquationOfState, ExponentOneIsTheLinearLaw) {
    const swell::Json json = {{"c", 20}, {"gamma", 1.0}};
    auto eos = make_eos("tait", json, 1000);
    const double density[] = {1010.0};
    double pressure[1];
    eos->pressure(density, pressure, 1);
    // c^2 rho0 ((rho/rho0) - 1) = c^2 (rho - rho0) = 4000, up to the rounding of rho/rho0.
    EXPECT_NEAR(pressure[0], 4000.0, 1e-12 * 20 * 20 * 1000);
}

TEST(TaitEquationOfState, RefusesAMissingRestDensity) {
    const swell::Json json = {{"c", 20}, {"gamma", 7.0}};
    try {
        make_eos("tait", json, 0.0);
        FAIL() << "tait accepted rest density 0";
    } catch (const swell::InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("'tait'"), std::string::npos) << message;
        EXPECT_NE(message.find("rest density"), std::string::npos) << message;
    }
}

TEST(LinearEquationOfState, PressureIsSoundSpeedSquaredTimesDensityExcess) {
    const swell::Json json = {{"c", 20}};
    const double rho0 = 1000, c = 20;
    auto eos = make_eos("linear", json, rho0);
    EXPECT_EQ(eos->sound_speed(), c);
    const std::vector<double> density{990, 1000, 1010, 1234.5};
    std::vector<double> pressure(density.size(), std::nan(""));
    eos->pressure(density.data(), pressure.data(), density.size());
    for (std::size_t i = 0; i < density.size(); ++i)
        // rho - rho0 is exact for these values and c^2 = 400 is exact: one rounding at most.
        EXPECT_DOUBLE_EQ(pressure[i], c * c * (density[i] - rho0)) << "rho = " << density[i];
    EXPECT_EQ(pressure[1], 0.0);
}

TEST(LinearEquationOfState, RefusesAMissingRestDensity) {
    const swell::Json json = {{"c", 20}};
    EXPECT_THROW(make_eos("linear", json, 0.0), swell::InputError);
}
