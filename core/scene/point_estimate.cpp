#include "scene/point_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "geometry/lattice_range.hpp"
#include "geometry/tank.hpp"
#include "machine/memory_budget.hpp"
#include "neighbors/cell_list.hpp"

namespace swell {

namespace {

Eigen::Vector3d vector_of(const nlohmann::json& array) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < array.size() && i < 3; ++i)
        v[static_cast<int>(i)] = array[i].get<double>();
    return v;
}

double box_points(const nlohmann::json& box, double spacing, int dimension) {
    return lattice_points(
        box_lattice(vector_of(box["min"]), vector_of(box["max"]), spacing, dimension));
}

}  // namespace

PointEstimate estimate_points(const nlohmann::json& scene, int dimension) {
    PointEstimate e;
    const auto d = static_cast<std::size_t>(dimension);
    e.columns = d;  // position
    if (!scene.contains("fluid"))
        return e;  // no fluid: nothing is placed (walls, tanks and bodies need its spacing)
    const nlohmann::json& fluid = scene["fluid"];
    const double spacing = fluid["spacing"].get<double>();
    const double ratio = fluid["smoothing_ratio"].get<double>();
    // As Simulation declares them: velocity, velocity_half, acceleration;
    // density, density_rate, pressure, mass; with bodies, body, body_offset
    // and rigid_force; with boundary conditions, their ghost_source.
    e.columns += 3 * d + 4;
    if (!scene["bodies"].empty())
        e.columns += 1 + 2 * d;
    if (!scene["boundaries"].empty())
        e.columns += 1;

    e.cells = cells_over(vector_of(scene["domain"]["max"]) - vector_of(scene["domain"]["min"]),
                         dimension, 2.0 * ratio * spacing);

    auto add = [&](std::string pointer, double points) {
        e.placed.push_back({std::move(pointer), points});
        e.points += points;
    };
    for (std::size_t b = 0; b < fluid["blocks"].size(); ++b)
        add("/fluid/blocks/" + std::to_string(b),
            box_points(fluid["blocks"][b], spacing, dimension));
    for (std::size_t w = 0; w < scene["walls"].size(); ++w)
        add("/walls/" + std::to_string(w), box_points(scene["walls"][w], spacing, dimension));
    for (std::size_t t = 0; t < scene["tanks"].size(); ++t) {
        const nlohmann::json& tank = scene["tanks"][t];
        double layers = tank["layers"].get<double>();
        if (layers == 0)  // Simulation's default: ceil(support h / spacing), support 2h
            layers = std::ceil(2.0 * ratio - 1e-9);
        const TankLattice lattice = tank_lattice(vector_of(tank["min"]), vector_of(tank["max"]),
                                                 spacing, static_cast<int>(std::min(layers, 1e9)),
                                                 tank["open_top"].get<bool>(), dimension);
        double walls = lattice_points(lattice.outer) - lattice_points(lattice.inner);
        if (std::isnan(walls))  // infinity less infinity: a spacing too small to count
            walls = std::numeric_limits<double>::infinity();
        add("/tanks/" + std::to_string(t), walls);
    }
    for (std::size_t b = 0; b < scene["bodies"].size(); ++b) {
        double points = 0;
        for (const auto& box : scene["bodies"][b]["boxes"])
            points += box_points(box, spacing, dimension);
        add("/bodies/" + std::to_string(b), points);
    }
    // A point has no more neighbours than there are points (a large
    // smoothing ratio in a small scene).
    e.neighbours = std::min(neighbours_within_support(dimension, ratio), e.points);
    e.bytes_per_point = bytes_per_point(e.columns, e.neighbours);
    return e;
}

void check_points_fit(const SceneSource& source, const nlohmann::json& scene, int dimension) {
    const PointEstimate e = estimate_points(scene, dimension);
    const std::optional<std::string> shortfall =
        memory_shortfall(e.points, e.bytes_per_point, e.cells);
    if (!shortfall)
        return;
    std::string most;
    const PlacedPoints* largest = nullptr;
    for (const auto& p : e.placed)
        if (p.points > 0 && (!largest || !(p.points <= largest->points)))
            largest = &p;
    if (e.cells * bytes_per_cell > e.points * e.bytes_per_point) {
        most = "; most of it the cells over the domain (the spacing is small for its size)";
    } else if (largest) {
        char count[32];
        std::snprintf(count, sizeof count, "%.3g", largest->points);
        most = "; the most at " + largest->pointer + " (about " + count + ")";
    }
    source.fail("/fluid/spacing",
                "expected a scene whose points fit in memory, found " + *shortfall + most);
}

}  // namespace swell
