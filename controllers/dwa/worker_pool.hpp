#pragma once
// A fixed pool of threads for the candidate rollouts. Tasks are split
// statically (thread t takes tasks t, t + T, ...), each task writes only its
// own result slot, so results are the same bits whatever the thread count.
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace skyherd {

class WorkerPool {
 public:
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return n_threads_; }
  // Runs fn(task, thread) for task in [0, n_tasks); returns when all are done.
  // The calling thread works as thread 0.
  void run(int n_tasks, const std::function<void(int task, int thread)>& fn);

 private:
  void worker(int thread);
  void run_share(int thread);

  int n_threads_;
  std::vector<std::thread> threads_;
  std::mutex mu_;
  std::condition_variable start_cv_, done_cv_;
  const std::function<void(int, int)>* fn_ = nullptr;
  int n_tasks_ = 0;
  long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
};

}  // namespace skyherd
