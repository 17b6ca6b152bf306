#include "run/probes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "fluid/fluid_fields.hpp"
#include "output/sample_schedule.hpp"

namespace swell {

namespace {

Eigen::Vector3d vector_of(const nlohmann::json& v, int dimension) {
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    for (int d = 0; d < dimension; ++d)
        out[d] = v[d].get<double>();
    return out;
}

// The resolved /probes/pressure/K with a normal (checked non-zero by check()).
Probes::FaceSensor face_sensor(const nlohmann::json& p, int dimension) {
    Probes::FaceSensor face;
    face.point = vector_of(p["point"], dimension);
    face.normal = vector_of(p["normal"], dimension).normalized();
    face.min_kernel_sum = p["min_kernel_sum"].get<double>();
    return face;
}

Probes::HeightGauge height_gauge(const nlohmann::json& g, int dimension) {
    Probes::HeightGauge gauge;
    gauge.foot = vector_of(g["foot"], dimension);
    gauge.up = g["up"].get<std::string>()[0] - 'x';
    gauge.length = g["length"].get<double>();
    return gauge;
}

// The volume-weighted kernel sum and pressure sum of the points of `kind`
// within the support of `point`; with a normal, only those whose distance
// along it lies in (side_from, side_to].
struct KernelSums {
    double kernel = 0, pressure = 0;
};
KernelSums kernel_sums(const Simulation& simulation, const Eigen::Vector3d& point,
                       const Eigen::Vector3d* normal, Kind kind = Kind::Fluid, double side_from = 0,
                       double side_to = HUGE_VAL) {
    const auto& particles = simulation.particles();
    const auto& table = simulation.fluid()->table;
    const ConstVectorColumns x = particles.vector(field::position);
    const double* p = particles.scalar(field::pressure);
    const double* rho = particles.scalar(field::density);
    const double* m = particles.scalar(field::mass);
    const int dimension = particles.dimension();
    const double radius2 = table.radius() * table.radius();
    KernelSums sums;
    for (std::size_t j = 0; j < particles.size(); ++j) {
        if (particles.kind()[j] != kind)
            continue;
        double r2 = 0, side = 0;
        for (int d = 0; d < dimension; ++d) {
            const double dx = x.c[d][j] - point[d];
            r2 += dx * dx;
            if (normal)
                side += dx * (*normal)[d];
        }
        if (r2 >= radius2 || (normal && (side <= side_from || side > side_to)))
            continue;
        double w, f;
        table.evaluate(std::sqrt(r2), w, f);
        const double v = w * m[j] / rho[j];
        sums.kernel += v;
        sums.pressure += v * p[j];
    }
    return sums;
}

// The same over the wall points of a face's first layer: within the
// sensor's support, at most a spacing behind the face.
KernelSums first_layer_sums(const Simulation& simulation, const Probes::FaceSensor& sensor) {
    const Eigen::Vector3d behind = -sensor.normal;
    return kernel_sums(simulation, sensor.point, &behind, Kind::Wall, 0.0,
                       simulation.fluid()->spacing);
}

// The nearest wall or rigid point's distance from `point`.
double distance_to_solid(const Simulation& simulation, const Eigen::Vector3d& point) {
    const auto& particles = simulation.particles();
    const ConstVectorColumns x = particles.vector(field::position);
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < particles.size(); ++j) {
        const Kind k = particles.kind()[j];
        if (k != Kind::Wall && k != Kind::Rigid)
            continue;
        double r2 = 0;
        for (int d = 0; d < particles.dimension(); ++d)
            r2 += (x.c[d][j] - point[d]) * (x.c[d][j] - point[d]);
        nearest = std::min(nearest, std::sqrt(r2));
    }
    return nearest;
}

std::string figure(double value) {
    std::ostringstream out;
    out.precision(4);
    out << value;
    return out.str();
}

}  // namespace

Probes::Probes(const nlohmann::json& spec, const std::filesystem::path& file,
               const Simulation& simulation, const std::optional<SeriesLengths>& resume) {
    every_ = spec["every"].get<double>();
    const std::string front = spec["front"].get<std::string>();
    if (front != "none")
        front_axis_ = front[0] - 'x';
    const int dimension = simulation.particles().dimension();
    for (const auto& p : spec["pressure"]) {
        Sensor sensor;
        sensor.point = vector_of(p["point"], dimension);
        if (p.contains("normal"))
            sensor.face = face_sensor(p, dimension);
        sensors_.push_back(sensor);
    }
    for (const auto& g : spec["height"])
        heights_.push_back(height_gauge(g, dimension));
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
    for (std::size_t k = 0; k < sensors_.size(); ++k)
        header << ",pressure_" << k;
    for (std::size_t k = 0; k < gauges_.size(); ++k)
        header << ",surface_" << k;
    for (std::size_t k = 0; k < heights_.size(); ++k)
        header << ",height_" << k;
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
    for (const auto& sensor : sensors_)
        row << ','
            << (sensor.face ? pressure_on_face(simulation, *sensor.face)
                            : pressure_at(simulation, sensor.point));
    for (const auto& g : gauges_)
        row << ',' << surface_height(simulation, g);
    for (const auto& h : heights_)
        row << ',' << water_height(simulation, h);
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
    const KernelSums sums = kernel_sums(simulation, point, nullptr);
    return sums.kernel > 0 ? sums.pressure / sums.kernel : std::numeric_limits<double>::quiet_NaN();
}

