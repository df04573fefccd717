// Runs the jobs of a sweep (docs/sweep.md): plan one scenario with one strategy and seed, then fly
// the chosen route through the Monte Carlo realisations of every test level (docs/design/algorithms.md#sec-8-5,
// 8.6). The result of a job is a JSON text that depends only on the job (never on the thread count,
// on the process or rank that ran it, or on the jobs run before it in the same process).
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <tuple>

#include "auvplan/config.hpp"
#include "auvplan/environment/environment.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/sweep/sweep_spec.hpp"

namespace auvplan::sweep {

class SweepJobRunner {
 public:
  // `threads`: optimiser and Monte Carlo threads per job (0 = hardware concurrency); results do
  // not depend on it. The spec must outlive the runner.
  SweepJobRunner(const SweepSpec& spec, std::size_t threads) noexcept : spec_(&spec), threads_(threads) {}

  // The job's result document (compact JSON, see docs/sweep.md "job results"), or the error that
  // stopped it (a data file that cannot be read, a start on land, ...). Environments and
  // evaluators are built once per (scenario, planning level) and kept for later jobs: one runner
  // is used by one thread at a time.
  Expected<std::string> run(std::size_t job_index);

 private:
  struct Built {
    std::shared_ptr<const Environment> environment;
    std::shared_ptr<const Evaluator> evaluator;  // built on `environment` with the scenario's options
  };
  // key: (scenario, planning level + 1 or 0, uncertainty off)
  using Key = std::tuple<std::size_t, std::size_t, bool>;
  Expected<const Built*> built_for(const SweepJob& job, bool uncertainty_off);

  const SweepSpec* spec_;
  std::size_t threads_;
  std::map<Key, Built> cache_;
};

}  // namespace auvplan::sweep
