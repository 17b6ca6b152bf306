// Leaks: the fluid points that cross into a solid wall. A wall is made of
// points, and SPH holds fluid back from them only by pressure, so a wall
// leaks when the pressure it feels is too weak (docs/method.md, section 3.3:
// the paper's rest-density walls let about 2.7 points a step through the
// surfing channel's floor). Counting the crossings every step is what shows whether a
// wall model holds.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swell/domain.hpp"
#include "swell/particle_store.hpp"

namespace swell {

// Where the path p0 -> p1 enters the open box (lo, hi) from outside it: at
// p0 + t (p1 - p0), through the face normal to `axis` at coordinate `face`.
// A point that starts inside has already crossed and does not enter again;
// one that goes through the box within the step does.
struct BoxEntry {
    double t = 0;
    int axis = 0;
    double face = 0;
};
std::optional<BoxEntry> path_entry(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                   const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                   int dimension);

// The walls of a domain by name (several boxes may share one), the running
// count of fluid points that crossed into each, and optionally (scene:
// /fluid/no_penetration) a correction that holds them back: a point whose
// step would take it into a wall keeps its distance from the wall's face
// from before the step and moves only along it, its velocity into the wall
// cancelled (an inelastic wall; no energy is added). Not onto the face
// itself: there a point is half a spacing from the wall's first row and is
// caught again at every step (the sheet that blew up the quick steady wave,
// docs/decisions.md). It is the backstop of a wall model that almost holds: with the
// extrapolated walls the surfing channel's floor still let through about one
// point in ten steps (docs/decisions.md); a point put back is counted as held
// back, not as crossed, so the two counts together show how well the walls'
// pressure holds.
class WallCrossings {
  public:
    WallCrossings() = default;
    WallCrossings(const Domain& domain, bool hold_back);

    // After the drift of a step of length dt: every fluid point moved from
    // x - u_half dt to x, where x is not yet wrapped on periodic axes.
    void count(ParticleStore& particles, const Domain& domain, double dt);

    const std::vector<std::string>& names() const { return names_; }
    const std::vector<std::int64_t>& crossed() const { return crossed_; }
    const std::vector<std::int64_t>& held_back() const { return held_back_; }
    std::int64_t total_crossed() const;
    std::int64_t total_held_back() const;
    // A checkpoint's counts, in the order of names() (as many: checked by the caller).
    void restore(const std::vector<std::int64_t>& crossed,
                 const std::vector<std::int64_t>& held_back);

  private:
    std::vector<std::string> names_;
    std::vector<std::size_t> name_of_region_;  // index into names_ for each domain.walls[r]
    std::vector<std::int64_t> crossed_, held_back_;
    bool hold_back_ = false;
};

}  // namespace swell