double Probes::pressure_on_face(const Simulation& simulation, const FaceSensor& sensor) {
    const KernelSums fluid = kernel_sums(simulation, sensor.point, &sensor.normal);
    if (fluid.kernel <= 0)
        return 0.0;  // dry
    if (simulation.fluid()->wall_density != WallDensity::Rest) {
        const KernelSums wall = first_layer_sums(simulation, sensor);
        if (wall.kernel > 0)
            return wall.pressure / wall.kernel;
    }
    return fluid.kernel >= sensor.min_kernel_sum ? fluid.pressure / fluid.kernel : 0.0;
}

double Probes::water_height(const Simulation& simulation, const HeightGauge& gauge) {
    const auto& particles = simulation.particles();
    const auto& fluid = *simulation.fluid();
    const auto& table = fluid.table;
    const ConstVectorColumns x = particles.vector(field::position);
    const double* rho = particles.scalar(field::density);
    const double* m = particles.scalar(field::mass);
    const int dimension = particles.dimension();
    const double radius = table.radius();
    // The fluid points within the support of the line: across it, closer
    // than the radius; along it, within the line's reach.
    struct Near {
        double across2, along, volume;
    };
    std::vector<Near> near;
    const double bottom = gauge.foot[gauge.up], top = bottom + gauge.length;
    for (std::size_t j = 0; j < particles.size(); ++j) {
        if (particles.kind()[j] != Kind::Fluid)
            continue;
        const double along = x.c[gauge.up][j];
        if (along < bottom - radius || along > top + radius)
            continue;
        double across2 = 0;
        for (int d = 0; d < dimension; ++d)
            if (d != gauge.up)
                across2 += (x.c[d][j] - gauge.foot[d]) * (x.c[d][j] - gauge.foot[d]);
        if (across2 < radius * radius)
            near.push_back({across2, along, m[j] / rho[j]});
    }
    auto colour = [&](double z) {
        double c = 0;
        for (const Near& n : near) {
            const double r2 = n.across2 + (n.along - z) * (n.along - z);
            if (r2 < radius * radius) {
                double w, f;
                table.evaluate(std::sqrt(r2), w, f);
                c += n.volume * w;
            }
        }
        return c;
    };
    // Up from the foot, in steps of a quarter spacing: the water standing on
    // the floor is the first run of samples with c >= 0.5 that starts within
    // a smoothing length of the foot, and its surface the crossing out of it.
    // A drop or a sheet thrown over the gauge, with air under it, is not the
    // water's height (a splash over H1 read 0.23 m at t = 0.6 s in SPHERIC
    // Test 2, where the wires measured none).
    const double dz = 0.25 * fluid.spacing;
    const int samples = static_cast<int>(std::ceil(gauge.length / dz));
    const int first_reach = static_cast<int>(std::ceil(fluid.h / dz));
    bool wet = false;
    double below = 0;
    for (int k = 0; k <= samples; ++k) {
        const double z = std::min(top, bottom + k * dz);
        const double c = colour(z);
        if (!wet) {
            if (c >= 0.5)
                wet = true;
            else if (k >= first_reach)
                return 0.0;  // nothing stands on the floor here
        } else if (c < 0.5) {
            const double z_below = z - dz;
            return z_below + dz * (below - 0.5) / (below - c) - bottom;
        }
        below = c;
    }
    return wet ? gauge.length : 0.0;
}

void Probes::check(const nlohmann::json& spec, const Simulation& simulation,
                   const SceneSource& source) {
    if (!simulation.fluid())
        return;
    const int dimension = simulation.particles().dimension();
    const double h = simulation.fluid()->h, dx = simulation.fluid()->spacing;
    const nlohmann::json& pressure = spec["pressure"];
    for (std::size_t k = 0; k < pressure.size(); ++k) {
        if (!pressure[k].contains("normal"))
            continue;
        const std::string pointer = "/probes/pressure/" + std::to_string(k) + "/normal";
        if (vector_of(pressure[k]["normal"], dimension).norm() == 0)
            source.fail(pointer,
                        "expected a normal pointing from the face into the fluid, "
                        "found the zero vector");
        const FaceSensor face = face_sensor(pressure[k], dimension);
        // A point in the sensor's fluid, clear of the face: no wall or body
        // point may be there (the nearest solid point of a face is at least
        // half a spacing behind it).
        const Eigen::Vector3d inside = face.point + 1.5 * h * face.normal;
        const double solid = distance_to_solid(simulation, inside);
        if (solid < 0.9 * dx)
            source.fail(pointer,
                        "expected the sensor's side of the face to hold fluid, found a wall or "
                        "body point " +
                            figure(solid) +
                            " m from the point 1.5 h along the "
                            "normal: the normal points into the solid (turn it around) or the "
                            "sensor is inside a wall");
    }
    const nlohmann::json& heights = spec["height"];
    for (std::size_t k = 0; k < heights.size(); ++k) {
        const HeightGauge gauge = height_gauge(heights[k], dimension);
        Eigen::Vector3d above_foot = gauge.foot;
        above_foot[gauge.up] += dx;
        const double solid = distance_to_solid(simulation, above_foot);
        if (solid < 0.9 * dx)
            source.fail("/probes/height/" + std::to_string(k) + "/foot",
                        "expected the gauge's foot on or above the floor, found a wall or body "
                        "point " +
                            figure(solid) +
                            " m from the point a spacing above it: the "
                            "foot is inside a wall");
    }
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
