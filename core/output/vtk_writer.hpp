// ParaView output: one VTK XML UnstructuredGrid (.vtu) per frame, with the
// points as vertex cells, and a .pvd collection that opens them as one time
// series. Arrays are stored raw in an appended block (fast to write and read).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "swell/particle_store.hpp"

namespace swell {

class VtkSeries {
  public:
    explicit VtkSeries(std::filesystem::path folder) : folder_(std::move(folder)) {}
    // Writes frames/frame_NNNNNN.vtu with position, every other field, kind and
    // id, and rewrites the .pvd collection.
    void write_frame(const ParticleStore& particles, double time);
    std::size_t frames() const { return entries_.size(); }

  private:
    std::filesystem::path folder_;
    std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace swell
