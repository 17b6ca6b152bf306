// Files written whole or not at all: the text goes to NAME.tmp, then is
// renamed over NAME, so a crash never leaves a truncated file that looks
// complete: NAME is the old version or the new one. A NAME.tmp left by a
// killed write is removed when the run folder is resumed. Every whole file a
// run writes goes through here: the resolved scene, the frames and the .pvd,
// checkpoints, summary.json, a sweep's sweep.json. Whole files are read back
// through here too (scenes, sweep files, checkpoints, summaries).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace swell {

// Against a power cut too, the data must reach the disk (fsync) before the
// rename; that costs from a millisecond to a tenth of a second on a busy
// disk, so only the files a resume depends on ask for it (checkpoints, the
// summary, the resolved scene), not every frame.
enum class Sync { to_disk, none };

void write_file_atomically(const std::filesystem::path& file, const std::string& contents,
                           Sync sync = Sync::none);

// The whole contents of `file` (as bytes), or nothing when it cannot be
// opened: the caller says what it was looking for.
std::optional<std::string> read_whole_file(const std::filesystem::path& file);

}  // namespace swell
