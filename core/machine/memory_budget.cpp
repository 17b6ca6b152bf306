#include "machine/memory_budget.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>

namespace swell {

namespace {

// A control group's limit in bytes ("max" or a number), or infinity.
double cgroup_limit(const char* file) {
    double limit = std::numeric_limits<double>::infinity();
    std::ifstream in(file);
    std::string text;
    if (in >> text) {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (end != text.c_str() && value > 0)
            limit = value;
    }
    return limit;
}

std::string figure(double value, const char* format) {
    if (std::isinf(value))  // a spacing of 1e-300 gives more points than a double counts
        return "over 1e308";
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

}  // namespace

double machine_memory_bytes() {
    static const double bytes = [] {
        const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
        double physical = pages > 0 && page > 0 ? static_cast<double>(pages) * page
                                                : std::numeric_limits<double>::infinity();
        // cgroup v2, then v1 (whose "no limit" is a huge number, above the physical memory).
        physical = std::min(physical, cgroup_limit("/sys/fs/cgroup/memory.max"));
        physical = std::min(physical, cgroup_limit("/sys/fs/cgroup/memory/memory.limit_in_bytes"));
        return physical;
    }();
    return bytes;
}

double neighbours_within_support(int dimension, double smoothing_ratio) {
    const double r = 2.0 * smoothing_ratio;  // the support's radius in spacings
    return dimension == 2 ? std::numbers::pi * r * r : 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

double bytes_per_point(std::size_t columns, double neighbours) {
    const double kind_and_id = 1 + 8;
    const double search = 100;
    return 8.0 * static_cast<double>(columns) + kind_and_id + search + 12.0 * neighbours;
}

std::string format_bytes(double bytes) {
    static const char* const units[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
    int unit = 0;
    while (unit < 6 && bytes >= 1000) {
        bytes /= 1000;
        ++unit;
    }
    if (bytes >= 1000)  // past exabytes
        return figure(bytes * 1e18, "%.3g") + " bytes";
    return figure(bytes, unit == 0 ? "%.0f " : "%.3g ") + units[unit];
}

std::optional<std::string> memory_shortfall(double points, double bytes_each, double cells) {
    const double memory = machine_memory_bytes();
    const double budget = memory_share * memory;
    // No points take no bytes, even at an infinite size each (0 x inf is NaN).
    const double bytes =
        (points > 0 ? points * bytes_each : 0.0) + (cells > 0 ? cells * bytes_per_cell : 0.0);
    const bool too_many = !(points <= max_run_points);  // NaN too
    const bool too_many_cells = !(cells <= max_cells);
    if (!too_many && !too_many_cells && bytes <= budget)
        return std::nullopt;
    std::string why = "about " + figure(points, "%.3g") + " points at about " +
                      figure(bytes_each, "%.0f") + " bytes a point";
    if (cells > 0)
        why += " and about " + figure(cells, "%.3g") + " cells of the neighbour search at " +
               figure(bytes_per_cell, "%.0f") + " bytes a cell";
    why += ", about " + format_bytes(bytes);
    if (too_many && bytes <= budget)
        return why + ", more than the " + figure(max_run_points, "%.0f") +
               " points a run can number (32-bit neighbour indices)";
    if (too_many_cells && bytes <= budget)
        return why + ", more than the " + figure(max_cells, "%.0f") +
               " cells the neighbour search can number (the domain is too large for the spacing)";
    return why + "; this machine's memory is " + format_bytes(memory) +
           ", of which a run may take " + figure(100 * memory_share, "%.0f") + "% (" +
           format_bytes(budget) + ")";
}

}  // namespace swell
