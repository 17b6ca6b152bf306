// The fluid's two passes (fluid/fluid_rates.hpp) on a disordered 3D block:
// the single-precision pair sums against the double ones, and the pressure
// force's pairwise balance (total momentum change zero) in both precisions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "fluid/fluid_fields.hpp"
#include "fluid/fluid_rates.hpp"
#include "fluid/kernel_table.hpp"
#include "neighbors/cell_list.hpp"
#include "neighbors/neighbour_list.hpp"
#include "swell/domain.hpp"
#include "swell/kernel.hpp"
#include "swell/particle_store.hpp"

namespace {

using swell::Kind;
using swell::Precision;
namespace field = swell::field;

constexpr double pi = 3.14159265358979323846;

// The 3D cubic spline (Monaghan's M4), written out here so that the test
// needs no plugin.
class CubicSpline3d : public swell::Kernel {
  public:
    double support() const override { return 2; }
    double value(double q) const override {
        const double s = 1 / pi;
        if (q < 1)
            return s * (1 - 1.5 * q * q + 0.75 * q * q * q);
        return q < 2 ? s * 0.25 * std::pow(2 - q, 3) : 0.0;
    }
    double derivative(double q) const override {
        const double s = 1 / pi;
        if (q < 1)
            return s * (-3 * q + 2.25 * q * q);
        return q < 2 ? -s * 0.75 * std::pow(2 - q, 2) : 0.0;
    }
};

// A block of 12 x 8 x 8 points on a lattice of spacing dx, each moved by up
// to dx / 4, with densities, pressures and velocities that vary from point to
// point; periodic along x, so that the minimum image is exercised. Points
// with wall_every > 0 become walls every wall_every-th point.
struct Block {
    swell::ParticleStore store{3};
    swell::Domain domain;
    double dx = 0.02, h = 0.02;

