#pragma once
/// @file
/// The one thread pool of trackline's studies (`trackline sweep` and `trackline reproduce`).

#include <chrono>
#include <cstddef>
#include <functional>

namespace trackline::io {

/// Calls `body(i)` once for every i in [0, count) on min(jobs, count) worker threads (at
/// least one), each taking the next index from an atomic counter. `body(i)` must write only
/// what belongs to index i (e.g. slot i of a vector sized beforehand): then the results do
/// not depend on `jobs` or on the scheduling, since each index is computed alone.
///
/// `progress(done)`, if given, is called on the calling thread, which only waits, about four
/// times a second while the workers run and once at the end with done == count; `done`
/// counts the calls of `body` that have returned.
///
/// @throws the first exception a call of `body` throws, once every worker has stopped: after
/// one call throws, the workers take no further index, finish the calls under way and end;
/// `progress` is then not called for the end. With count == 0 nothing runs.
void parallel_for(std::size_t count, unsigned jobs, const std::function<void(std::size_t index)>& body,
                  const std::function<void(std::size_t done)>& progress = {});

}  // namespace trackline::io
