#pragma once
// Runs task(i) for i in [0, n) on `threads` threads. Tasks must write only
// their own results, so the outcome never depends on the thread count or the
// schedule. The first exception thrown by a task is rethrown here.
#include <functional>

namespace micro3d {

void parallel_for(int n, int threads, const std::function<void(int)>& task);

// The default thread count: every hardware thread.
int default_thread_count();

}  // namespace micro3d
