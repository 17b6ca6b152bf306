// The members of a `swell sweep --jobs N` run as child processes
// (`swell sweep FILE --member K`), so that members share nothing: no
// OpenMP pool, no log sink, no signal state, and a member that crashes takes
// no other with it. Each child is put in a process group of its own so that
// a Ctrl-C on the terminal reaches the parent only; the parent passes one
// SIGTERM on to each child, which then stops as a run does on a signal (a
// second signal would kill it at once, which is why the terminal's must not
// reach it too).
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace swell {

class MemberProcesses {
  public:
    struct Ended {
        std::size_t member;
        int exit_code;  // the child's exit code; -1 when a signal killed it
        int signal;     // the signal that killed it, else 0
    };

    MemberProcesses() = default;
    MemberProcesses(const MemberProcesses&) = delete;
    MemberProcesses& operator=(const MemberProcesses&) = delete;
    // Kills (SIGKILL) and reaps any child still running: only reached when
    // the parent unwinds on an exception.
    ~MemberProcesses();

    // Starts `arguments` (arguments[0] is the executable) for `member`, its
    // stdout and stderr appended to `console`. Throws RunError when the
    // process cannot be started.
    void start(std::size_t member, const std::vector<std::string>& arguments,
               const std::filesystem::path& console);
    // The next child to end, waiting at most `seconds`; nullopt on timeout.
    std::optional<Ended> wait_for_one(double seconds);
    // SIGTERM to every running child, once each.
    void stop_all();
    std::size_t running() const { return children_.size(); }
    std::vector<std::size_t> running_members() const;

  private:
    struct Child {
        pid_t pid;
        std::size_t member;
        bool stopped = false;
    };
    std::vector<Child> children_;
};

// This executable's path (/proc/self/exe), for starting members and for the
// Slurm script's task command.
std::filesystem::path this_executable();

}  // namespace swell
