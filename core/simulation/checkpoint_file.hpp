// The checkpoint container: a JSON header and named binary blobs, sealed with
// a checksum. Layout (little-endian, as the machines we run on):
//
//   "SWELLCKP"           8 bytes, the magic
//   format version       uint32
//   header length H      uint64
//   header               H bytes of JSON; header["blobs"] lists each blob's name and size
//   blobs                in the header's order
//   checksum             uint64, FNV-1a over every byte before it
//
// What goes into the header and blobs is the simulation's business
// (simulation_checkpoint.cpp); this file only guarantees that what is read is
// exactly what was written, or a clear refusal.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace swell {

constexpr std::uint32_t checkpoint_format_version = 1;

struct CheckpointContents {
    nlohmann::json header = nlohmann::json::object();
    std::vector<std::pair<std::string, std::string>> blobs;  // name, raw bytes

    const std::string& blob(const std::string& name) const;  // throws InputError when missing
};

// Writes atomically (temporary file, then rename).
void write_checkpoint_file(const std::filesystem::path& file, const CheckpointContents& contents);
// Throws InputError naming the file and what is wrong: not a checkpoint,
// another format version, truncated, corrupt (checksum), unreadable.
CheckpointContents read_checkpoint_file(const std::filesystem::path& file);
// The same, from bytes already in memory (`name` is used in messages).
CheckpointContents parse_checkpoint(const std::string& bytes, const std::string& name);

}  // namespace swell
