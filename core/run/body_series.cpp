#include "run/body_series.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "output/sample_schedule.hpp"

namespace swell {

namespace {
// The controller's named values; what it throws is reported as its fault.
std::map<std::string, double> report_of(const RigidBody& b, const Simulation& simulation) {
    return call_plugin(
        b.controller_origin,
        CallSite::run("writing the body's series", simulation.steps(), simulation.time()),
        [&] { return b.controller->report(); });
}
}  // namespace

BodySeries::BodySeries(const Simulation& simulation, const std::filesystem::path& folder,
                       double every, const std::optional<SeriesLengths>& resume)
    : every_(every) {
    for (const auto& b : simulation.bodies()) {
        std::string header =
            "time,x,y,z,vx,vy,vz,qw,qx,qy,qz,angle_x,angle_y,angle_z,wx,wy,wz,"
            "fluid_fx,fluid_fy,fluid_fz,fluid_tx,fluid_ty,fluid_tz,fx,fy,fz,iterations,held";
        std::vector<std::string> columns;
        if (b.controller)
            for (const auto& [name, value] : report_of(b, simulation))
                columns.push_back(name);
        for (const auto& c : columns)
            header += ',' + c;
        files_.push_back(std::make_unique<SeriesFile>(folder / (b.name + ".csv"), header, resume));
        report_columns_.push_back(columns);
    }
    if (resume) {
        last_step_ = simulation.steps();
        next_ = next_sample_time(every_, simulation.time(), 1e-9 * simulation.time_step());
    }
}

void BodySeries::write(const Simulation& simulation, bool force) {
    const auto& bodies = simulation.bodies();
    if (bodies.empty() || last_step_ == simulation.steps())
        return;
    const double slack = 1e-9 * simulation.time_step();
    if (!force && simulation.time() + slack < next_)
        return;
    if (every_ > 0)
        while (next_ <= simulation.time() + slack)
            next_ += every_;
    last_step_ = simulation.steps();
    for (std::size_t k = 0; k < bodies.size(); ++k) {
        const RigidBody& b = bodies[k];
        const RigidBodyState& s = b.state;
        std::ostringstream out;
        out.precision(12);
        const Eigen::Quaterniond q(s.orientation);
        // Angles [rad] of the rotation from the body's unrotated pose, Q = R R0^T = Rz(c) Ry(b)
        // Rx(a) (x, then y, then z, as in /bodies/N/rotation_degrees), each in (-pi, pi].
        const Eigen::Matrix3d turn = s.orientation * b.initial_orientation.transpose();
        const Eigen::Vector3d angles(std::atan2(turn(2, 1), turn(2, 2)),
                                     std::asin(std::clamp(-turn(2, 0), -1.0, 1.0)),
                                     std::atan2(turn(1, 0), turn(0, 0)));
        auto row = [&](const Eigen::Vector3d& v) {
            out << ',' << v[0] << ',' << v[1] << ',' << v[2];
        };
        out << simulation.time();
        row(s.position);
        row(s.velocity);
        out << ',' << q.w() << ',' << q.x() << ',' << q.y() << ',' << q.z();
        out << ',' << angles[0] << ',' << angles[1] << ',' << angles[2];
        row(s.angular_velocity);
        row(b.fluid_loads.force);
        row(b.fluid_loads.torque);
        row(b.total_loads.force);
        out << ',' << b.report.iterations << ',' << (b.free_at(simulation.time()) ? 0 : 1);
        if (b.controller) {
            const auto report = report_of(b, simulation);
            for (const auto& c : report_columns_[k]) {
                auto it = report.find(c);
                out << ',' << (it == report.end() ? 0.0 : it->second);
            }
        }
        files_[k]->write_row(out.str());
    }
}

void BodySeries::record(SeriesLengths& lengths) const {
    for (const auto& f : files_)
        f->record(lengths);
}

}  // namespace swell
