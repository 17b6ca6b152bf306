#include "scene/placement_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>

#include "geometry/lattice.hpp"
#include "geometry/lattice_range.hpp"
#include "geometry/tank.hpp"

namespace swell {

namespace {

using Ranges = std::array<LatticeRange, 3>;

Eigen::Vector3d vector_of(const nlohmann::json& array) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < array.size() && i < 3; ++i)
        v[static_cast<int>(i)] = array[i].get<double>();
    return v;
}

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

std::string count(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.0f", value);
    return text;
}

// Points and how many of them lie in a box, over one or more lattices (a
// body's boxes; a tank's walls are outer less inner).
struct Tally {
    double points = 0, inside = 0;
};

class Placement {
  public:
    Placement(const SceneSource& source, const nlohmann::json& scene, int dimension)
        : source_(source), scene_(scene), dimension_(dimension) {
        min_ = vector_of(scene["domain"]["min"]);
        max_ = vector_of(scene["domain"]["max"]);
    }

    PlacementFindings run() {
        if (scene_.contains("fluid")) {
            const nlohmann::json& fluid = scene_["fluid"];
            spacing_ = fluid["spacing"].get<double>();
            reach_ = 2.0 * fluid["smoothing_ratio"].get<double>() * spacing_;
            for (std::size_t b = 0; b < fluid["blocks"].size(); ++b)
                fluid_block(fluid["blocks"][b], "/fluid/blocks/" + std::to_string(b));
            for (std::size_t w = 0; w < scene_["walls"].size(); ++w) {
                lattice_cut(scene_["walls"][w], "/walls/" + std::to_string(w), "wall block");
                walls(box(scene_["walls"][w]), {}, "/walls/" + std::to_string(w), "wall block");
            }
            for (std::size_t t = 0; t < scene_["tanks"].size(); ++t)
                tank(scene_["tanks"][t], "/tanks/" + std::to_string(t));
            for (std::size_t b = 0; b < scene_["bodies"].size(); ++b)
                body(scene_["bodies"][b], "/bodies/" + std::to_string(b));
        }
        const nlohmann::json& probes = scene_["probes"]["pressure"];
        for (std::size_t k = 0; k < probes.size(); ++k)
            probe(probes[k]["point"], "/probes/pressure/" + std::to_string(k) + "/point");
        const nlohmann::json& heights = scene_["probes"]["height"];
        for (std::size_t k = 0; k < heights.size(); ++k) {
            const std::string pointer = "/probes/height/" + std::to_string(k);
            probe(heights[k]["foot"], pointer + "/foot");
            const int up = heights[k]["up"].get<std::string>()[0] - 'x';
            if (up >= dimension_)
                source_.fail(pointer + "/up", "expected an axis of this " +
                                                  std::to_string(dimension_) + "D scene, found '" +
                                                  heights[k]["up"].get<std::string>() + "'");
            const double top =
                heights[k]["foot"][up].get<double>() + heights[k]["length"].get<double>();
            if (top > max_[up])
                source_.fail(pointer + "/length",
                             "expected the gauge's line inside the domain (its top at most " +
                                 scene_["domain"]["max"][up].dump() + " along " + "xyz"[up] +
                                 "), found its top at " + nlohmann::json(top).dump());
        }
        return {warnings_, notes_};
    }

  private:
    Ranges box(const nlohmann::json& b) const {
        return box_lattice(vector_of(b["min"]), vector_of(b["max"]), spacing_, dimension_);
    }
    Tally tally(const Ranges& r, double grow = 0) const {
        const Eigen::Vector3d g = Eigen::Vector3d::Constant(grow);
        return {lattice_points(r), lattice_points_inside(r, min_ - g, max_ + g, dimension_)};
    }

    // "along x its points run from 1.005 to 1.995, the domain from 0 to 1":
    // the first axis along which the lattice leaves the domain.
    std::string span(const Ranges& r) const {
        for (int d = 0; d < dimension_; ++d)
            if (r[d].low() < min_[d] || r[d].high() > max_[d])
                return std::string("along ") + "xyz"[d] + " its points run from " +
                       number(r[d].low()) + " to " + number(r[d].high()) + ", the domain from " +
                       number(min_[d]) + " to " + number(max_[d]);
        return "";
    }

