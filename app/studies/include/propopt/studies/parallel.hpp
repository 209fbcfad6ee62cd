// The one thread pool of the studies: a parallel loop over independent tasks (sweep laminates, grid
// points, whole optimizations). Each task writes only its own slot, so the results do not depend on
// the thread count or on the order the tasks finish.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "propopt/runtime/interrupt.hpp"

namespace propopt {

// The number of worker threads for `requested` (0 = the hardware's), never more than `tasks`.
inline int worker_count(int requested, std::size_t tasks) {
  int n = requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(n), std::max<std::size_t>(tasks, 1)));
}

// Runs task(i) for i = 0..count-1 on `threads` workers. The first exception (lowest index) is
// rethrown after every worker has stopped; after a signal the remaining tasks throw Interrupted.
inline void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& task) {
  const int workers = worker_count(threads, count);
  if (workers <= 1) {
    for (std::size_t i = 0; i < count; ++i) {
      throw_if_interrupted();
      task(i);
    }
    return;
  }
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  std::size_t error_index = count;
  auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        throw_if_interrupted();  // a signal stops the loop at the next task (interrupt.hpp)
        task(i);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (i < error_index) {
          error_index = i;
          error = std::current_exception();
        }
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  if (error) {
    throw_if_interrupted();  // a task's error caused by the stop (or racing with it) reports the stop
    std::rethrow_exception(error);
  }
}

}  // namespace propopt
