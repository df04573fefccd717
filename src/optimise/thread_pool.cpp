#include "optimise/thread_pool.hpp"

#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan::optimise::detail {

ThreadPool::ThreadPool(std::size_t threads) {
  const std::size_t extra = threads > 1 ? threads - 1 : 0;
  helpers_.reserve(extra);
  for (std::size_t w = 0; w < extra; ++w) helpers_.emplace_back([this, w] { helper_loop(w + 1); });
}

ThreadPool::~ThreadPool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& t : helpers_) t.join();
}

void ThreadPool::work(std::size_t worker) {
  while (true) {
    const std::size_t i = next_.fetch_add(1, std::memory_order_relaxed);
    if (i >= count_) break;
    (*task_)(i, worker);
  }
}

void ThreadPool::helper_loop(std::size_t worker) {
  // Each helper computes in the kernel's floating-point environment (round-to-nearest, no
  // FTZ/DAZ) whatever the creating thread's was: results must not depend on which thread ran a task.
  const FpEnvironmentGuard fp_guard;
  std::size_t seen = 0;
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    work(worker);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      --busy_helpers_;
    }
    done_.notify_one();
  }
}

void ThreadPool::run(std::size_t count, const Task& task) {
  if (count == 0) return;
  if (helpers_.empty() || count == 1) {
    for (std::size_t i = 0; i < count; ++i) task(i, 0);
    return;
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    task_ = &task;
    count_ = count;
    next_.store(0, std::memory_order_relaxed);
    busy_helpers_ = helpers_.size();
    ++generation_;
  }
  wake_.notify_all();
  work(0);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return busy_helpers_ == 0; });
}

}  // namespace auvplan::optimise::detail
