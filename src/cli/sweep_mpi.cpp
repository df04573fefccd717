// The sweep across MPI ranks (docs/sweep.md "MPI"). Compiled only when CMake found MPI.
//
// Dynamic hand-out: rank 0 keeps the queue of pending jobs and gives the next one to whichever
// worker asks; jobs differ in cost (a Paria plan is ~10x a Map 1 plan), so a static split would
// leave ranks idle. Rank 0 also works, on a second thread, because on small allocations (this
// machine: 2 ranks) a dispatcher-only rank would waste half of them; only rank 0's main thread calls
// MPI (MPI_THREAD_FUNNELED). Workers send each result back to rank 0, which alone writes the
// output folder, so the ranks need no shared file system and no two processes write one file.
//
// Messages (all to or from rank 0):
//   worker -> 0  kTagReady   (empty)                    first request for work
//   0 -> worker  kTagJob     uint64 job index
//   0 -> worker  kTagStop    (empty)                    no more jobs
//   worker -> 0  kTagResult  [uint64 index][uint8 ok][double seconds][text]
//                            text: the job's result JSON, or the error as JSON when ok = 0; it also
//                            asks for the next job.
#include <mpi.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "auvplan/sweep/sweep_job_runner.hpp"
#include "cli/commands.hpp"
#include "cli/sweep_command.hpp"
#include "cli/sweep_execution.hpp"

