// What a run's points may take of this machine's memory.
//
// A scene with a spacing a thousand times too small asks for a billion times
// the points; allocating them ended in "internal error: std::bad_alloc" or
// in the kernel's OOM killer. The scene loader counts the points first
// (scene/point_estimate.hpp) and the particle store checks every addition
// (ParticleStore::check_room_for), both against this budget, so that such a
// scene is refused as bad input with the figures.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace swell {

// The share of the machine's memory a run's points may take.
inline constexpr double memory_share = 0.8;

// The most points a run can have: the neighbour list numbers them in 32 bits.
inline constexpr double max_run_points = 4294967295.0;
// The most cells the neighbour search can number (32-bit signed cell indices).
inline constexpr double max_cells = 2147483647.0;
// Bytes of one cell of the neighbour search's table (its first point's place).
inline constexpr double bytes_per_cell = 4;

// The memory this process can have: the physical memory, or its control
// group's limit where that is lower (a container's). Read once.
double machine_memory_bytes();

// Neighbours of a point within a support of 2h, h = smoothing_ratio x
// spacing, on a full lattice: pi (2 ratio)^2 in 2D, 4/3 pi (2 ratio)^3 in 3D
// (2h is the support of both shipped kernels).
double neighbours_within_support(int dimension, double smoothing_ratio);

// The bytes one point takes in a run: its store columns (a double each), its
// kind and id, the neighbour search's arrays (cells, order, wrapped and sorted
// positions: about 100 bytes), and per neighbour the list's 4-byte index and
// the pair loops' 8-byte kernel factor.
double bytes_per_point(std::size_t columns, double neighbours);

// "3.1 GB", "280 PB": bytes as a person reads them (powers of 1000).
std::string format_bytes(double bytes);

// Nothing when `points` at `bytes_each`, with `cells` of the neighbour
// search's table (4 bytes each), fit the budget; else why not, e.g. "about
// 1.2e+12 points at about 310 bytes a point, about 372 TB; this machine's
// memory is 23.4 GB, of which a run may take 80% (18.7 GB)".
std::optional<std::string> memory_shortfall(double points, double bytes_each, double cells = 0);

}  // namespace swell
