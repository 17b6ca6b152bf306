// `swell sweep`: the members of a sweep file, each run in its own folder of
// the sweep folder, one after the other, so that the sweep can be stopped
// and started again at no cost:
//  - a member whose folder's summary says "finished" (or "failed": it would
//    fail the same way) is skipped;
//  - a member with a rolling checkpoint and no finished summary (interrupted,
//    or killed) is resumed from it, exactly as `swell run --resume` would;
//  - any other member runs from the start (again, if it was killed before
//    its first rolling checkpoint);
//  - SIGINT or SIGTERM stops the member running (it writes its checkpoint)
//    and the sweep with it.
// Every member's scene is loaded and checked before the first runs, and a
// member folder holding a run of another scene (the sweep file changed) is
// refused rather than mixed up.
#pragma once

#include <cstddef>
#include <filesystem>

#include "sweep/sweep_spec.hpp"

namespace swell {

struct SweepOptions {
    std::filesystem::path out;  // the sweep folder; empty = runs/<sweep file's stem>
    bool strict = false;        // passed to each run
    bool quiet = false;         // the console gets warnings and errors only
};

struct SweepResult {
    std::filesystem::path folder;
    std::size_t ran = 0, resumed = 0, skipped = 0, failed = 0;
    int interrupted_by = 0;  // SIGINT or SIGTERM when the sweep stopped early
};

// Throws InputError for a bad member scene or a member folder that does not
// belong to this sweep; a member that fails (RunError) is counted and the
// sweep goes on. Writes sweep.json in the sweep folder after every member.
SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options);

}  // namespace swell
