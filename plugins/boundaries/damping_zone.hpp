// A damping zone (plugin type "damping_zone"): a box at the far end of a wave
// tank in which the fluid's velocity is relaxed towards zero, more the deeper
// into the box, so that waves die there instead of coming back from the end
// wall (a numerical beach, as DualSPHysics's damping zones and the sponge
// layers of other codes). In the box, after each step, every fluid point's
// velocity is multiplied by exp(-strength s^2 tau), s = 0 at the zone's start
// along `axis` and 1 at its end: gentle where waves enter, strong at the wall.
#pragma once

#include <swell/swell.hpp>

namespace swell::plugins {

class DampingZone final : public BoundaryCondition {
  public:
    static constexpr const char* type_name = "damping_zone";
    static constexpr const char* summary =
        "a box in which the fluid's velocity is relaxed towards zero (a numerical beach)";
    static std::vector<ParameterSpec> parameters();
    DampingZone(const Parameters& parameters, const PluginContext& context);

    void after_integration(StepContext& context) override;

  private:
    Eigen::Vector3d min_, max_;
    int axis_ = 0;
    bool towards_max_ = true;  // s grows towards max along the axis
    double strength_ = 0;
};

}  // namespace swell::plugins
