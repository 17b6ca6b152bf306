#include "sweep/sweep_runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include "errors.hpp"
#include "json/input_json.hpp"
#include "output/atomic_file.hpp"
#include "output/progress.hpp"
#include "output/run_log.hpp"
#include "run/interruption.hpp"
#include "run/run_folder.hpp"
#include "run/runner.hpp"
#include "run/threads.hpp"
#include "scene/plain_name.hpp"
#include "sweep/member_processes.hpp"

namespace swell {

namespace fs = std::filesystem;

namespace {

// The resolved scene a member folder holds, or null when it holds none.
Json folder_scene(const fs::path& folder) {
    const std::optional<std::string> text = read_whole_file(folder / run_folder::resolved_scene);
    if (!text)
        return Json();
    Json scene;
    if (read_input_json(*text, scene))  // not what a run writes: unlike any member's scene
        return Json(Json::value_t::discarded);
    return scene;
}

Json overrides_json(const SweepMember& m) {
    Json set = Json::object();
    for (const auto& o : m.overrides)
        set[o.pointer] = o.value;
    return set;
}

// Every member's scene loads, and every member folder already there holds a
// run of its member's scene: a typo in the last member is found before the
// first has run for hours, and a changed sweep file is not mixed with the
// runs of the old one. `only` limits the folders checked to one member.
// Returns each member's end time (/time/end of its resolved scene).
std::vector<double> check_members(const SweepSpec& spec, const fs::path& folder,
                                  std::optional<std::size_t> only = std::nullopt) {
    std::vector<double> ends;
    if (!spec.from.empty() && !fs::is_regular_file(spec.from))
        throw InputError(spec.file.string() + ": /from: cannot read the checkpoint " +
                         spec.from.string() + ": no such file");
    for (std::size_t k = 0; k < spec.members.size(); ++k) {
        const SweepMember& m = spec.members[k];
        Json resolved;
        try {
            resolved = load_scene(spec.scene.string(), m.overrides).resolved;
        } catch (const InputError& e) {
            throw InputError(m.place + " (member '" + m.name + "'): " + e.what());
        }
        ends.push_back(resolved["time"]["end"].get<double>());
        if (only && *only != k)
            continue;
        const fs::path member_folder = folder / m.name;
        const Json there = folder_scene(member_folder);
        if (!there.is_null() && there != resolved)
            throw InputError("sweep folder " + member_folder.string() +
                             " holds a run of another scene: " +
                             (member_folder / run_folder::resolved_scene).string() +
                             " differs from member '" + m.name + "' of " + spec.file.string() +
                             " (was the sweep file changed?); expected the same scene, remove "
                             "the folder or choose another --out");
        (void)run_folder::run_status(member_folder);  // a damaged summary is refused now
    }
    return ends;
}

void create_folder(const fs::path& folder) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec)
        throw InputError("cannot create sweep folder " + folder.string() + ": " + ec.message());
}

MemberState member_state(const fs::path& folder, const std::string& name) {
    MemberState s{name, "not run", ""};
    const std::optional<std::string> text = read_whole_file(folder / run_folder::summary);
    if (!text) {
        // Killed (SIGKILL, a node lost) after a rolling checkpoint: the next
        // call resumes it, so it is not "not run".
        if (!run_folder::rolling_checkpoints(folder).empty()) {
            s.status = "interrupted";
            s.error = "killed without a summary; resumes from its rolling checkpoint";
        }
        return s;
    }
    Json summary;
    if (read_input_json(*text, summary) || !summary.is_object() || !summary.contains("status") ||
        !summary["status"].is_string()) {
        s.status = "failed";
        s.error = (folder / run_folder::summary).string() + " is not the summary a run writes";
        return s;
    }
    s.status = summary["status"].get<std::string>();
    if (summary.contains("error") && summary["error"].is_string())
        s.error = summary["error"].get<std::string>();
    return s;
}

// sweep.json: the sweep's members, their overrides and states. `running`
// and `crashed` (member -> why) come from the parent of --jobs; a crashed
// member left no summary to say so.
void write_index(const SweepSpec& spec, const fs::path& folder,
                 const std::set<std::size_t>& running = {},
                 const std::map<std::size_t, std::string>& crashed = {}) {
    Json index = {{"sweep", fs::absolute(spec.file).string()},
                  {"scene", fs::absolute(spec.scene).string()},
                  {"members", Json::array()}};
    for (std::size_t k = 0; k < spec.members.size(); ++k) {
        const SweepMember& m = spec.members[k];
        MemberState s = member_state(folder / m.name, m.name);
        if (running.count(k))
            s.status = "running";
        if (const auto c = crashed.find(k); c != crashed.end() && s.status != "finished") {
            s.status = "failed";
            s.error = c->second;
        }
        Json entry = {{"name", m.name}, {"set", overrides_json(m)}, {"status", s.status}};
        if (!s.error.empty())
            entry["error"] = s.error;
        index["members"].push_back(entry);
    }
    write_file_atomically(folder / "sweep.json", index.dump(2) + "\n");
}

