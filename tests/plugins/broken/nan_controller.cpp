// A controller whose forces are NaN from time `at` on. Left unchecked, the NaN
// would move the body, then its points, then the fluid, and the run would
// stop steps later on a "blown-up" fluid point; the core must name the
// controller at the step it returned the NaN.
#include <limits>

#include <swell/swell.hpp>

struct NanForces : swell::Controller {
    static constexpr const char* type_name = "nan_forces";
    static constexpr const char* summary = "returns a NaN force from time `at` on";
    static std::vector<swell::ParameterSpec> parameters() {
        return {swell::number("at").default_value(0.0).unit_of("s").describe("when to start")};
    }
    NanForces(const swell::Parameters& p, const swell::PluginContext&) : at_(p.number("at")) {}
    std::vector<swell::PointForce> update(const swell::RigidBodyState&, double time,
                                          double) override {
        swell::PointForce f;
        f.force = Eigen::Vector3d(0, time >= at_ ? std::numeric_limits<double>::quiet_NaN() : 0, 0);
        return {f};
    }

  private:
    double at_;
};

SWELL_PLUGIN("nan_controller", "1.0") {
    registrar.add<NanForces>();
}
