// The two kinds of failure the core reports, and the exit codes they map to.
#pragma once

#include <stdexcept>
#include <string>

namespace swell {

// The input is wrong: the scene, a command-line value, a plugin library the
// scene needs. Exit code 2. The message is complete and fit for one line.
class InputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// The run itself failed (blow-up, a plugin failing mid-run, I/O). Exit code 1.
class RunError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

namespace exit_code {
constexpr int ok = 0;
constexpr int run_failed = 1;
constexpr int bad_input = 2;
constexpr int interrupted = 3;  // SIGINT/SIGTERM: stopped cleanly, a rolling checkpoint written
}  // namespace exit_code

}  // namespace swell