    // Points fill whole cells of the lattice from a box's min: a side that is
    // not a whole number of spacings loses its last part, and the face at max
    // moves in (a tank 3.22 m long at 0.04 becomes 3.20 m). Said, with by how
    // much, so that a scene meant to match an experiment's geometry can move
    // its corners onto the lattice.
    void lattice_cut(const nlohmann::json& b, const std::string& pointer, const char* what) {
        const Eigen::Vector3d lo = vector_of(b["min"]), hi = vector_of(b["max"]);
        std::string cuts;
        for (int d = 0; d < dimension_; ++d) {
            const double extent = hi[d] - lo[d];
            const double filled = cells_along(extent, spacing_) * spacing_;
            if (extent - filled <= 1e-6 * spacing_ || filled == 0)
                continue;
            cuts += std::string(cuts.empty() ? "" : "; ") + "along " + "xyz"[d] + " " +
                    number(filled) + " of its " + number(extent) + " m (the face at " +
                    number(hi[d]) + " lands at " + number(lo[d] + filled) + ", " +
                    number(extent - filled) + " m in)";
        }
        if (!cuts.empty())
            notes_.push_back(source_.describe(
                pointer, std::string("the ") + what + "'s points fill whole spacings of " +
                             number(spacing_) + " m from its min: " + cuts +
                             "; a side that is a whole number of spacings keeps its face"));
    }

    void fluid_block(const nlohmann::json& b, const std::string& pointer) {
        lattice_cut(b, pointer, "block");
        const Ranges r = box(b);
        const Tally t = tally(r);
        if (t.points == 0)
            return;  // an empty block is refused when it is filled, with its own message
        if (t.inside == 0)
            source_.fail(pointer, "expected a block in the domain, found all its " +
                                      count(t.points) + " points outside it: " + span(r));
        if (t.inside == t.points)
            return;
        const std::string outside =
            count(t.points - t.inside) + " of its " + count(t.points) + " points";
        if (scene_["boundaries"].empty())
            source_.fail(pointer,
                         "expected the block's points in the domain (no boundary condition lets a "
                         "point out, so one outside stops the run at its first step), found " +
                             outside + " outside it: " + span(r));
        warn(pointer, outside + " lie outside the domain (" + span(r) +
                          "); unless a boundary condition lets them out, the run stops at its "
                          "first step");
    }

    // A wall block or a tank's walls: the lattice `outer` less `inner`.
    void walls(const Ranges& outer, const std::optional<Ranges>& inner, const std::string& pointer,
               const char* what) {
        Tally t = tally(outer), near = tally(outer, reach_);
        if (inner) {
            const Tally i = tally(*inner), i_near = tally(*inner, reach_);
            t = {t.points - i.points, t.inside - i.inside};
            near = {near.points - i_near.points, near.inside - i_near.inside};
        }
        if (t.points == 0)
            return;
        if (near.inside == 0)
            source_.fail(pointer, std::string("expected a ") + what +
                                      " within the kernel's reach (2h = " + number(reach_) +
                                      ") of the domain, found all its " + count(t.points) +
                                      " points farther out (" + span(outer) +
                                      "): they could act on no point in it");
        // Behind a face that carries a boundary condition (a paddle, an inflow)
        // a wall is meant to reach on: the floor continues under the paddle's
        // rows. Only points beyond the other faces are worth a word.
        if (t.inside < t.points && beyond_plain_faces(outer, inner))
            warn(pointer, count(t.points - t.inside) + " of its " + count(t.points) +
                              " points lie outside the domain (" + span(outer) +
                              "); they act on the fluid only within the kernel's reach: fine "
                              "for a wall that reaches past a face on purpose");
    }

    bool beyond_plain_faces(const Ranges& outer, const std::optional<Ranges>& inner) const {
        Eigen::Vector3d lo = min_, hi = max_;
        for (const nlohmann::json& b : scene_["boundaries"]) {
            if (!b.contains("face") || !b["face"].is_string())
                continue;
            const std::string face = b["face"].get<std::string>();
            if (face.size() != 2 || face[0] < 'x' || face[0] > 'z')
                continue;  // the boundary refuses it with its own message
            const int axis = face[0] - 'x';
            (face[1] == '-' ? lo : hi)[axis] = face[1] == '-' ? -HUGE_VAL : HUGE_VAL;
        }
        double points = lattice_points(outer),
               inside = lattice_points_inside(outer, lo, hi, dimension_);
        if (inner) {
            points -= lattice_points(*inner);
            inside -= lattice_points_inside(*inner, lo, hi, dimension_);
        }
        return inside < points;
    }

