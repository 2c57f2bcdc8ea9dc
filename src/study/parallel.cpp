// parallel_for: a pool of worker threads over an atomic counter, the calling thread
// reporting progress (parallel.hpp).
#include "trackline/study/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace trackline::io {

void parallel_for(std::size_t count, unsigned jobs, const std::function<void(std::size_t)>& body,
                  const std::function<void(std::size_t)>& progress) {
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t workers_running = 0;
  std::exception_ptr error;

  const auto worker = [&] {
    try {
      for (std::size_t i = next++; i < count && !stop.load(std::memory_order_relaxed); i = next++) {
        body(i);
        done.fetch_add(1, std::memory_order_relaxed);
      }
    } catch (...) {
      const std::lock_guard lock(mutex);
      if (!error) error = std::current_exception();
      stop = true;
    }
    const std::lock_guard lock(mutex);
    --workers_running;
    changed.notify_all();
  };

  const std::size_t threads = count == 0 ? 0 : std::max<std::size_t>(1, std::min<std::size_t>(jobs, count));
  std::vector<std::thread> pool;
  pool.reserve(threads);
  {
    const std::lock_guard lock(mutex);
    workers_running = threads;
  }
  try {
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
  } catch (...) {
    // No thread could be started: stop the ones that were and let them finish.
    stop = true;
    {
      const std::lock_guard lock(mutex);
      workers_running -= threads - pool.size();
    }
    for (std::thread& t : pool) t.join();
    throw;
  }
  {
    std::unique_lock lock(mutex);
    while (!changed.wait_for(lock, std::chrono::milliseconds(250), [&] { return workers_running == 0; })) {
      lock.unlock();
      if (progress) progress(done.load());
      lock.lock();
    }
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (progress) progress(done.load());
}

}  // namespace trackline::io
