// The output folder of a sweep (docs/sweep.md): one file per finished job, written atomically,
// so that a sweep that stopped (a failed job, a killed rank, a full queue's time limit) resumes
// from the jobs already written without redoing them; and the result set gathered from them.
//
//   DIR/jobs/job-000012.json         job 12's result (its "key" says which job and settings)
//   DIR/jobs/job-000012.failed.json  job 12's error, when it failed (retried on the next run)
//   DIR/sweep_result.json            every job in index order: the deterministic result set
//   DIR/sweep_summary.md             medians over the seeds, per scenario, strategy and level
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/error.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/sweep/sweep_spec.hpp"

namespace auvplan::sweep {

struct SweepStatus {
  std::size_t jobs = 0;
  std::size_t done = 0;
  std::vector<std::size_t> failed;   // jobs whose last run failed
  std::vector<std::size_t> missing;  // jobs never finished (neither done nor failed)
  [[nodiscard]] bool complete() const noexcept { return done == jobs; }
};

class SweepStore {
 public:
  // Creates DIR and DIR/jobs when needed. Errors: io_write_failed naming the folder.
  static Expected<SweepStore> open(const std::filesystem::path& directory, const SweepSpec& spec);

  // The stored result of `job_index` when it exists and was computed for this job and settings
  // (its key matches); nullopt otherwise (absent, unreadable, or stale: then it is recomputed).
  [[nodiscard]] std::optional<std::string> stored_result(std::size_t job_index) const;

  Expected<void> write_result(std::size_t job_index, const std::string& result_json) const;
  Expected<void> write_failure(std::size_t job_index, const Error& error, int rank) const;

  // Gathers every job into sweep_result.json and sweep_summary.md (both written atomically).
  Expected<SweepStatus> assemble() const;

  [[nodiscard]] std::filesystem::path job_path(std::size_t job_index) const;
  [[nodiscard]] std::filesystem::path failure_path(std::size_t job_index) const;
  [[nodiscard]] const std::filesystem::path& directory() const noexcept { return directory_; }

 private:
  SweepStore(std::filesystem::path directory, const SweepSpec& spec) : directory_(std::move(directory)), spec_(&spec) {}
  std::filesystem::path directory_;
  const SweepSpec* spec_;
};

}  // namespace auvplan::sweep