namespace auvplan::cli {

namespace {

constexpr int kTagReady = 1;
constexpr int kTagJob = 2;
constexpr int kTagStop = 3;
constexpr int kTagResult = 4;

struct Outcome {
  std::size_t index = 0;
  int rank = 0;
  double seconds = 0.0;
  bool ok = false;
  std::string text;  // result JSON, or the error as JSON
};

std::string error_to_text(const Error& e) {
  return nlohmann::json{{"code", static_cast<std::int32_t>(e.code)}, {"source", e.source}, {"field", e.field},
                        {"message", e.message}}
      .dump();
}

Error error_from_text(const std::string& text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object()) return make_error(ErrorCode::internal, "a worker sent an unreadable error record", "mpi");
  return make_error(static_cast<ErrorCode>(j.value("code", 99)), j.value("message", std::string()),
                    j.value("source", std::string()), j.value("field", std::string()));
}

Outcome run_one(sweep::SweepJobRunner& runner, std::size_t index, int rank) {
  const auto started = std::chrono::steady_clock::now();
  auto result = runner.run(index);
  Outcome o;
  o.index = index;
  o.rank = rank;
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  o.ok = result.has_value();
  o.text = result ? std::move(*result) : error_to_text(result.error());
  return o;
}

std::vector<char> pack(const Outcome& o) {
  std::vector<char> buffer(sizeof(std::uint64_t) + 1 + sizeof(double) + o.text.size());
  const std::uint64_t index = o.index;
  std::memcpy(buffer.data(), &index, sizeof index);
  buffer[sizeof index] = o.ok ? 1 : 0;
  std::memcpy(buffer.data() + sizeof index + 1, &o.seconds, sizeof o.seconds);
  std::memcpy(buffer.data() + sizeof index + 1 + sizeof(double), o.text.data(), o.text.size());
  return buffer;
}

Outcome unpack(const std::vector<char>& buffer, int rank) {
  Outcome o;
  o.rank = rank;
  constexpr std::size_t header = sizeof(std::uint64_t) + 1 + sizeof(double);
  if (buffer.size() < header) {
    o.ok = false;
    o.text = error_to_text(make_error(ErrorCode::internal, "a worker sent a truncated result message", "mpi"));
    return o;
  }
  std::uint64_t index = 0;
  std::memcpy(&index, buffer.data(), sizeof index);
  o.index = static_cast<std::size_t>(index);
  o.ok = buffer[sizeof index] != 0;
  std::memcpy(&o.seconds, buffer.data() + sizeof index + 1, sizeof o.seconds);
  o.text.assign(buffer.data() + header, buffer.size() - header);
  return o;
}

// Rank 0: the queue, the local worker thread, and the only writer of the output folder.
std::vector<JobTiming> dispatch(const sweep::SweepSpec& spec, const sweep::SweepStore& store,
                                const std::vector<std::size_t>& pending, int ranks, const SweepArguments& args) {
  std::mutex mutex;
  std::deque<std::size_t> queue(pending.begin(), pending.end());
  std::deque<Outcome> local_done;
  std::atomic<bool> local_finished{false};

  auto next_job = [&]() -> std::optional<std::size_t> {
    std::lock_guard<std::mutex> lock(mutex);
    if (queue.empty()) return std::nullopt;
    const std::size_t j = queue.front();
    queue.pop_front();
    return j;
  };

  std::thread local([&] {
    sweep::SweepJobRunner runner(spec, args.threads);
    while (auto j = next_job()) {
      Outcome o = run_one(runner, *j, 0);
      std::lock_guard<std::mutex> lock(mutex);
      local_done.push_back(std::move(o));
    }
    local_finished = true;
  });

  std::vector<JobTiming> timings;
  std::size_t finished = 0;
  auto record = [&](const Outcome& o) {
    Expected<void> written = o.ok ? store.write_result(o.index, o.text) : store.write_failure(o.index, error_from_text(o.text), o.rank);
    const bool ok = o.ok && written.has_value();
    if (!written) std::fprintf(stderr, "auvplan: %s\n", written.error().describe().c_str());
    ++finished;
    if (!args.quiet) {
      std::fprintf(stderr, "[%zu/%zu] job %zu %s on rank %d in %.1f s%s%s\n", finished, pending.size(), o.index,
                   ok ? "done" : "FAILED", o.rank, o.seconds, o.ok ? "" : ": ",
                   o.ok ? "" : error_from_text(o.text).describe().c_str());
    }
    timings.push_back({o.index, o.rank, o.seconds, ok});
  };
  auto send_next = [&](int worker) -> bool {
    if (auto j = next_job()) {
      const std::uint64_t index = *j;
      MPI_Send(&index, 1, MPI_UINT64_T, worker, kTagJob, MPI_COMM_WORLD);
      return true;
    }
    MPI_Send(nullptr, 0, MPI_BYTE, worker, kTagStop, MPI_COMM_WORLD);
    return false;
  };

  int active_workers = ranks - 1;
  bool local_drained = false;
  while (active_workers > 0 || !local_drained) {
    bool progressed = false;
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag) {
      progressed = true;
      int count = 0;
      MPI_Get_count(&status, MPI_BYTE, &count);
      std::vector<char> buffer(static_cast<std::size_t>(count));
      MPI_Recv(buffer.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (status.MPI_TAG == kTagResult) record(unpack(buffer, status.MPI_SOURCE));
      if (!send_next(status.MPI_SOURCE)) --active_workers;
    }
    std::deque<Outcome> done_here;
    {
      std::lock_guard<std::mutex> lock(mutex);
      done_here.swap(local_done);
    }
    for (const Outcome& o : done_here) record(o);
    if (!done_here.empty()) progressed = true;
    if (local_finished.load()) {
      std::lock_guard<std::mutex> lock(mutex);
      local_drained = local_done.empty();
    }
    // Jobs take seconds; a millisecond's nap costs nothing and keeps the dispatcher off the cores.
    if (!progressed) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  local.join();
  for (const Outcome& o : local_done) record(o);
  return timings;
}

void work(const sweep::SweepSpec& spec, int rank, const SweepArguments& args) {
  sweep::SweepJobRunner runner(spec, args.threads);
  MPI_Send(nullptr, 0, MPI_BYTE, 0, kTagReady, MPI_COMM_WORLD);
  for (;;) {
    MPI_Status status;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kTagStop) {
      MPI_Recv(nullptr, 0, MPI_BYTE, 0, kTagStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      return;
    }
    std::uint64_t index = 0;
    MPI_Recv(&index, 1, MPI_UINT64_T, 0, kTagJob, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    const std::vector<char> buffer = pack(run_one(runner, static_cast<std::size_t>(index), rank));
    MPI_Send(buffer.data(), static_cast<int>(buffer.size()), MPI_BYTE, 0, kTagResult, MPI_COMM_WORLD);
  }
}

}  // namespace

int run_sweep_across_ranks(const SweepArguments& args) {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS || provided < MPI_THREAD_FUNNELED) {
    return report(make_error(ErrorCode::internal, "MPI_Init_thread did not provide MPI_THREAD_FUNNELED", "mpi"));
  }
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const auto started = std::chrono::steady_clock::now();

  // Every rank parses the sweep (it needs the scenarios); all must succeed before any job starts.
  auto spec = sweep::load_sweep_spec(args.sweep_file);
  int exit_code = kExitOk;
  if (!spec) {
    std::fprintf(stderr, "auvplan: rank %d: %s\n", rank, spec.error().describe().c_str());
    exit_code = exit_code_for(spec.error());
  }
  std::optional<sweep::SweepStore> store;
  std::vector<std::size_t> pending;
  std::size_t resumed = 0;
  if (rank == 0 && spec) {
    auto opened = sweep::SweepStore::open(args.out, *spec);
    if (!opened) {
      exit_code = report(opened.error());
    } else {
      store.emplace(std::move(*opened));
      for (std::size_t i = 0; i < spec->job_count(); ++i) {
        if (!args.restart && store->stored_result(i)) {
          ++resumed;
        } else {
          pending.push_back(i);
        }
      }
    }
  }
  int worst = exit_code;
  MPI_Allreduce(&exit_code, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (worst != kExitOk) {
    MPI_Finalize();
    return worst;
  }

  int result = kExitOk;
  if (rank == 0) {
    const auto timings = dispatch(*spec, *store, pending, ranks, args);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    result = finish_sweep(*spec, *store, timings, resumed, ranks, wall, args.quiet);
  } else {
    work(*spec, rank, args);
  }
  // Every rank leaves with rank 0's verdict, so that mpirun's exit code is the sweep's.
  MPI_Bcast(&result, 1, MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Finalize();
  return result;
}

}  // namespace auvplan::cli