    explicit Block(int wall_every = 0) {
        const int nx = 12, ny = 8, nz = 8;
        domain.dimension = 3;
        domain.min = Eigen::Vector3d(0, 0, 0);
        domain.max = Eigen::Vector3d(nx * dx, ny * dx, nz * dx);
        domain.periodic = {true, false, false};
        for (const char* name : {field::velocity, field::velocity_half, field::acceleration})
            store.declare_vector(name);
        store.declare_scalar(field::density, 1000);
        store.declare_scalar(field::density_rate);
        store.declare_scalar(field::pressure);
        store.declare_scalar(field::mass, 1000 * dx * dx * dx);
        const std::size_t n = static_cast<std::size_t>(nx) * ny * nz;
        store.add_points(n, Kind::Fluid);
        std::mt19937_64 engine(7);
        auto uniform = [&] { return static_cast<double>(engine() >> 11) * 0x1.0p-53 - 0.5; };
        double* rho = store.scalar(field::density);
        double* p = store.scalar(field::pressure);
        std::size_t i = 0;
        for (int z = 0; z < nz; ++z)
            for (int y = 0; y < ny; ++y)
                for (int x = 0; x < nx; ++x, ++i) {
                    const Eigen::Vector3d at((x + 0.5 + 0.5 * uniform()) * dx,
                                             (y + 0.5 + 0.5 * uniform()) * dx,
                                             (z + 0.5 + 0.5 * uniform()) * dx);
                    store.set_vector_at(field::position, i, at);
                    const Eigen::Vector3d u(uniform(), uniform(), uniform());
                    store.set_vector_at(field::velocity, i, u);
                    store.set_vector_at(field::velocity_half, i, u + 0.1 * Eigen::Vector3d::Ones());
                    rho[i] = 1000 * (1 + 0.02 * uniform());
                    p[i] = 2000 + 1000 * uniform();  // a hydrostatic-sized pressure, noisy
                    if (wall_every > 0 && i % static_cast<std::size_t>(wall_every) == 0)
                        store.kind()[i] = Kind::Wall;
                }
    }
};

struct Rates {
    std::vector<Eigen::Vector3d> acceleration;
    std::vector<double> density_rate;
};

// The block's neighbour list, with rows for its fluid and its walls.
swell::NeighbourList neighbours_of(Block& block, const swell::KernelTable& table) {
    swell::CellList cells;
    cells.build(block.store, block.domain, table.radius());
    swell::NeighbourList neighbours;
    std::array<bool, swell::kind_count> rows{};
    rows[static_cast<int>(Kind::Fluid)] = true;
    rows[static_cast<int>(Kind::Wall)] = true;
    neighbours.build(cells, block.store, rows);
    return neighbours;
}

Rates rates(Block& block, Precision precision, double alpha, double riemann_eta = 0) {
    const CubicSpline3d kernel;
    const swell::KernelTable table(kernel, block.h, 3);
    const swell::NeighbourList neighbours = neighbours_of(block, table);
    swell::PairTerms terms;
    const swell::ArtificialViscosity viscosity{alpha, 20.0, block.h, riemann_eta};
    swell::compute_accelerations(block.store, neighbours, table, Eigen::Vector3d::Zero(), viscosity,
                                 terms, precision);
    swell::compute_density_rates(block.store, neighbours, table, true, terms);
    Rates r;
    for (std::size_t i = 0; i < block.store.size(); ++i) {
        r.acceleration.push_back(block.store.vector_at(field::acceleration, i));
        r.density_rate.push_back(block.store.scalar(field::density_rate)[i]);
    }
    return r;
}

double largest_norm(const std::vector<Eigen::Vector3d>& v) {
    double m = 0;
    for (const auto& x : v)
        m = std::max(m, x.norm());
    return m;
}

double largest_abs(const std::vector<double>& v) {
    double m = 0;
    for (double x : v)
        m = std::max(m, std::abs(x));
    return m;
}

// Single precision rounds each gathered value and each product to 2^-24
// (6e-8) relative; a row sums about 30 terms, so a point's sum can be off by
// some 30 * 6e-8 = 2e-6 of its terms' size. With these noisy pressures the
// sums do not cancel much, so 2e-5 of the largest sum bounds that with room,
// and is a hundred times below what a wrong term (a missing pair, a wrong
// image) would give.
TEST(FluidRates, SinglePrecisionSumsAgreeWithDouble) {
    for (const double alpha : {0.0, 0.1}) {
        const double eta = alpha > 0 ? 3.0 : 0.0;  // with the dissipative terms, both
        Block a(5), b(5);
        const Rates d = rates(a, Precision::Double, alpha, eta);
        const Rates s = rates(b, Precision::Single, alpha, eta);
        const double a_scale = largest_norm(d.acceleration);
        const double rho_scale = largest_abs(d.density_rate);
        ASSERT_GT(a_scale, 0);
        ASSERT_GT(rho_scale, 0);
        double a_error = 0, rho_error = 0;
        std::size_t walls_with_rates = 0;
        for (std::size_t i = 0; i < d.acceleration.size(); ++i) {
            a_error = std::max(a_error, (d.acceleration[i] - s.acceleration[i]).norm());
            rho_error = std::max(rho_error, std::abs(d.density_rate[i] - s.density_rate[i]));
            if (a.store.kind()[i] == Kind::Wall && d.density_rate[i] != 0)
                ++walls_with_rates;
        }
        std::printf(
            "alpha %.1f: largest |a| %.4g, difference %.3g; largest |drho/dt| %.4g, "
            "difference %.3g\n",
            alpha, a_scale, a_error, rho_scale, rho_error);
        EXPECT_LT(a_error, 2e-5 * a_scale);
        EXPECT_LT(rho_error, 2e-5 * rho_scale);
        EXPECT_GT(a_error, 0) << "the single-precision loops did not run";
        EXPECT_GT(walls_with_rates, 0u) << "the walls' rows (continuity's own kernel lookups)";
    }
}

// The pressure force of a pair is equal and opposite (the anti-symmetrised
// form), so with every point fluid and no gravity sum_i m_i a_i = 0: to
// rounding of the double sums (1e-12 of sum m|a|), and of the single
// ones (1e-7: each pair's two halves are rounded apart; 3e-9 measured).
TEST(FluidRates, PressureForcesBalanceInBothPrecisions) {
    for (const Precision precision : {Precision::Double, Precision::Single}) {
        Block block;
        const Rates r = rates(block, precision, 0.1, 3.0);
        const double* m = block.store.scalar(field::mass);
        Eigen::Vector3d total = Eigen::Vector3d::Zero();
        double scale = 0;
        for (std::size_t i = 0; i < r.acceleration.size(); ++i) {
            total += m[i] * r.acceleration[i];
            scale += m[i] * r.acceleration[i].norm();
        }
        const bool single = precision == Precision::Single;
        std::printf("%s: |sum m a| %.3g against sum m|a| %.3g\n", single ? "single" : "double",
                    total.norm(), scale);
        EXPECT_LT(total.norm(), (single ? 1e-7 : 1e-12) * scale);
    }
}

// The Riemann solver's dissipation (ArtificialViscosity::riemann_eta) on two
// points 0.8 h apart along x with no pressure: the push apart when they
// close at speed w, rho min(eta w, c0) w / 2 of interface pressure, against
// the formula through the kernel's own gradient; nothing when they open;
// four times the push at twice the speed below c0 / eta, twice above it.
double riemann_push(double closing_speed) {
    swell::ParticleStore store{3};
    swell::Domain domain;
    domain.dimension = 3;
    domain.min = Eigen::Vector3d(-0.1, -0.1, -0.1);
    domain.max = Eigen::Vector3d(0.1, 0.1, 0.1);
    for (const char* name : {field::velocity, field::velocity_half, field::acceleration})
        store.declare_vector(name);
    store.declare_scalar(field::density, 1000);
    store.declare_scalar(field::density_rate);
    store.declare_scalar(field::pressure);
    store.declare_scalar(field::mass, 0.008);
    store.add_points(2, Kind::Fluid);
    const double h = 0.02, r = 0.8 * h;
    store.set_vector_at(field::position, 1, Eigen::Vector3d(r, 0, 0));
    store.set_vector_at(field::velocity, 0, Eigen::Vector3d(closing_speed / 2, 0, 0));
    store.set_vector_at(field::velocity, 1, Eigen::Vector3d(-closing_speed / 2, 0, 0));
    const CubicSpline3d kernel;
    const swell::KernelTable table(kernel, h, 3);
    swell::CellList cells;
    cells.build(store, domain, table.radius());
    swell::NeighbourList neighbours;
    std::array<bool, swell::kind_count> rows{};
    rows[static_cast<int>(Kind::Fluid)] = true;
    neighbours.build(cells, store, rows);
    swell::PairTerms terms;
    const swell::ArtificialViscosity riemann{0, 20.0, h, 3.0};
    swell::compute_accelerations(store, neighbours, table, Eigen::Vector3d::Zero(), riemann, terms);
    return -store.vector_at(field::acceleration, 0).x();  // point 0 pushed towards -x
}

TEST(RiemannDissipation, PushesClosingPairsApartQuadraticallyBelowTheLimit) {
    const double h = 0.02, r = 0.8 * h, eta = 3, m = 0.008, rho = 1000;
    const double w = 1.0;  // below c0 / eta = 6.7 m/s
    // -m (2 (P* - p) / rho^2) W'(r) / r (x_0 - x_1), P* - p = rho eta w^2 / 2.
    const double gradient = CubicSpline3d().derivative(r / h) / (h * h * h * h);
    const double expected = -m * (rho * eta * w * w / (rho * rho)) * gradient;
    ASSERT_GT(expected, 0);
    EXPECT_NEAR(riemann_push(w), expected, 1e-3 * expected);
    EXPECT_EQ(riemann_push(-w), 0.0) << "an opening pair gains nothing";
    EXPECT_NEAR(riemann_push(2 * w) / riemann_push(w), 4.0, 1e-9);
    EXPECT_NEAR(riemann_push(40) / riemann_push(20), 2.0, 1e-9) << "above c0 / eta: beta = c0";
}

}  // namespace

