// Probes: time series of measured quantities (the surge front, the pressure at
// points and on faces, the free surface's height), written to probes.csv in
// the run folder.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "json/scene_source.hpp"
#include "output/series_file.hpp"
#include "simulation/simulation.hpp"

namespace swell {

class Probes {
  public:
    // `spec` is the resolved /probes object. No file is made when it asks for
    // nothing. With `resume`, the file is cut back to its recorded length and
    // sampling continues after the simulation's current step (already sampled).
    Probes(const nlohmann::json& spec, const std::filesystem::path& file,
           const Simulation& simulation, const std::optional<SeriesLengths>& resume);
    bool active() const {
        return front_axis_ >= 0 || !sensors_.empty() || !gauges_.empty() || !heights_.empty();
    }
    // Samples when due (and always when force is set).
    void sample(const Simulation& simulation, bool force = false);
    // Adds the file's length to `lengths` (nothing when there is no file).
    void record(SeriesLengths& lengths) const;

    // The largest coordinate of a fluid point along `axis`, plus half a spacing.
    static double surge_front(const Simulation& simulation, int axis);
    // Shepard-normalised SPH interpolation of the fluid's pressure at `point`;
    // NaN when no fluid point is within the support.
    static double pressure_at(const Simulation& simulation, const Eigen::Vector3d& point);

    // A pressure sensor on a face (a wall's or a body's). On a wall whose
    // points carry a pressure (/fluid/wall_density "continuity" or
    // "extrapolated"), it reads the wall's own pressure: the
    // Shepard-normalised interpolation over the wall points of the face's
    // first layer (within a spacing behind it), which is what the wall pushes
    // the fluid with. Walls by continuity hold the fluid about h off their
    // face, so the fluid's own interpolation there has too little fluid in its
    // support to be read (a gap of 1.65 spacings measured in SPHERIC Test 2 at
    // h = sqrt(3) dx). Elsewhere (rest-density walls, a body's face) it reads
    // the fluid's interpolation over the points on the face's side only,
    // (x_j - point) . normal > 0, so that fluid around the face's edge or
    // behind it does not reach it, and 0 while their kernel sum sum_j V_j W is
    // below `min_kernel_sum` (a wet sensor on a face has about 0.5). Either
    // way a sensor with no fluid on its side within the support reads 0, the
    // atmosphere's gauge pressure, as a dry transducer.
    struct FaceSensor {
        Eigen::Vector3d point = Eigen::Vector3d::Zero();
        Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, into the fluid
        double min_kernel_sum = 0;
    };
    static double pressure_on_face(const Simulation& simulation, const FaceSensor& sensor);

    // A water-height gauge along a line (a wave gauge's wire): from `foot`
    // along the axis `up`, the height above the foot where the fluid's kernel
    // sum c = sum_j V_j W, going up from the foot, first falls below 0.5 (the
    // free surface, where half the support is filled), the water having
    // reached 0.5 within a smoothing length of the foot; a drop above the
    // water, with air under it, does not count. c moves continuously with the
    // points, so the height does too, unlike a count of points; 0 when no
    // water stands on the floor there, `length` when the line's top is under.
    struct HeightGauge {
        Eigen::Vector3d foot = Eigen::Vector3d::Zero();
        int up = 1;
        double length = 0;
    };
    static double water_height(const Simulation& simulation, const HeightGauge& gauge);

    // Refuses, as bad input naming the probe's place in the scene, a face
    // sensor or height gauge that cannot measure: a sensor whose side of the
    // face is solid (wall or body points where its fluid should be), a gauge
    // whose foot lies inside a wall. Run before anything is written (and by
    // `swell validate`).
    static void check(const nlohmann::json& spec, const Simulation& simulation,
                      const SceneSource& source);

    // A wave gauge: the free surface's height over a box, taken from the
    // volume of fluid in it (sum of m/rho) rather than from the highest point,
    // so that a drop thrown up by a splash does not read as the surface.
    struct SurfaceGauge {
        Eigen::Vector3d min, max;
        int up = 1;
    };
    static double surface_height(const Simulation& simulation, const SurfaceGauge& gauge);

  private:
    double every_ = 0, next_ = 0;
    long long last_step_ = -1;
    int front_axis_ = -1;
    // A pressure probe: at a point, or on a face when it has a normal.
    struct Sensor {
        Eigen::Vector3d point = Eigen::Vector3d::Zero();
        std::optional<FaceSensor> face;
    };
    std::vector<Sensor> sensors_;
    std::vector<SurfaceGauge> gauges_;
    std::vector<HeightGauge> heights_;
    std::unique_ptr<SeriesFile> out_;  // absent when nothing is asked for
};

}  // namespace swell
