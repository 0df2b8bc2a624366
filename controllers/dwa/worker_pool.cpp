#include "controllers/dwa/worker_pool.hpp"

#include <algorithm>
#include <chrono>

namespace skyherd {

WorkerPool::WorkerPool(int threads) : n_threads_(std::max(1, threads)) {
  for (int t = 1; t < n_threads_; ++t) threads_.emplace_back(&WorkerPool::worker, this, t);
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  start_cv_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::run_share(int thread) {
  for (int task; (task = next_task_.fetch_add(1, std::memory_order_relaxed)) < n_tasks_;)
    (*fn_)(task, thread);
}

namespace {
// How long a thread spins for the next batch (or the calling thread for the
// end of one) before it sleeps: a few replans' worth at small N.
constexpr auto kSpin = std::chrono::microseconds(2000);

// Spins until done() or kSpin has passed; returns done().
template <class F>
bool spin_until(F&& done) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0;; ++k) {
    if (done()) return true;
    if ((k & 63) == 63 && std::chrono::steady_clock::now() - t0 > kSpin) return false;
    std::this_thread::yield();
  }
}
}  // namespace

void WorkerPool::worker(int thread) {
  long seen = 0;
  for (;;) {
    if (!spin_until([&] { return generation_.load(std::memory_order_acquire) != seen; })) {
      std::unique_lock<std::mutex> lock(mu_);
      start_cv_.wait(lock, [&] { return stop_ || generation_.load() != seen; });
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (stop_) return;
    }
    seen = generation_.load(std::memory_order_acquire);
    run_share(thread);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard<std::mutex> lock(mu_);
      done_cv_.notify_one();
    }
  }
}

void WorkerPool::run(int n_tasks, const std::function<void(int, int)>& fn) {
  if (n_threads_ == 1) {
    for (int task = 0; task < n_tasks; ++task) fn(task, 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mu_);
    fn_ = &fn;
    n_tasks_ = n_tasks;
    next_task_.store(0, std::memory_order_relaxed);
    pending_.store(n_threads_ - 1, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
  }
  start_cv_.notify_all();
  run_share(0);
  if (spin_until([&] { return pending_.load(std::memory_order_acquire) == 0; })) return;
  std::unique_lock<std::mutex> lock(mu_);
  done_cv_.wait(lock, [&] { return pending_.load() == 0; });
}

}  // namespace skyherd
