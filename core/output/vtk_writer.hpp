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
    // A frame's time and its file, relative to the run folder.
    using Entry = std::pair<double, std::string>;

    explicit VtkSeries(std::filesystem::path folder) : folder_(std::move(folder)) {}
    // Writes frames/frame_NNNNNN.vtu with position, every other field, kind and
    // id, and rewrites the .pvd collection.
    void write_frame(const ParticleStore& particles, double time);
    std::size_t frames() const { return entries_.size(); }
    const std::vector<Entry>& entries() const { return entries_; }

    // A resumed run: the frames written up to its checkpoint. Rewrites the
    // .pvd with just these and removes the frame files after them (written
    // by the interrupted run after its checkpoint; the resumed run writes
    // them again, the same).
    void resume(std::vector<Entry> entries);
    // Removes frames/frame_NNNNNN.vtu from number `from` on (and, from 0,
    // particles.pvd): what an earlier run in the same folder left beyond
    // what this one writes.
    static void remove_frames(const std::filesystem::path& folder, std::size_t from = 0);

  private:
    void write_collection() const;

    std::filesystem::path folder_;
    std::vector<Entry> entries_;
};

}  // namespace swell
