#include "staralgo/sched/executors.h"

#include <fmt/format.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "staralgo/core/error.h"

#if defined(STARALGO_WITH_TBB)
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#endif

namespace staralgo::sched {

namespace {

// Persistent threads, woken by a generation counter. The hand-off mutex is outside the search
// hot path: it is taken once per run() per thread.
class ThreadExecutor final : public Executor {
 public:
  explicit ThreadExecutor(int threads) : n_(threads) {
    for (int i = 1; i < n_; ++i) threads_.emplace_back([this, i] { loop(i); });
  }
  ~ThreadExecutor() override {
    {
      std::lock_guard<std::mutex> lock(m_);
      quit_ = true;
      ++generation_;
    }
    cv_.notify_all();
    for (auto& t : threads_) t.join();
  }
  void run(int n, Task& task) noexcept override {
    n = std::min(n, n_);
    {
      std::lock_guard<std::mutex> lock(m_);
      task_ = &task;
      active_ = n;
      pending_ = n - 1;
      ++generation_;
    }
    cv_.notify_all();
    task.run(0);
    std::unique_lock<std::mutex> lock(m_);
    done_cv_.wait(lock, [this] { return pending_ == 0; });
    task_ = nullptr;
  }
  int concurrency() const noexcept override { return n_; }

 private:
  void loop(int index) {
    std::uint64_t seen = 0;
    for (;;) {
      Task* task = nullptr;
      {
        std::unique_lock<std::mutex> lock(m_);
        cv_.wait(lock, [&] { return generation_ != seen; });
        seen = generation_;
        if (quit_) return;
        if (index >= active_) continue;
        task = task_;
      }
      task->run(index);
      {
        std::lock_guard<std::mutex> lock(m_);
        --pending_;
      }
      done_cv_.notify_one();
    }
  }

  int n_;
  std::vector<std::thread> threads_;
  std::mutex m_;
  std::condition_variable cv_, done_cv_;
  std::uint64_t generation_ = 0;
  Task* task_ = nullptr;
  int active_ = 0, pending_ = 0;
  bool quit_ = false;
};

#if defined(STARALGO_WITH_TBB)
class TbbExecutor final : public Executor {
 public:
  explicit TbbExecutor(int threads) : n_(threads), arena_(threads) {}
  void run(int n, Task& task) noexcept override {
    n = std::min(n, n_);
    arena_.execute([&] {
      tbb::task_group group;
      for (int i = 1; i < n; ++i) group.run([&task, i] { task.run(i); });
      task.run(0);
      group.wait();
    });
  }
  int concurrency() const noexcept override { return n_; }

 private:
  int n_;
  tbb::task_arena arena_;
};
#endif

}  // namespace

bool has_tbb() noexcept {
#if defined(STARALGO_WITH_TBB)
  return true;
#else
  return false;
#endif
}

const char* to_string(Backend b) noexcept {
  switch (b) {
    case Backend::kAuto: return "auto";
    case Backend::kTbb: return "tbb";
    case Backend::kThreads: return "threads";
    case Backend::kInline: return "inline";
  }
  return "?";
}

std::unique_ptr<Executor> make_executor(int threads, Backend backend) {
  if (threads < 1 || threads > 16) throw InvalidArgument(fmt::format("threads = {} is outside 1..16", threads));
  if (backend == Backend::kAuto) backend = threads == 1 ? Backend::kInline : (has_tbb() ? Backend::kTbb : Backend::kThreads);
  switch (backend) {
    case Backend::kInline: return std::make_unique<InlineExecutor>();
    case Backend::kThreads: return std::make_unique<ThreadExecutor>(threads);
    case Backend::kTbb:
#if defined(STARALGO_WITH_TBB)
      return std::make_unique<TbbExecutor>(threads);
#else
      throw InvalidArgument("this build of staralgo has no oneTBB backend (STARALGO_WITH_TBB=OFF)");
#endif
    case Backend::kAuto: break;
  }
  throw InvalidArgument("unknown backend");
}

}  // namespace staralgo::sched
