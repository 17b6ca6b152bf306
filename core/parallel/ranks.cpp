#include "parallel/ranks.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

#if SWELL_WITH_MPI
#include <mpi.h>
#endif

namespace swell {

bool Ranks::launched_by_mpi() {
    // Open MPI's mpirun, and any PMI or PMIx launcher (MPICH's mpiexec,
    // Slurm's srun with --mpi=pmi2 or pmix).
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
        if (std::getenv(name) != nullptr)
            return true;
    return false;
}

#if SWELL_WITH_MPI

std::vector<double> Ranks::all_gather(double value) const {
    std::vector<double> all(static_cast<std::size_t>(size_), value);
    if (size_ > 1)
        MPI_Allgather(&value, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, MPI_COMM_WORLD);
    return all;
}

bool Ranks::any(bool value) const {
    if (size_ == 1)
        return value;
    int mine = value ? 1 : 0, anyone = 0;
    MPI_Allreduce(&mine, &anyone, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
    return anyone != 0;
}

std::string Ranks::broadcast(const std::string& from_root) const {
    if (size_ == 1)
        return from_root;
    unsigned long long length = root() ? from_root.size() : 0;
    MPI_Bcast(&length, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
    std::string text = root() ? from_root : std::string(length, '\0');
    // Counts are ints: a text longer than 2 GiB would go in pieces; none is.
    MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD);
    return text;
}

namespace {
template <class T>
MPI_Datatype type_of();
template <>
MPI_Datatype type_of<double>() {
    return MPI_DOUBLE;
}
template <>
MPI_Datatype type_of<std::uint64_t>() {
    return MPI_UINT64_T;
}

// All-to-all of variable length: counts first, then the values. Counts are
// ints in MPI: a message over 2^31 values would go in pieces; a halo of
// 1e8 points' columns is sent column by column, 1e8 each.
template <class T>
std::vector<std::vector<T>> exchange_all(const std::vector<std::vector<T>>& to, int size) {
    std::vector<int> send_counts(static_cast<std::size_t>(size)), receive_counts(send_counts);
    std::vector<int> send_at(send_counts), receive_at(send_counts);
    std::vector<T> out;
    for (int r = 0; r < size; ++r) {
        const auto& part = to[static_cast<std::size_t>(r)];
        send_counts[static_cast<std::size_t>(r)] = static_cast<int>(part.size());
        send_at[static_cast<std::size_t>(r)] = static_cast<int>(out.size());
        out.insert(out.end(), part.begin(), part.end());
    }
    MPI_Alltoall(send_counts.data(), 1, MPI_INT, receive_counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    int total = 0;
    for (int r = 0; r < size; ++r) {
        receive_at[static_cast<std::size_t>(r)] = total;
        total += receive_counts[static_cast<std::size_t>(r)];
    }
    std::vector<T> in(static_cast<std::size_t>(total));
    MPI_Alltoallv(out.data(), send_counts.data(), send_at.data(), type_of<T>(), in.data(),
                  receive_counts.data(), receive_at.data(), type_of<T>(), MPI_COMM_WORLD);
    std::vector<std::vector<T>> from(static_cast<std::size_t>(size));
    for (int r = 0; r < size; ++r) {
        const auto begin = in.begin() + receive_at[static_cast<std::size_t>(r)];
        from[static_cast<std::size_t>(r)].assign(
            begin, begin + receive_counts[static_cast<std::size_t>(r)]);
    }
    return from;
}
}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
    if (!Ranks::launched_by_mpi())
        return;
    int provided = 0;
    // Threads (OpenMP) run inside a rank, but only the main thread calls MPI.
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    initialised_ = true;
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    ranks_ = Ranks(rank, size);
}

MpiSession::~MpiSession() {
    if (initialised_)
        MPI_Finalize();
}

#else  // a build without MPI: one rank

std::vector<double> Ranks::all_gather(double value) const {
    return {value};
}
bool Ranks::any(bool value) const {
    return value;
}
std::string Ranks::broadcast(const std::string& from_root) const {
    return from_root;
}

MpiSession::MpiSession(int&, char**&) {}
MpiSession::~MpiSession() = default;

#endif

template <class T>
std::vector<std::vector<T>> Ranks::exchange(const std::vector<std::vector<T>>& to) const {
    if (static_cast<int>(to.size()) != size_)
        throw std::logic_error("Ranks::exchange: " + std::to_string(to.size()) + " parts for " +
                               std::to_string(size_) + " ranks");
#if SWELL_WITH_MPI
    if (size_ > 1)
        return exchange_all(to, size_);
#endif
    return to;
}
template std::vector<std::vector<double>> Ranks::exchange(
    const std::vector<std::vector<double>>&) const;
template std::vector<std::vector<std::uint64_t>> Ranks::exchange(
    const std::vector<std::vector<std::uint64_t>>&) const;

}  // namespace swell
