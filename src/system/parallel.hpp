// Runs fn(0), ..., fn(n - 1) on up to `threads` threads (0: the machine's cores). Each call must be
// independent (each builds its own model); the first exception thrown is rethrown after all have finished.
#pragma once

#include <functional>

namespace floatdyn {

void parallel_for(int n, int threads, const std::function<void(int)>& fn);

}  // namespace floatdyn
