#include "run/probes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "fluid/fluid_fields.hpp"
#include "output/sample_schedule.hpp"

namespace swell {

Probes::Probes(const nlohmann::json& spec, const std::filesystem::path& file,
               const Simulation& simulation, const std::optional<SeriesLengths>& resume) {
    every_ = spec["every"].get<double>();
    const std::string front = spec["front"].get<std::string>();
    if (front != "none")
        front_axis_ = front[0] - 'x';
    for (const auto& p : spec["pressure"]) {
        Eigen::Vector3d point = Eigen::Vector3d::Zero();
        for (int d = 0; d < simulation.particles().dimension(); ++d)
            point[d] = p["point"][d].get<double>();
        points_.push_back(point);
    }
    for (const auto& g : spec["surface"]) {
        SurfaceGauge gauge;
        gauge.min = gauge.max = Eigen::Vector3d::Zero();
        for (int d = 0; d < simulation.particles().dimension(); ++d) {
            gauge.min[d] = std::min(g["min"][d].get<double>(), g["max"][d].get<double>());
            gauge.max[d] = std::max(g["min"][d].get<double>(), g["max"][d].get<double>());
        }
        gauge.up = g["up"].get<std::string>()[0] - 'x';
        gauges_.push_back(gauge);
    }
    if (!active())
        return;
    std::ostringstream header;
    header << "time,step";
    if (front_axis_ >= 0)
        header << ",front_" << front;
    for (std::size_t k = 0; k < points_.size(); ++k)
        header << ",pressure_" << k;
    for (std::size_t k = 0; k < gauges_.size(); ++k)
        header << ",surface_" << k;
    out_ = std::make_unique<SeriesFile>(file, header.str(), resume);
    if (resume) {  // the checkpoint's step was sampled (or not due) before it was written
        last_step_ = simulation.steps();
        next_ = next_sample_time(every_, simulation.time(), 1e-9 * simulation.time_step());
    }
}

void Probes::sample(const Simulation& simulation, bool force) {
    if (!active() || !simulation.fluid() || last_step_ == simulation.steps())
        return;
    const bool due = simulation.time() + 1e-9 * simulation.time_step() >= next_;
    if (!due && !force)
        return;
    if (every_ > 0)
        while (next_ <= simulation.time() + 1e-9 * simulation.time_step())
            next_ += every_;
    last_step_ = simulation.steps();
    std::ostringstream row;
    row.precision(10);
    row << simulation.time() << ',' << simulation.steps();
    if (front_axis_ >= 0)
        row << ',' << surge_front(simulation, front_axis_);
    for (const auto& p : points_)
        row << ',' << pressure_at(simulation, p);
    for (const auto& g : gauges_)
        row << ',' << surface_height(simulation, g);
    out_->write_row(row.str());
}

void Probes::record(SeriesLengths& lengths) const {
    if (out_)
        out_->record(lengths);
}

double Probes::surge_front(const Simulation& simulation, int axis) {
    const auto& particles = simulation.particles();
    const double* x = particles.vector(field::position).c[axis];
    double front = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < particles.size(); ++i)
        if (particles.kind()[i] == Kind::Fluid)
            front = std::max(front, x[i]);
    return front + 0.5 * simulation.fluid()->spacing;
}

double Probes::pressure_at(const Simulation& simulation, const Eigen::Vector3d& point) {
    const auto& particles = simulation.particles();
    const auto& table = simulation.fluid()->table;
    const ConstVectorColumns x = particles.vector(field::position);
    const double* p = particles.scalar(field::pressure);
    const double* rho = particles.scalar(field::density);
    const double* m = particles.scalar(field::mass);
    double weighted = 0, weights = 0;
    for (std::size_t j = 0; j < particles.size(); ++j) {
        if (particles.kind()[j] != Kind::Fluid)
            continue;
        double r2 = 0;
        for (int d = 0; d < particles.dimension(); ++d)
            r2 += (point[d] - x.c[d][j]) * (point[d] - x.c[d][j]);
        if (r2 >= table.radius() * table.radius())
            continue;
        double w, f;
        table.evaluate(std::sqrt(r2), w, f);
        const double volume_weight = w * m[j] / rho[j];
        weighted += p[j] * volume_weight;
        weights += volume_weight;
    }
    return weights > 0 ? weighted / weights : std::numeric_limits<double>::quiet_NaN();
}

double Probes::surface_height(const Simulation& simulation, const SurfaceGauge& gauge) {
    const auto& particles = simulation.particles();
    const int dimension = particles.dimension();
    const ConstVectorColumns x = particles.vector(field::position);
    const double* rho = particles.scalar(field::density);
    const double* m = particles.scalar(field::mass);
    double volume = 0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (particles.kind()[i] != Kind::Fluid)
            continue;
        bool inside = true;
        for (int d = 0; d < dimension && inside; ++d)
            inside = x.c[d][i] >= gauge.min[d] && x.c[d][i] < gauge.max[d];
        if (inside)
            volume += m[i] / rho[i];
    }
    double section = 1;
    for (int d = 0; d < dimension; ++d)
        if (d != gauge.up)
            section *= gauge.max[d] - gauge.min[d];
    return gauge.min[gauge.up] + volume / section;
}

}  // namespace swell
