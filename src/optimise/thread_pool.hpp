// A small fixed pool of evaluation threads (private to the optimiser). The calling thread takes
// part as worker 0; indices are handed out dynamically, so the schedule varies from run to run,
// but every task writes only its own slot, so the results do not depend on it.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace auvplan::optimise::detail {

class ThreadPool {
 public:
  using Task = std::function<void(std::size_t index, std::size_t worker)>;

  // `threads` workers in total, including the caller (1 = no extra thread).
  explicit ThreadPool(std::size_t threads);
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;
  ~ThreadPool();

  [[nodiscard]] std::size_t size() const noexcept { return helpers_.size() + 1; }
  // Runs task(i, worker) for i in [0, count) and returns when all are done. Tasks must not throw.
  void run(std::size_t count, const Task& task);

 private:
  void helper_loop(std::size_t worker);
  void work(std::size_t worker);

  std::vector<std::thread> helpers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  std::size_t generation_ = 0;
  bool stopping_ = false;
  const Task* task_ = nullptr;
  std::size_t count_ = 0;
  std::atomic<std::size_t> next_{0};
  std::size_t busy_helpers_ = 0;
};

}  // namespace auvplan::optimise::detail