enum class Outcome { ran, resumed, skipped, skipped_failed, failed, interrupted };

// A member whose summary says finished or failed is not run again (it would
// fail the same way): the outcome to count, or nullopt when it must run.
std::optional<Outcome> skipped_before(const SweepSpec& spec, std::size_t k, const fs::path& sweep,
                                      spdlog::logger& log) {
    const SweepMember& m = spec.members[k];
    const auto status = run_folder::run_status(sweep / m.name);
    if (status != "finished" && status != "failed")
        return std::nullopt;
    log.info("member '{}' ({}/{}): {} before, skipped", m.name, k + 1, spec.members.size(),
             *status);
    return status == "failed" ? Outcome::skipped_failed : Outcome::skipped;
}

// One member in this process, by the rules in the header.
Outcome run_member_here(const SweepSpec& spec, std::size_t k, const fs::path& sweep,
                        const SweepOptions& options, spdlog::logger& log) {
    const SweepMember& m = spec.members[k];
    const fs::path folder = sweep / m.name;
    const std::string position = std::to_string(k + 1) + "/" + std::to_string(spec.members.size());
    if (const auto skipped = skipped_before(spec, k, sweep, log))
        return *skipped;
    RunOptions run;
    run.out = folder;
    run.strict = options.strict;
    run.quiet = options.quiet;
    run.resume = !run_folder::rolling_checkpoints(folder).empty();
    if (!run.resume)
        run.from = spec.from;
    log.info("member '{}' ({}): {}", m.name, position, run.resume ? "resuming its run" : "running");
    try {
        LoadedScene scene = run.resume ? load_scene((folder / run_folder::resolved_scene).string())
                                       : load_scene(spec.scene.string(), m.overrides);
        const RunResult r = run_scene(scene, run);
        if (r.interrupted_by != 0)
            return Outcome::interrupted;
        return run.resume ? Outcome::resumed : Outcome::ran;
    } catch (const RunError& e) {
        log.error("member '{}' failed: {}", m.name, e.what());
        return Outcome::failed;
    }
}

void count(SweepResult& result, Outcome outcome) {
    switch (outcome) {
        case Outcome::ran:
            ++result.ran;
            break;
        case Outcome::resumed:
            ++result.resumed;
            break;
        case Outcome::skipped:
            ++result.skipped;
            break;
        case Outcome::skipped_failed:
            ++result.skipped, ++result.failed;
            break;
        case Outcome::failed:
            ++result.failed;
            break;
        case Outcome::interrupted:
            break;
    }
}

void log_end(spdlog::logger& log, const SweepResult& result) {
    if (result.interrupted_by != 0)
        log.warn("interrupted by {}: continue with the same 'swell sweep' command",
                 signal_name(result.interrupted_by));
    else
        log.info("done: {} ran, {} resumed, {} skipped, {} failed", result.ran, result.resumed,
                 result.skipped, result.failed);
}

int threads_per_member(const SweepOptions& options) {
    if (options.threads > 0)
        return options.threads;
    return std::max(1, machine_cores() / std::max(1, options.jobs));
}

// How far a running member is, from the last row of its series.csv (a row
// per frame: the first column is the time) and its scene's end time.
double member_fraction(const fs::path& folder, double start, double end) {
    std::ifstream in(folder / "series.csv");
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty())
            last = line;
    double t = start;
    if (std::sscanf(last.c_str(), "%lf", &t) != 1 || end <= start)
        return 0;
    return std::clamp((t - start) / (end - start), 0.0, 1.0);
}

// The one line a --jobs sweep prints: members done, running, failed, to go,
// elapsed and ETA (from the members this call finished and the fractions of
// those running). On a terminal it is rewritten in place; in a log or a pipe
// it is printed every `interval` seconds and when a member ends.
class SweepProgress {
  public:
    SweepProgress(std::size_t members, bool quiet)
        : members_(members),
          quiet_(quiet),
          terminal_(isatty(STDOUT_FILENO) != 0),
          start_(std::chrono::steady_clock::now()),
          last_(start_) {}

