// `auvplan sweep SWEEP.json --out DIR`: many plans and their robustness (docs/sweep.md), in one
// process or across the ranks of `mpirun -np N auvplan sweep ...` when built with MPI.
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <string>

namespace auvplan::cli {

struct SweepArguments {
  std::string sweep_file;
  std::string out;
  std::size_t threads = 1;  // per job; results do not depend on it
  bool restart = false;     // ignore the jobs already in DIR and recompute all
  bool quiet = false;
};

void add_sweep_options(CLI::App& command, SweepArguments& args);
int run_sweep(const SweepArguments& args);

}  // namespace auvplan::cli
