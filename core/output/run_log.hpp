// The log of a run or a sweep: every message to the console (short, with
// `console_prefix`) and to a file in the run folder (with the time), flushed
// at each line so that a killed run's log is complete to its last message.
// `quiet` (--quiet) leaves the console warnings and errors only; the file
// gets every message either way.
#pragma once

#include <spdlog/spdlog.h>

#include <filesystem>
#include <memory>
#include <string>

namespace swell {

std::shared_ptr<spdlog::logger> make_run_log(const std::string& name,
                                             const std::filesystem::path& file,
                                             const std::string& console_prefix, bool append,
                                             bool quiet = false);

}  // namespace swell
