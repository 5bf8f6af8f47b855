#pragma once

// Items [0, n) in chunks, on the calling thread or a oneTBB arena.

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/partitioner.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <string>

#include "actpoly/batch/stance_batch.h"

namespace actpoly::internal {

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
  // More threads than cores are allowed for this call only (oneTBB caps an
  // arena at the machine's concurrency otherwise).
  oneapi::tbb::global_control allowed(
      oneapi::tbb::global_control::max_allowed_parallelism,
      std::max<std::size_t>(static_cast<std::size_t>(batch.threads), oneapi::tbb::this_task_arena::max_concurrency()));
  oneapi::tbb::task_arena arena(batch.threads);
  const std::size_t chunks = (n + batch.chunk - 1) / batch.chunk;
  arena.execute([&] {
    oneapi::tbb::parallel_for(
        oneapi::tbb::blocked_range<std::size_t>(0, chunks, 1),
        [&](const oneapi::tbb::blocked_range<std::size_t>& r) {
          for (std::size_t c = r.begin(); c < r.end(); ++c) run(c * batch.chunk, std::min(n, (c + 1) * batch.chunk));
        },
        oneapi::tbb::simple_partitioner());
  });
}

}  // namespace actpoly::internal
