// Names that become file and folder names: a scene's (its run folder
// runs/NAME), a sweep member's (DIR/NAME), a rigid body's (NAME.csv).
//
// Letters, digits, '_' and '-' only: such a name cannot leave the folder it
// is put in ("../../x" made `swell run` write outside runs/), means the same
// on every file system and needs no quoting in a shell.
#pragma once

#include <string>

namespace swell {

// What messages say a plain name is.
inline constexpr const char* plain_name_rule = "letters, digits, '_' and '-'";

bool is_plain_name(const std::string& name);

// A plain name made from text that was not chosen as a name (a file's stem,
// for a scene or a sweep that names itself no other way): every other byte
// becomes '_', so "my scene.v2" gives "my_scene_v2"; empty text gives `fallback`.
std::string plain_name_from(const std::string& text, const std::string& fallback);

}  // namespace swell
