// Files written whole or not at all: the text goes to NAME.tmp, then is
// renamed over NAME, so a crash never leaves a truncated file that looks complete.
#pragma once

#include <filesystem>
#include <string>

namespace swell {

void write_file_atomically(const std::filesystem::path& file, const std::string& contents);

}  // namespace swell
