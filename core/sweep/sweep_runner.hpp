// `swell sweep`: the members of a sweep file, each run in its own folder of
// the sweep folder, so that the sweep can be stopped and started again at no
// cost:
//  - a member whose folder's summary says "finished" (or "failed": it would
//    fail the same way) is skipped;
//  - a member with a rolling checkpoint and no finished summary (interrupted,
//    or killed) is resumed from it, exactly as `swell run --resume` would;
//  - any other member runs from the start (again, if it was killed before
//    its first rolling checkpoint);
//  - SIGINT or SIGTERM stops the members running (each writes its
//    checkpoint) and the sweep with them.
// Every member's scene is loaded and checked before the first runs, and a
// member folder holding a run of another scene (the sweep file changed) is
// refused rather than mixed up.
//
// Three ways to drive the same members, all with the rules above, so that a
// member's folder is the same whichever ran it (timings aside):
//  - run_sweep: every member, `jobs` at a time on this machine;
//  - run_sweep_member: exactly one (`--member K`), for a cluster's job array;
//  - collect_sweep: no running; the status of each member, after an array.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "sweep/sweep_spec.hpp"

namespace swell {

struct SweepOptions {
    std::filesystem::path out;  // the sweep folder; empty = runs/<sweep file's stem>
    bool strict = false;        // passed to each run
    bool quiet = false;         // the console gets warnings and errors only
    // Members run at once. 1 runs them one after the other in this process;
    // more runs each in a process of its own (`swell sweep --member K`), so a
    // member that crashes takes no other with it.
    int jobs = 1;
    // OpenMP threads of each member; 0 = this machine's cores / jobs (at
    // least 1). Results do not depend on it (the loops' sums have a fixed
    // order whatever the thread count).
    int threads = 0;
};

struct SweepResult {
    std::filesystem::path folder;
    std::size_t ran = 0, resumed = 0, skipped = 0, failed = 0;
    int interrupted_by = 0;  // SIGINT or SIGTERM when the sweep stopped early
};

// The sweep folder the options name: options.out, else runs/<sweep stem>.
std::filesystem::path sweep_folder(const SweepSpec& spec, const SweepOptions& options);

// Throws InputError for a bad member scene or a member folder that does not
// belong to this sweep; a member that fails (RunError, or a crash when it
// runs in a process of its own) is counted and the sweep goes on. Writes
// sweep.json in the sweep folder as members end.
SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options);

// `--member K`: member K (0-based, in the sweep file's order) only, with the
// same checks and resume rules; sweep.json is left to collect_sweep (tasks of
// an array would race on it).
SweepResult run_sweep_member(const SweepSpec& spec, std::size_t member,
                             const SweepOptions& options);

struct MemberState {
    std::string name;
    // "finished", "failed", "interrupted" (also: killed after a rolling
    // checkpoint, which the next call resumes), "running", "not run"
    std::string status;
    std::string error;  // the failed run's error, when there is one
};

// The checks every way of running makes first (every member's scene loads,
// the folders already there hold runs of their members): `--slurm` makes
// them before it writes a script whose every task would fail.
void check_sweep(const SweepSpec& spec, const SweepOptions& options);

// `--collect`: each member's state from its folder, written to sweep.json.
std::vector<MemberState> collect_sweep(const SweepSpec& spec, const SweepOptions& options);

}  // namespace swell