namespace {
// The density-diffusion part of every point's density rate: the rates with
// the term on less those without.
std::vector<double> diffusion_part(Block& block, swell::DensityDiffusion::Type type,
                                   const Eigen::Vector3d& gravity) {
    const CubicSpline3d kernel;
    const swell::KernelTable table(kernel, block.h, 3);
    const swell::NeighbourList neighbours = neighbours_of(block, table);
    swell::PairTerms terms;
    swell::compute_accelerations(block.store, neighbours, table, gravity, {}, terms);
    swell::compute_density_rates(block.store, neighbours, table, false, terms);
    const std::vector<double> without(block.store.scalar(field::density_rate),
                                      block.store.scalar(field::density_rate) + block.store.size());
    swell::DensityDiffusion d;
    d.type = type;
    d.delta = 0.1;
    d.h = block.h;
    d.sound_speed = 20;
    d.gravity = gravity;
    // Tait with c0 = 20, gamma = 7: c^2 = c0^2 (rho/rho0)^6.
    std::vector<double> k(block.store.size());
    for (std::size_t i = 0; i < k.size(); ++i) {
        const double rho = block.store.scalar(field::density)[i];
        k[i] = rho / (400 * std::pow(rho / 1000, 6));
    }
    d.hydrostatic_gradient = k.data();
    swell::compute_density_rates(block.store, neighbours, table, false, terms, d);
    std::vector<double> part(without.size());
    for (std::size_t i = 0; i < part.size(); ++i)
        part[i] = block.store.scalar(field::density_rate)[i] - without[i];
    return part;
}
}  // namespace

