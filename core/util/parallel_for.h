#pragma once
/// The engine's one worker pool: runs of a batch, seeds of an evaluation and a study's assessment
/// runs are all spread over threads this way.
#include <cstddef>
#include <functional>

namespace automode {

/// Calls body(k) for every k in [0, n) on min(jobs, n) threads, the calling thread one of them;
/// each thread takes the next k as soon as it is free, so long and short runs mix. body may
/// return false to stop handing out indices (the calls already started finish). Results belong
/// in slots indexed by k: the order in which calls finish is not defined.
void parallel_for(size_t n, int jobs, const std::function<bool(size_t)>& body);

}  // namespace automode
