// The two ways a sweep runs: one process, or the ranks of an MPI job (sweep_mpi.cpp, compiled
// only when CMake found MPI). Both hand every pending job to a worker, write each outcome to the
// store as it arrives, and return what this run did (for the timing report).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "auvplan/expected.hpp"
#include "auvplan/sweep/sweep_spec.hpp"
#include "auvplan/sweep/sweep_store.hpp"

namespace auvplan::cli {

struct JobTiming {
  std::size_t index = 0;
  int rank = 0;
  double seconds = 0.0;
  bool ok = false;
};

struct SweepRunOptions {
  std::size_t threads = 1;
  bool quiet = false;
};

// The pending jobs, in index order, are run by this process alone.
std::vector<JobTiming> run_jobs_here(const sweep::SweepSpec& spec, const sweep::SweepStore& store,
                                     const std::vector<std::size_t>& pending, const SweepRunOptions& options);

// True when this process was started by an MPI launcher with more than one process
// (Open MPI, MPICH/Hydra and PMIx all export the world size).
bool launched_by_mpi_with_several_ranks();

// Whether this build can run across ranks.
bool built_with_mpi() noexcept;

}  // namespace auvplan::cli

namespace auvplan::cli {

struct SweepArguments;

// Gathers the store into the result set, writes DIR/sweep_timing.json (this run's jobs, ranks and
// wall time: the one file that is not deterministic), prints the summary, and returns the exit
// code: 0 when every job is done, kExitIncomplete otherwise.
int finish_sweep(const sweep::SweepSpec& spec, const sweep::SweepStore& store, const std::vector<JobTiming>& timings,
                 std::size_t resumed, int ranks, double wall_s, bool quiet);

#if defined(AUVPLAN_WITH_MPI)
// The sweep across the ranks of the MPI job this process belongs to (initialises and finalises MPI).
int run_sweep_across_ranks(const SweepArguments& args);
#endif

}  // namespace auvplan::cli