// delta-SPH moves density between pairs, equal and opposite: the fluid's
// mass rate sum_i V_i drho_i gains nothing, in both forms; and it does
// something (each point's part is not zero).
TEST(DensityDiffusion, MovesDensityBetweenPairsWithoutMakingMass) {
    using Type = swell::DensityDiffusion::Type;
    for (const Type type : {Type::MolteniColagrossi, Type::Fourtakas}) {
        Block block;
        const std::vector<double> part = diffusion_part(block, type, Eigen::Vector3d(0, -9.81, 0));
        const double* m = block.store.scalar(field::mass);
        const double* rho = block.store.scalar(field::density);
        double sum = 0, scale = 0;
        for (std::size_t i = 0; i < part.size(); ++i) {
            sum += m[i] / rho[i] * part[i];
            scale += std::abs(m[i] / rho[i] * part[i]);
        }
        EXPECT_GT(scale, 0);
        EXPECT_LT(std::abs(sum), 1e-12 * scale) << static_cast<int>(type);
    }
}

// A fluid at rest in hydrostatic balance under Tait's law (c0 = 20,
// gamma = 7): dp = rho g dd with dp = c^2 drho, c^2 = c0^2 (rho/rho0)^6, so
// rho = rho0 (1 + 6 g d / c0^2)^(1/6) at depth d:
// Fourtakas et al.'s form with the local rho / c^2 leaves it alone (the
// pair's mean of it misses the curve by the square of the pair's depth
// difference), Molteni and Colagrossi's diffuses it towards uniform density,
// which is why the former is the one for scenes under gravity.
TEST(DensityDiffusion, FourtakasLeavesAHydrostaticColumnAloneMolteniDoesNot) {
    using Type = swell::DensityDiffusion::Type;
    const Eigen::Vector3d g(0, -9.81, 0);
    auto hydrostatic = [&](Block& block) {
        double* rho = block.store.scalar(field::density);
        for (std::size_t i = 0; i < block.store.size(); ++i) {
            const double y = block.store.vector_at(field::position, i)[1];
            rho[i] = 1000 * std::pow(1 + 6 * 9.81 * (0.16 - y) / (20 * 20), 1 / 6.0);
        }
    };
    Block a, b;
    hydrostatic(a);
    hydrostatic(b);
    const std::vector<double> fourtakas = diffusion_part(a, Type::Fourtakas, g);
    const std::vector<double> molteni = diffusion_part(b, Type::MolteniColagrossi, g);
    double largest_fourtakas = 0, largest_molteni = 0;
    for (std::size_t i = 0; i < fourtakas.size(); ++i) {
        largest_fourtakas = std::max(largest_fourtakas, std::abs(fourtakas[i]));
        largest_molteni = std::max(largest_molteni, std::abs(molteni[i]));
    }
    EXPECT_GT(largest_molteni, 1.0);  // kg/m^3/s: a visible drift
    EXPECT_LT(largest_fourtakas, 1e-5 * largest_molteni);
}
