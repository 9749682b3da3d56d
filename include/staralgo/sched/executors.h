// Thread backends for the searches: oneTBB (a task_arena of the requested concurrency, one
// long-running task per worker), persistent std::threads, or inline (the caller's thread only).
// Which exist depends on the build (STARALGO_WITH_TBB); kAuto picks oneTBB when built with it.
#pragma once

#include <memory>

#include "staralgo/core/executor.h"

namespace staralgo::sched {

enum class Backend { kAuto, kTbb, kThreads, kInline };

/// An executor of `threads` concurrent tasks (1..16). Throws InvalidArgument for a bad count
/// or a backend this build does not have.
std::unique_ptr<Executor> make_executor(int threads, Backend backend = Backend::kAuto);
/// True when the library was built with oneTBB.
bool has_tbb() noexcept;
const char* to_string(Backend b) noexcept;

}  // namespace staralgo::sched
