// Probes: time series of measured quantities (the surge front, the pressure at
// points), written to probes.csv in the run folder.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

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
    bool active() const { return front_axis_ >= 0 || !points_.empty() || !gauges_.empty(); }
    // Samples when due (and always when force is set).
    void sample(const Simulation& simulation, bool force = false);
    // Adds the file's length to `lengths` (nothing when there is no file).
    void record(SeriesLengths& lengths) const;

    // The largest coordinate of a fluid point along `axis`, plus half a spacing.
    static double surge_front(const Simulation& simulation, int axis);
    // Shepard-normalised SPH interpolation of the fluid's pressure at `point`;
    // NaN when no fluid point is within the support.
    static double pressure_at(const Simulation& simulation, const Eigen::Vector3d& point);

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
    std::vector<Eigen::Vector3d> points_;
    std::vector<SurfaceGauge> gauges_;
    std::unique_ptr<SeriesFile> out_;  // absent when nothing is asked for
};

}  // namespace swell
