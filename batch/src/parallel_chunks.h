#pragma once

// Items [0, n) in chunks, on the calling thread or a oneTBB arena.

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/partitioner.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "actpoly/batch/stance_batch.h"

#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define ACTPOLY_THREAD_SANITIZER
#endif
#endif
#if defined(__SANITIZE_THREAD__)
#define ACTPOLY_THREAD_SANITIZER
#endif

namespace actpoly::internal {

/** The chunks [0, chunks) on `threads` std::threads, each taking the next
 * chunk not yet taken; the first exception stops the others from taking
 * more and is rethrown after all have joined. ParallelChunks' execution
 * under ThreadSanitizer: oneTBB's synchronisation lives in the uninstrumented
 * libtbb, where ThreadSanitizer cannot see it, while std::thread's joins and
 * the atomic counter are seen. The chunks, and so the results, are the
 * same. */
template <typename RunChunk>
void RunChunksOnThreads(std::size_t chunks, int threads, const RunChunk& run_chunk) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first_error;
  std::mutex error_lock;
  const auto work = [&] {
    for (std::size_t c = next++; c < chunks && !failed; c = next++) {
      try {
        run_chunk(c);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_lock);
        if (!first_error) first_error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  for (std::thread& thread : pool) thread.join();
  if (first_error) std::rethrow_exception(first_error);
}

/** body(begin, end) over [0, n) in chunks of batch.chunk: in order on the
 * calling thread when batch.threads is 1, else on an arena of that many
 * threads (each chunk on one thread, in order within it), batch.progress
 * called under a lock after each. An exception of a body propagates to the
 * caller. */
template <typename Body>
void ParallelChunks(std::size_t n, const BatchOptions& batch, Body&& body) {
  if (batch.threads < 1) throw std::invalid_argument("threads = " + std::to_string(batch.threads) + " must be >= 1");
  if (batch.chunk < 1) throw std::invalid_argument("chunk must be >= 1");
  std::size_t done = 0;
  std::mutex progress;
  const auto run = [&](std::size_t begin, std::size_t end) {
    body(begin, end);
    const std::lock_guard<std::mutex> lock(progress);
    done += end - begin;
    if (batch.progress) batch.progress(done, n);
  };
  if (batch.threads == 1) {
    for (std::size_t begin = 0; begin < n; begin += batch.chunk) run(begin, std::min(n, begin + batch.chunk));
    return;
  }
  const std::size_t chunks = (n + batch.chunk - 1) / batch.chunk;
  const auto run_chunk = [&](std::size_t c) { run(c * batch.chunk, std::min(n, (c + 1) * batch.chunk)); };
#if defined(ACTPOLY_THREAD_SANITIZER)
  RunChunksOnThreads(chunks, batch.threads, run_chunk);
#else
  // More threads than cores are allowed for this call only (oneTBB caps an
  // arena at the machine's concurrency otherwise).
  oneapi::tbb::global_control allowed(
      oneapi::tbb::global_control::max_allowed_parallelism,
      std::max<std::size_t>(static_cast<std::size_t>(batch.threads), oneapi::tbb::this_task_arena::max_concurrency()));
  oneapi::tbb::task_arena arena(batch.threads);
  arena.execute([&] {
    oneapi::tbb::parallel_for(
        oneapi::tbb::blocked_range<std::size_t>(0, chunks, 1),
        [&](const oneapi::tbb::blocked_range<std::size_t>& r) {
          for (std::size_t c = r.begin(); c < r.end(); ++c) run_chunk(c);
        },
        oneapi::tbb::simple_partitioner());
  });
#endif
}

}  // namespace actpoly::internal
