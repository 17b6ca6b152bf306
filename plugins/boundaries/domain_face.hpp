// A face of the simulation box ("x-", "y+", ...) and a rectangle on it, shared
// by the boundary conditions that act on part of a face (inflow, wall_patch).
#pragma once

#include <string>
#include <vector>

#include <swell/swell.hpp>

namespace swell::plugins {

struct DomainFace {
    int axis = 0;       // the face's normal axis
    double inward = 1;  // +1 on a min face (the domain lies towards +axis), -1 on a max face

    // The parameters "face", "min" and "max" of a rectangle on a face;
    // `what` says what the rectangle is ("the inflow", "the wall").
    static std::vector<ParameterSpec> rectangle_parameters(const std::string& what);
    // The face named by parameter "face" of a boundary condition of `type`;
    // throws std::invalid_argument when the scene has no fluid or the face
    // does not exist in its dimension (z in 2D).
    static DomainFace of(const Parameters& parameters, const PluginContext& context,
                         const char* type);
    double coordinate(const Domain& domain) const {
        return inward > 0 ? domain.min[axis] : domain.max[axis];
    }
    // Distance from the face to x, positive outside the domain.
    double depth(const Domain& domain, double x_axis) const {
        return inward * (coordinate(domain) - x_axis);
    }
};

// Points at cell centres of a rectangle on a face, `layers` rows deep outside
// it: row k (0 = against the face) lies at depth (k + 1/2) spacing. The
// rectangle is given by the box [min, max]; its extent along the normal must be
// zero and lie on the face, and along the face it must overlap the domain
// (checked: a box elsewhere is a mistake in the scene); it may reach past
// the domain's edge along the face (a wall under an inflow layer).
class FacePatch {
  public:
    FacePatch(const DomainFace& face, const Eigen::Vector3d& min, const Eigen::Vector3d& max,
              double spacing, int dimension);
    // Throws std::invalid_argument when the rectangle is not on the face or
    // lies entirely beyond its edge.
    void check_on(const Domain& domain) const;
    // The cell centres of one row at `depth` outside the face.
    std::vector<Eigen::Vector3d> row(const Domain& domain, double depth) const;
    std::size_t points_per_row() const;
    // The solid box of `thickness` behind the rectangle (the rows fill it).
    WallRegion solid(const Domain& domain, double thickness, const std::string& name) const;
    // The points of `layers` rows, saturated at the largest std::size_t: for
    // ParticleStore::check_room_for before any row is made.
    std::size_t points_in(int layers) const;

  private:
    DomainFace face_;
    Eigen::Vector3d min_, max_;
    double spacing_;
    int dimension_;
    std::array<long long, 3> count_{1, 1, 1};
};

// Adds `points` of `kind` with the given velocity, density and mass; returns the first index.
std::size_t add_points(ParticleStore& particles, const std::vector<Eigen::Vector3d>& points,
                       Kind kind, const Eigen::Vector3d& velocity, double density, double mass);

// The index N of a boundary condition at "/boundaries/N", plus one: the value
// its ghosts carry in the "ghost_source" field (0: owned by none).
double ghost_source_code(const std::string& pointer);
// Declares "ghost_source" unless a condition before did.
void declare_ghost_source(ParticleStore& particles);
constexpr const char* ghost_source = "ghost_source";

// Throws unless the scene has a fluid (points need its spacing, density and fields).
void require_fluid(const PluginContext& context, const char* type);

}  // namespace swell::plugins
