/// \file
/// \brief Independent tasks 0..n-1 on a few threads, results in the caller's slots.
///
/// So nothing depends on the thread count or which thread finishes first. The runner, the
/// verifier's draws and the tuner's draws share it.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

#include "ilc/core/interrupt.hpp"

namespace ilc {

/// \brief Runs task(i) for every i in [0, n) on min(n, threads) threads.
///
/// After all have finished: a stop asked for (SIGINT/SIGTERM) is thrown first, then the exception
/// of the lowest i that threw, so the error reported does not depend on timing either.
/// \tparam Task callable as task(std::size_t i)
/// \param n the number of tasks
/// \param threads at most this many threads (0: one per core; the calling thread is one of them)
/// \param task the task, called once for every i
template <class Task>
void parallel_for(std::size_t n, int threads, const Task& task) {
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i; (i = next++) < n;) {
      try {
        task(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const std::size_t hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t nt = std::min(n, threads > 0 ? static_cast<std::size_t>(threads) : hw);
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < nt; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  throw_if_interrupted();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace ilc
