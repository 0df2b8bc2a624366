#pragma once
// A fixed pool of threads for the candidate rollouts. Threads take the next
// task as they finish one (candidates differ in cost: one that barely moves
// the flock reuses most of the reference rollout), and each task writes only
// its own result slot with a thread-private model whose results do not depend
// on what it ran before, so results are the same bits whatever the thread
// count and whichever thread ran a task. Between batches a thread spins for
// a short while before it sleeps: waking a sleeping thread takes long on a
// virtual machine's idle core, longer than a whole replan at small N.
#include <atomic>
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
  std::atomic<int> next_task_{0};
  std::atomic<long> generation_{0};  // written under mu_, read spinning without it
  std::atomic<int> pending_{0};      // helper threads still in the batch
  bool stop_ = false;                // under mu_
};

}  // namespace skyherd
