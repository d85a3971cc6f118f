// A minimal parallel loop for the library's embarrassingly parallel stages (one fit per seed,
// one contact per patch). Each index is processed exactly once by one worker, and a caller that
// writes result i only from body(i) gets output independent of the thread count. Written here
// rather than taken from a library: it is 40 lines over std::thread, and OpenMP or TBB would
// add a runtime dependency to every consumer of the installed package.
#pragma once

#include <cstddef>
#include <functional>

namespace foothold::internal {

/// The worker count for a `threads` option: `threads` when > 0, else the hardware concurrency
/// (at least 1).
int ResolveThreadCount(int threads);

/// Calls body(i) for every i in [0, count), on min(threads, count) threads (the calling thread
/// is one of them; 1: all on the caller, in order). Indices are handed out dynamically. If a
/// body throws, the remaining indices are skipped and the first exception is rethrown on the
/// caller once every worker has stopped.
void ParallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& body);

}  // namespace foothold::internal
