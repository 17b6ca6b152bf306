// `swell sweep SWEEP --slurm`: a Slurm job array that runs the sweep through
// the cluster's own scheduler, one member per array task, each task being
// `swell sweep SWEEP --member $SLURM_ARRAY_TASK_ID` with the usual resume
// rules (a resubmitted array skips the finished members and resumes the
// interrupted ones), then a collecting job that writes sweep.json once every
// task has ended. Written into DIR/slurm/:
//   members.sbatch   the array (#SBATCH --array=0-(N-1))
//   collect.sbatch   `swell sweep SWEEP --collect`
//   submit.sh        sbatch of the first, the second depending on it
// Paths in the scripts are absolute: tasks run wherever the scheduler puts
// them, on a file system every node shares.
#pragma once

#include <filesystem>
#include <vector>

#include "sweep/sweep_runner.hpp"

namespace swell {

struct SlurmScripts {
    std::filesystem::path members, collect, submit;
};

SlurmScripts write_slurm_scripts(const SweepSpec& spec, const SweepOptions& options,
                                 const std::filesystem::path& swell_executable);

}  // namespace swell
