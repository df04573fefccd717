// `auvplan sweep`: loads the sweep, skips the jobs already in DIR, runs the rest here or across
// MPI ranks, and gathers the result set (docs/sweep.md).
#include "cli/sweep_command.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/output/atomic_file.hpp"
#include "auvplan/sweep/sweep_job_runner.hpp"
#include "cli/commands.hpp"
#include "cli/output_directory.hpp"
#include "cli/sweep_execution.hpp"

namespace auvplan::cli {

void add_sweep_options(CLI::App& command, SweepArguments& args) {
  command.add_option("sweep", args.sweep_file, "Sweep description (JSON, docs/sweep.md)")->required()->check(reject_empty_input);
  // Both checked here, before any job: an empty --out failed as "cannot create the directory:
  // Invalid argument" naming nothing, and --threads 0 failed every job one by one (exit 7).
  command.add_option("--out", args.out, "Output folder (job files, sweep_result.json, sweep_summary.md)")
      ->required()
      ->check(CLI::Validator(reject_empty_path, "PATH"));
  command.add_option("--threads", args.threads, "Threads per job (results do not depend on it; default 1)")
      ->check(CLI::Range(1, 256));
  command.add_flag("--restart", args.restart, "Recompute every job, ignoring those already in the output folder");
  command.add_flag("--quiet", args.quiet, "No per-job progress lines");
}

bool built_with_mpi() noexcept {
#if defined(AUVPLAN_WITH_MPI)
  return true;
#else
  return false;
#endif
}

bool launched_by_mpi_with_several_ranks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE", "MPI_LOCALNRANKS"}) {
    if (const char* value = std::getenv(name)) {
      if (std::atoi(value) > 1) return true;
    }
  }
  return false;
}

std::vector<JobTiming> run_jobs_here(const sweep::SweepSpec& spec, const sweep::SweepStore& store,
                                     const std::vector<std::size_t>& pending, const SweepRunOptions& options) {
  sweep::SweepJobRunner runner(spec, options.threads);
  std::vector<JobTiming> timings;
  std::size_t n = 0;
  for (std::size_t index : pending) {
    const auto started = std::chrono::steady_clock::now();
    auto result = runner.run(index);
    JobTiming t;
    t.index = index;
    t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    t.ok = result.has_value();
    Expected<void> written = result ? store.write_result(index, *result) : store.write_failure(index, result.error(), 0);
    if (!written) {
      // The job ran but its file could not be written: it stays missing (and is retried next run).
      std::fprintf(stderr, "auvplan: %s\n", written.error().describe().c_str());
      t.ok = false;
    }
    ++n;
    if (!options.quiet) {
      std::fprintf(stderr, "[%zu/%zu] job %zu %s in %.1f s%s%s\n", n, pending.size(), index,
                   t.ok ? "done" : "FAILED", t.seconds, result ? "" : ": ",
                   result ? "" : result.error().describe().c_str());
    }
    timings.push_back(t);
  }
  return timings;
}

int finish_sweep(const sweep::SweepSpec& spec, const sweep::SweepStore& store, const std::vector<JobTiming>& timings,
                 std::size_t resumed, int ranks, double wall_s, bool quiet) {
  nlohmann::json timing;
  timing["ranks"] = ranks;
  timing["wall_time_s"] = wall_s;
  timing["resumed_jobs"] = resumed;
  nlohmann::json jobs = nlohmann::json::array();
  for (const JobTiming& t : timings) {
    jobs.push_back({{"index", t.index}, {"rank", t.rank}, {"seconds", t.seconds}, {"ok", t.ok}});
  }
  timing["jobs"] = jobs;
  if (auto w = write_file_atomically(store.directory() / "sweep_timing.json", timing.dump(2) + "\n"); !w) {
    return report(w.error());
  }
  auto status = store.assemble();
  if (!status) return report(status.error());
  if (!quiet) {
    std::fprintf(stderr, "sweep %s: %zu jobs, %zu resumed, %zu run here on %d rank%s in %.1f s\n", spec.name.c_str(),
                 status->jobs, resumed, timings.size(), ranks, ranks == 1 ? "" : "s", wall_s);
  }
  std::printf("%s\n", (store.directory() / "sweep_result.json").string().c_str());
  if (status->complete()) return kExitOk;
  std::fprintf(stderr, "auvplan: sweep %s is incomplete: %zu of %zu jobs done, %zu failed, %zu missing (see %s); "
               "run the same command again to retry them\n",
               spec.source.c_str(), status->done, status->jobs, status->failed.size(), status->missing.size(),
               (store.directory() / "sweep_summary.md").string().c_str());
  return kExitIncomplete;
}

int run_sweep(const SweepArguments& args) {
  if (auto ready = kernel_ready(); !ready) return report(ready.error());
  if (launched_by_mpi_with_several_ranks()) {
#if defined(AUVPLAN_WITH_MPI)
    return run_sweep_across_ranks(args);
#else
    // N copies would each run the whole sweep and race on the same files.
    return report(make_error(ErrorCode::invalid_argument,
                             "this auvplan was built without MPI, so it cannot run as one of several ranks; rebuild "
                             "with Open MPI installed (libopenmpi-dev) or run it as a single process",
                             "auvplan sweep", "mpirun"));
#endif
  }
  const auto started = std::chrono::steady_clock::now();
  auto spec = sweep::load_sweep_spec(args.sweep_file);
  if (!spec) return report(spec.error());
  auto store = sweep::SweepStore::open(args.out, *spec);
  if (!store) return report(store.error());
  std::vector<std::size_t> pending;
  std::size_t resumed = 0;
  for (std::size_t i = 0; i < spec->job_count(); ++i) {
    if (!args.restart && store->stored_result(i)) {
      ++resumed;
    } else {
      pending.push_back(i);
    }
  }
  const auto timings = run_jobs_here(*spec, *store, pending, {args.threads, args.quiet});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return finish_sweep(*spec, *store, timings, resumed, 1, wall, args.quiet);
}

}  // namespace auvplan::cli