    void update(std::size_t done, std::size_t failed, std::size_t running, double work_done,
                bool force) {
        if (quiet_)
            return;
        const auto now = std::chrono::steady_clock::now();
        const double since = std::chrono::duration<double>(now - last_).count();
        if (!force && since < (terminal_ ? 1.0 : 30.0))
            return;
        last_ = now;
        const double elapsed = std::chrono::duration<double>(now - start_).count();
        const std::size_t to_go = members_ - done - running;
        std::string eta = "?";
        if (work_done > 0.05)
            eta = format_duration(elapsed / work_done *
                                  (static_cast<double>(to_go + running) - running_done_));
        std::printf(
            "%ssweep: %zu/%zu done (%zu failed), %zu running, %zu to go; elapsed %s, ETA %s%s",
            terminal_ ? "\r" : "", done, members_, failed, running, to_go,
            format_duration(elapsed).c_str(), eta.c_str(), terminal_ ? "   " : "\n");
        std::fflush(stdout);
    }
    // How much of the running members' work is done (in members), taken off
    // what is left.
    void set_running_progress(double done_of_running) { running_done_ = done_of_running; }
    void finish() {
        if (!quiet_ && terminal_)
            std::printf("\n");
    }

  private:
    std::size_t members_;
    bool quiet_, terminal_;
    double running_done_ = 0;
    std::chrono::steady_clock::time_point start_, last_;
};

SweepResult run_sweep_in_processes(const SweepSpec& spec, const SweepOptions& options,
                                   const fs::path& folder, const std::vector<double>& end,
                                   spdlog::logger& log) {
    SweepResult result;
    result.folder = folder;
    const int threads = threads_per_member(options);
    log.info("{} members at once, {} thread{} each", options.jobs, threads,
             threads == 1 ? "" : "s");
    const fs::path consoles = folder / "logs";
    create_folder(consoles);
    const fs::path self = this_executable();

    // Each member's start time (its series' first row), for the progress line.
    std::vector<double> start(spec.members.size(), 0);
    std::vector<std::size_t> queue;
    std::size_t done = 0;
    for (std::size_t k = 0; k < spec.members.size(); ++k) {
        if (const auto skipped = skipped_before(spec, k, folder, log)) {
            count(result, *skipped);
            ++done;
            continue;
        }
        queue.push_back(k);
    }

    MemberProcesses children;
    std::map<std::size_t, std::string> crashed;
    std::set<std::size_t> running, resuming;
    SweepProgress progress(spec.members.size(), options.quiet);
    std::size_t next = 0;
    double finished_work = 0;
    auto read_start = [&](std::size_t k) {
        start[k] = 0;
        std::ifstream in(folder / spec.members[k].name / "series.csv");
        std::string line;
        std::getline(in, line);  // header
        if (std::getline(in, line))
            std::sscanf(line.c_str(), "%lf", &start[k]);
    };
    while ((next < queue.size() && result.interrupted_by == 0) || children.running() > 0) {
        if (const int s = interrupt_signal(); s != 0 && result.interrupted_by == 0) {
            result.interrupted_by = s;
            log.warn("{}: stopping the {} member{} running", signal_name(s), children.running(),
                     children.running() == 1 ? "" : "s");
            children.stop_all();
        }
        while (result.interrupted_by == 0 && next < queue.size() &&
               children.running() < static_cast<std::size_t>(options.jobs)) {
            const std::size_t k = queue[next++];
            const SweepMember& m = spec.members[k];
            std::vector<std::string> arguments = {
                self.string(),           "sweep",    spec.file.string(), "--out",
                folder.string(),         "--member", std::to_string(k),  "--threads",
                std::to_string(threads), "--quiet"};
            if (options.strict)
                arguments.push_back("--strict");
            // The member's own process resumes it when it has a rolling checkpoint.
            if (!run_folder::rolling_checkpoints(folder / m.name).empty())
                resuming.insert(k);
            log.info("member '{}' ({}/{}): started{}", m.name, k + 1, spec.members.size(),
                     resuming.count(k) ? ", resuming its run" : "");
            children.start(k, arguments, consoles / (m.name + ".txt"));
            running.insert(k);
            start[k] = -1;  // read once the member has written its first frame
        }
        const auto ended = children.wait_for_one(0.5);
        if (ended) {
            const std::size_t k = ended->member;
            const SweepMember& m = spec.members[k];
            running.erase(k);
            const MemberState s = member_state(folder / m.name, m.name);
            if (ended->signal != 0) {
                crashed[k] = "the process of member '" + m.name + "' was killed by signal " +
                             std::to_string(ended->signal) + "; its output is in " +
                             (consoles / (m.name + ".txt")).string();
                log.error("member '{}' failed: {}", m.name, crashed[k]);
                ++result.failed;
                ++done;
            } else if (ended->exit_code == exit_code::interrupted || s.status == "interrupted") {
                log.info("member '{}' stopped; it resumes from its checkpoint next time", m.name);
            } else if (s.status == "finished") {
                log.info("member '{}' ({}/{}): finished", m.name, k + 1, spec.members.size());
                ++(resuming.count(k) ? result.resumed : result.ran);
                ++done;
            } else {
                const std::string why = !s.error.empty()
                                            ? s.error
                                            : "exit code " + std::to_string(ended->exit_code) +
                                                  "; its output is in " +
                                                  (consoles / (m.name + ".txt")).string();
                if (s.status != "failed")
                    crashed[k] = why;
                log.error("member '{}' failed: {}", m.name, why);
                ++result.failed;
                ++done;
            }
            if (ended->exit_code != exit_code::interrupted && s.status != "interrupted")
                finished_work += 1;  // a stopped member's work is not done
            write_index(spec, folder, running, crashed);
        }
        double running_work = 0;
        for (const std::size_t k : running) {
            if (start[k] < 0 && fs::exists(folder / spec.members[k].name / "series.csv"))
                read_start(k);
            if (start[k] >= 0)
                running_work += member_fraction(folder / spec.members[k].name, start[k], end[k]);
        }
        progress.set_running_progress(running_work);
        progress.update(done, result.failed, running.size(), finished_work + running_work,
                        ended.has_value());
    }
    progress.finish();
    write_index(spec, folder, running, crashed);
    return result;
}

}  // namespace

