// A deliberately racy body run by ParallelChunks on two threads: both chunks
// write one unguarded counter. Built only with ACTPOLY_SANITIZE_THREAD, where
// the test Tsan.ARaceBetweenChunksIsReported requires ThreadSanitizer to
// report it: the threaded suite's setup can see a race between chunks.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

#include "parallel_chunks.h"

int main() {
  long counter = 0;
  std::atomic<int> arrived{0};
  actpoly::BatchOptions batch;
  batch.threads = 2;
  batch.chunk = 1;
  actpoly::internal::ParallelChunks(2, batch, [&](std::size_t, std::size_t) {
    ++counter;  // the race: no lock, no atomic
    // Each chunk waits (a bounded time) for the other, so that they run on
    // two threads; the write above precedes this chunk's arrival, so the
    // atomic orders neither write after the other.
    ++arrived;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (arrived < 2 && std::chrono::steady_clock::now() < until) std::this_thread::yield();
  });
  std::printf("counter = %ld\n", counter);
  return 0;
}
