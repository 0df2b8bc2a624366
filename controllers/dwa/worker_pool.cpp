#include "controllers/dwa/worker_pool.hpp"

#include <algorithm>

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
  for (int task = thread; task < n_tasks_; task += n_threads_) (*fn_)(task, thread);
}

void WorkerPool::worker(int thread) {
  long seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mu_);
      start_cv_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    run_share(thread);
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (--pending_ == 0) done_cv_.notify_one();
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
    pending_ = n_threads_ - 1;
    ++generation_;
  }
  start_cv_.notify_all();
  run_share(0);
  std::unique_lock<std::mutex> lock(mu_);
  done_cv_.wait(lock, [&] { return pending_ == 0; });
}

}  // namespace skyherd