void check_sweep(const SweepSpec& spec, const SweepOptions& options) {
    check_members(spec, sweep_folder(spec, options));
}

fs::path sweep_folder(const SweepSpec& spec, const SweepOptions& options) {
    return options.out.empty()
               ? fs::path("runs") / plain_name_from(spec.file.stem().string(), "sweep")
               : options.out;
}

SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options) {
    SweepResult result;
    result.folder = sweep_folder(spec, options);
    const std::vector<double> ends = check_members(spec, result.folder);
    create_folder(result.folder);
    auto log = make_run_log("sweep", result.folder / "sweep_log.txt", "sweep: ", /*append=*/true,
                            options.quiet);
    log->info("sweep {} over {}: {} members into {}", spec.file.string(), spec.scene.string(),
              spec.members.size(), result.folder.string());

    if (options.jobs > 1) {
        result = run_sweep_in_processes(spec, options, result.folder, ends, *log);
        log_end(*log, result);
        return result;
    }
    if (options.threads > 0)
        use_threads(options.threads);
    for (std::size_t k = 0; k < spec.members.size() && result.interrupted_by == 0; ++k) {
        // A signal between members (it came as the last one was finishing).
        if ((result.interrupted_by = interrupt_signal()) != 0)
            break;
        const Outcome outcome = run_member_here(spec, k, result.folder, options, *log);
        count(result, outcome);
        if (outcome == Outcome::interrupted)
            result.interrupted_by = interrupt_signal();
        if (outcome != Outcome::skipped && outcome != Outcome::skipped_failed)
            write_index(spec, result.folder);
    }
    write_index(spec, result.folder);
    log_end(*log, result);
    return result;
}

SweepResult run_sweep_member(const SweepSpec& spec, std::size_t member,
                             const SweepOptions& options) {
    SweepResult result;
    result.folder = sweep_folder(spec, options);
    if (member >= spec.members.size())
        throw InputError("--member " + std::to_string(member) + ": " + spec.file.string() +
                         " has " + std::to_string(spec.members.size()) +
                         " members; expected 0 to " + std::to_string(spec.members.size() - 1));
    check_members(spec, result.folder, member);
    create_folder(result.folder);
    auto log =
        make_run_log("sweep_member_" + std::to_string(member), result.folder / "sweep_log.txt",
                     "sweep: ", /*append=*/true, options.quiet);
    if (options.threads > 0)
        use_threads(options.threads);
    const Outcome outcome = run_member_here(spec, member, result.folder, options, *log);
    count(result, outcome);
    if (outcome == Outcome::interrupted)
        result.interrupted_by = interrupt_signal();
    return result;
}

std::vector<MemberState> collect_sweep(const SweepSpec& spec, const SweepOptions& options) {
    const fs::path folder = sweep_folder(spec, options);
    check_members(spec, folder);
    create_folder(folder);
    std::vector<MemberState> states;
    for (const auto& m : spec.members)
        states.push_back(member_state(folder / m.name, m.name));
    write_index(spec, folder);
    return states;
}

}  // namespace swell
