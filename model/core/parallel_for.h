// The one small thread pool: body(i) for every i in [0, count) on up to `workers` threads
// (the calling thread is one of them), each taking the next index in turn. Standard
// library only, header-only: the learner's sweep and the protocols' geometry search share it
// (floor 0, model/core).
//
// After a failure no new index starts; the indices already started finish, and the failure
// of the lowest index is rethrown. Indices are taken in increasing order, so every index
// below a failed one has started: the rethrown failure is the first in index order, whatever
// the number of threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace eyehand {

// workers = 0: one per hardware thread. body must be safe to call concurrently for different i.
template <typename Body>
void parallel_for(std::size_t count, std::size_t workers, Body&& body) {
  if (workers == 0) workers = std::max(1u, std::thread::hardware_concurrency());
  workers = std::min(workers, count);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::vector<std::exception_ptr> failure(count);
  auto work = [&] {
    for (std::size_t i = next++; i < count && !failed; i = next++) {
      try {
        body(i);
      } catch (...) {
        failure[i] = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers > 0 ? workers - 1 : 0);
  for (std::size_t t = 1; t < workers; ++t) pool.emplace_back(work);
  if (workers > 0) work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : failure)
    if (e) std::rethrow_exception(e);
}

}  // namespace eyehand