    void tank(const nlohmann::json& tank, const std::string& pointer) {
        lattice_cut(tank, pointer, "tank");
        int layers = static_cast<int>(std::min(tank["layers"].get<double>(), 1e9));
        if (layers == 0)  // as Simulation does, for a support of 2h
            layers = static_cast<int>(std::ceil(reach_ / spacing_ - 1e-9));
        const TankLattice t = tank_lattice(vector_of(tank["min"]), vector_of(tank["max"]), spacing_,
                                           layers, tank["open_top"].get<bool>(), dimension_);
        walls(t.outer, t.inner, pointer, "tank");
    }

    void body(const nlohmann::json& body, const std::string& pointer) {
        Tally all;
        std::string where;
        for (std::size_t k = 0; k < body["boxes"].size(); ++k) {
            const nlohmann::json& b = body["boxes"][k];
            lattice_cut(b, pointer + "/boxes/" + std::to_string(k), "body box");
            const Ranges r = box(b);
            const Tally t = tally(r);
            all.points += t.points;
            all.inside += t.inside;
            if (where.empty() && t.inside < t.points)
                where = span(r);
            overlap_with_fluid(b, pointer + "/boxes/" + std::to_string(k));
        }
        if (all.points == 0)
            return;
        if (all.inside == 0)
            source_.fail(pointer, "expected a body in the domain, found all its " +
                                      count(all.points) + " points outside it: " + where);
        if (all.inside < all.points)
            warn(pointer, count(all.points - all.inside) + " of its " + count(all.points) +
                              " points lie outside the domain (" + where + ")");
    }

    // The fluid is not cut out around a body: a block that overlaps a body's
    // box puts fluid points among the body's, each within a spacing of one,
    // and the first step throws them apart.
    void overlap_with_fluid(const nlohmann::json& body_box, const std::string& pointer) {
        const Eigen::Vector3d b_lo = vector_of(body_box["min"]), b_hi = vector_of(body_box["max"]);
        const nlohmann::json& blocks = scene_["fluid"]["blocks"];
        for (std::size_t f = 0; f < blocks.size(); ++f) {
            const Eigen::Vector3d lo = b_lo.cwiseMax(vector_of(blocks[f]["min"]));
            const Eigen::Vector3d hi = b_hi.cwiseMin(vector_of(blocks[f]["max"]));
            bool apart = false;
            for (int d = 0; d < dimension_; ++d)
                apart = apart || hi[d] - lo[d] <= 1e-9 * spacing_;
            if (apart)
                continue;
            const double inside = lattice_points_inside(box(blocks[f]), lo, hi, dimension_);
            if (inside == 0)
                continue;
            std::string where;
            for (int d = 0; d < dimension_; ++d)
                where += std::string(d ? ", " : "") + "xyz"[d] + " from " + number(lo[d]) + " to " +
                         number(hi[d]);
            warn(pointer, "overlaps /fluid/blocks/" + std::to_string(f) + " (" + where +
                              "): " + count(inside) +
                              " of its fluid points lie inside the body, among the body's own "
                              "points (the fluid is not cut out around a body); move the box or "
                              "the block so that they only touch");
        }
    }

    void probe(const nlohmann::json& point, const std::string& pointer) {
        const Eigen::Vector3d p = vector_of(point);
        for (int d = 0; d < dimension_; ++d)
            if (p[d] < min_[d] || p[d] > max_[d])
                source_.fail(pointer, "expected a point in the domain (min " +
                                          scene_["domain"]["min"].dump() + ", max " +
                                          scene_["domain"]["max"].dump() + "), found " +
                                          point.dump() + ", outside along " + "xyz"[d]);
    }

    void warn(const std::string& pointer, const std::string& message) {
        warnings_.push_back(source_.describe(pointer, message));
    }

    const SceneSource& source_;
    const nlohmann::json& scene_;
    int dimension_;
    Eigen::Vector3d min_, max_;
    double spacing_ = 0, reach_ = 0;
    std::vector<std::string> warnings_, notes_;
};

}  // namespace

PlacementFindings check_placement(const SceneSource& source, const nlohmann::json& scene,
                                  int dimension) {
    return Placement(source, scene, dimension).run();
}

}  // namespace swell
