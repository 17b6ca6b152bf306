// How many OpenMP threads the loops use: `--threads N` for run, bench and
// sweep, else OMP_NUM_THREADS, else every core. Results do not depend on it
// (every sum over neighbours has a fixed order whatever the thread count);
// only the speed does.
#pragma once

namespace swell {

// The cores this process may run on (its CPU affinity, which Slurm and
// taskset narrow), at least 1.
int machine_cores();

// Sets the thread count of the loops from here on; n >= 1. Without OpenMP
// there is one thread whatever is asked.
void use_threads(int n);

// The thread count the loops will use.
int thread_count();

}  // namespace swell
