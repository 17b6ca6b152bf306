// An append-only CSV series (series.csv, probes.csv, BODY.csv). Such a file
// grows by a row per sample and cannot be renamed into place each time, so
// "written atomically" means, for it:
//  - each row is written whole with one write and flushed at once, so a
//    crash leaves every row before it intact and at most a part of the last;
//  - every resumable checkpoint records each series file's length when it
//    was written (SeriesLengths), and `swell run --resume` cuts the file back
//    to that length: the rows after the checkpoint and any partial row go,
//    and the resumed run appends exactly what the uninterrupted run wrote;
//  - summary.json, written atomically after everything else, is what says
//    the series are complete.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>

namespace swell {

// Each series file's length in bytes, by file name (no folder).
using SeriesLengths = std::map<std::string, std::uint64_t>;

class SeriesFile {
  public:
    // A new run (`resume` empty) replaces the file with the header line
    // (given without its newline). A resumed run checks that the file starts
    // with that header and is at least as long as the length recorded for it,
    // cuts it to that length and appends after it; throws InputError naming
    // the file, what was expected and what was found otherwise.
    SeriesFile(const std::filesystem::path& file, const std::string& header,
               const std::optional<SeriesLengths>& resume);

    // Appends one row (given without its newline) and flushes it. Throws
    // RunError when the write fails (disk full).
    void write_row(const std::string& row);

    // Adds this file's current length to `lengths`.
    void record(SeriesLengths& lengths) const;

  private:
    std::filesystem::path file_;
    std::ofstream out_;
    std::uint64_t bytes_ = 0;
};

}  // namespace swell
