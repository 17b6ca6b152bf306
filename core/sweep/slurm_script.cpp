#include "sweep/slurm_script.hpp"

#include <sys/stat.h>

#include "errors.hpp"
#include "output/atomic_file.hpp"
#include "scene/plain_name.hpp"

namespace swell {

namespace fs = std::filesystem;

namespace {

// Single quotes for the shell: paths with spaces survive.
std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s)
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

}  // namespace

SlurmScripts write_slurm_scripts(const SweepSpec& spec, const SweepOptions& options,
                                 const fs::path& swell_executable) {
    check_sweep(spec, options);  // before a script is written whose every task would fail
    const fs::path folder = fs::absolute(sweep_folder(spec, options)).lexically_normal();
    const fs::path scripts = folder / "slurm";
    const fs::path logs = folder / "logs";
    std::error_code ec;
    fs::create_directories(scripts, ec);
    if (!ec)
        fs::create_directories(logs, ec);
    if (ec)
        throw InputError("cannot create " + scripts.string() + ": " + ec.message());

    const int threads = options.threads > 0 ? options.threads : 1;
    const std::string job = plain_name_from(spec.file.stem().string(), "sweep");
    const std::string sweep = quoted(fs::absolute(spec.file).lexically_normal().string());
    const std::string swell = quoted(swell_executable.string());
    const std::string out = quoted(folder.string());
    const std::string strict = options.strict ? " --strict" : "";

    SlurmScripts s{scripts / "members.sbatch", scripts / "collect.sbatch", scripts / "submit.sh"};
    std::string members =
        "#!/bin/bash\n"
        "# Written by 'swell sweep " +
        spec.file.string() +
        " --slurm': one array task per\n"
        "# member of the sweep. Submit with submit.sh (it queues the collecting job\n"
        "# after the array), or with 'sbatch members.sbatch' alone. Resubmitting\n"
        "# skips the finished members and resumes the interrupted ones.\n"
        "#SBATCH --job-name=" +
        job +
        "\n"
        "#SBATCH --array=0-" +
        std::to_string(spec.members.size() - 1) +
        "\n"
        "#SBATCH --ntasks=1\n"
        "#SBATCH --cpus-per-task=" +
        std::to_string(threads) +
        "\n"
        "#SBATCH --output=\"" +
        (logs / "slurm_%A_%a.txt").string() +
        "\"\n"
        // SIGTERM well before the time limit would SIGKILL: the member then
        // writes its checkpoint and a resubmitted array resumes it.
        "#SBATCH --signal=TERM@120\n"
        "# Add your cluster's --partition, --time and --account lines here.\n"
        "set -euo pipefail\n"
        "export OMP_NUM_THREADS=\"${SLURM_CPUS_PER_TASK:-" +
        std::to_string(threads) +
        "}\"\n"
        "srun " +
        swell + " sweep " + sweep + " --out " + out +
        " --member \"$SLURM_ARRAY_TASK_ID\" --threads \"$OMP_NUM_THREADS\" --quiet" + strict + "\n";
    std::string collect =
        "#!/bin/bash\n"
        "# Written by 'swell sweep " +
        spec.file.string() +
        " --slurm': after the array,\n"
        "# each member's state into sweep.json; the job fails when a member did not\n"
        "# finish, and its output lists them with their errors.\n"
        "#SBATCH --job-name=" +
        job +
        "-collect\n"
        "#SBATCH --ntasks=1\n"
        "#SBATCH --cpus-per-task=1\n"
        "#SBATCH --output=\"" +
        (logs / "slurm_%j_collect.txt").string() +
        "\"\n"
        "set -euo pipefail\n" +
        swell + " sweep " + sweep + " --out " + out + " --collect\n";
    std::string submit =
        "#!/bin/bash\n"
        "# Queues the sweep's array and, once every task has ended (whatever its\n"
        "# outcome), the collecting job.\n"
        "set -euo pipefail\n"
        "cd " +
        quoted(scripts.string()) +
        "\n"
        "array=$(sbatch --parsable members.sbatch)\n"
        "array=${array%%;*}\n"
        "collect=$(sbatch --parsable --dependency=afterany:\"$array\" collect.sbatch)\n"
        "collect=${collect%%;*}\n"
        "echo \"submitted array job $array (" +
        std::to_string(spec.members.size()) + " members) and collecting job $collect\"\n";
    write_file_atomically(s.members, members);
    write_file_atomically(s.collect, collect);
    write_file_atomically(s.submit, submit);
    for (const auto& f : {s.members, s.collect, s.submit})
        ::chmod(f.c_str(), 0755);
    return s;
}

}  // namespace swell
