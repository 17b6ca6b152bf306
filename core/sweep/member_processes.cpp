#include "sweep/member_processes.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

#include "errors.hpp"

extern char** environ;

namespace swell {

namespace fs = std::filesystem;

MemberProcesses::~MemberProcesses() {
    for (const Child& c : children_) {
        ::kill(c.pid, SIGKILL);
        int status = 0;
        ::waitpid(c.pid, &status, 0);
    }
}

void MemberProcesses::start(std::size_t member, const std::vector<std::string>& arguments,
                            const fs::path& console) {
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, console.c_str(),
                                     O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
    posix_spawn_file_actions_addclose(&files, STDIN_FILENO);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
    posix_spawnattr_setpgroup(&attributes, 0);
    sigset_t defaults;  // the parent's handlers are not the child's business
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGINT);
    sigaddset(&defaults, SIGTERM);
    posix_spawnattr_setsigdefault(&attributes, &defaults);

    std::vector<char*> argv;
    for (const auto& a : arguments)
        argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int error = posix_spawn(&pid, argv[0], &files, &attributes, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    posix_spawnattr_destroy(&attributes);
    if (error != 0)
        throw RunError("cannot start " + arguments[0] + " for sweep member " +
                       std::to_string(member) + ": " + std::strerror(error));
    children_.push_back({pid, member});
}

std::optional<MemberProcesses::Ended> MemberProcesses::wait_for_one(double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!children_.empty()) {
        for (std::size_t k = 0; k < children_.size(); ++k) {
            int status = 0;
            const pid_t done = ::waitpid(children_[k].pid, &status, WNOHANG);
            if (done != children_[k].pid)
                continue;
            Ended ended{children_[k].member, -1, 0};
            if (WIFEXITED(status))
                ended.exit_code = WEXITSTATUS(status);
            else if (WIFSIGNALED(status))
                ended.signal = WTERMSIG(status);
            children_.erase(children_.begin() + static_cast<std::ptrdiff_t>(k));
            return ended;
        }
        if (std::chrono::steady_clock::now() >= deadline)
            return std::nullopt;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return std::nullopt;
}

void MemberProcesses::stop_all() {
    for (Child& c : children_)
        if (!c.stopped) {
            ::kill(c.pid, SIGTERM);
            c.stopped = true;
        }
}

std::vector<std::size_t> MemberProcesses::running_members() const {
    std::vector<std::size_t> members;
    for (const Child& c : children_)
        members.push_back(c.member);
    return members;
}

fs::path this_executable() {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec)
        throw RunError("cannot find this executable's path (/proc/self/exe): " + ec.message());
    return self;
}

}  // namespace swell
