// One CSV time series per rigid body: <name>.csv in the run folder.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "output/series_file.hpp"
#include "simulation/simulation.hpp"

namespace swell {

class BodySeries {
  public:
    // Rows every `every` seconds of simulated time (0: every step). With
    // `resume`, each file is cut back to its recorded length and rows continue
    // after the simulation's current step (already written or not due).
    BodySeries(const Simulation& simulation, const std::filesystem::path& folder, double every,
               const std::optional<SeriesLengths>& resume);
    // One row per body: time, position, velocity, orientation (quaternion and
    // x-y-z angles), angular velocity, the fluid's force and torque, the total
    // force, the integrator's iterations, and the controller's report.
    void write(const Simulation& simulation, bool force = false);
    // Adds each file's length to `lengths`.
    void record(SeriesLengths& lengths) const;

  private:
    double every_ = 0, next_ = 0;
    long long last_step_ = -1;
    std::vector<std::unique_ptr<SeriesFile>> files_;
    std::vector<std::vector<std::string>> report_columns_;
};

}  // namespace swell
