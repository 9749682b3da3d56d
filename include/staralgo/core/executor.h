// Executor: runs `n` long-lived tasks in parallel and waits for all of them.
//
// The search algorithms use this interface and never a thread library: the sched layer provides
// a oneTBB backend (task_arena + task_group), a std::thread backend (persistent threads) and an
// inline backend (one thread, the caller's). Task 0 always runs on the calling thread, so a
// single-task run costs no thread hand-off. Tasks must not throw (searches are noexcept).
#pragma once

namespace staralgo {

class Executor {
 public:
  /// A task body: called once with each index in [0, n).
  class Task {
   public:
    virtual void run(int index) noexcept = 0;

   protected:
    ~Task() = default;
  };

  virtual ~Executor() = default;
  /// Runs task.run(0..n-1) concurrently (n <= concurrency()), blocking until all return.
  virtual void run(int n, Task& task) noexcept = 0;
  /// How many tasks can run at once.
  virtual int concurrency() const noexcept = 0;
};

/// Runs every task on the calling thread, one after another (no threads at all).
class InlineExecutor final : public Executor {
 public:
  void run(int n, Task& task) noexcept override {
    for (int i = 0; i < n; ++i) task.run(i);
  }
  int concurrency() const noexcept override { return 1; }
};

}  // namespace staralgo
