// The processes (MPI ranks) that run one simulation together.
//
// swell starts MPI only when a launcher (mpirun, srun) started it: a plain
// `swell run` never initialises MPI, so that it costs nothing, needs no MPI
// library at run time and behaves as a build without MPI does. A build
// without MPI (SWELL_WITH_MPI off) has one rank, always.
//
// Everything a rank tells the others goes through this class, so that the
// rest of the core names no MPI call and a plugin needs no MPI at all
// (docs/parallel.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace swell {

class Ranks {
  public:
    // The one rank of a process not started by a launcher.
    Ranks() = default;

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool root() const { return rank_ == 0; }

    // Every rank's value, in rank order, on every rank.
    std::vector<double> all_gather(double value) const;
    // True on every rank when it is true on any (the ranks agree to stop).
    bool any(bool value) const;
    // The root's text, on every rank.
    std::string broadcast(const std::string& from_root) const;
    // Each rank's values for every rank (to[r] goes to rank r), exchanged:
    // the result's [r] is what rank r sent this one. to.size() == size().
    // The halo and migrating points travel this way. T: double (columns)
    // or std::uint64_t (ids).
    template <class T>
    std::vector<std::vector<T>> exchange(const std::vector<std::vector<T>>& to) const;

    // Whether this process was started by an MPI launcher: Open MPI's,
    // MPICH's or Slurm's environment (a launcher sets it before main runs).
    static bool launched_by_mpi();

  private:
    friend class MpiSession;
    Ranks(int rank, int size) : rank_(rank), size_(size) {}
    int rank_ = 0, size_ = 1;
};

// MPI's lifetime for one process: initialised in the constructor when a
// launcher started the process (and the build has MPI), finalised in the
// destructor. Made once, in main.
class MpiSession {
  public:
    MpiSession(int& argc, char**& argv);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    const Ranks& ranks() const { return ranks_; }

  private:
    Ranks ranks_;
    bool initialised_ = false;
};

}  // namespace swell
