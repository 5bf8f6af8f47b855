// The chunked executions of batch/src/parallel_chunks.h: oneTBB's (the
// library's) and the std::thread one that ThreadSanitizer builds use. Each
// runs every chunk once, with the same bounds, and passes a body's exception
// to the caller.
#include "parallel_chunks.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

namespace actpoly::internal {
namespace {

// Each chunk writes only its own slots: begin into first[c], end into last[c].
struct ChunkRecord {
  explicit ChunkRecord(std::size_t chunks) : first(chunks, -1), last(chunks, -1), runs(chunks) {}
  std::vector<long> first, last;
  std::vector<std::atomic<int>> runs;
};

TEST(ParallelChunksTest, EveryChunkRunsOnceWithItsBoundsOnAnyThreadCount) {
  const std::size_t n = 1000;
  for (const int threads : {1, 2, 7}) {
    for (const std::size_t chunk : {std::size_t{1}, std::size_t{64}, std::size_t{999}, std::size_t{5000}}) {
      BatchOptions batch;
      batch.threads = threads;
      batch.chunk = chunk;
      const std::size_t chunks = (n + chunk - 1) / chunk;
      ChunkRecord record(chunks);
      std::vector<std::size_t> progress;
      batch.progress = [&](std::size_t done, std::size_t total) {
        EXPECT_EQ(total, n);
        progress.push_back(done);
      };
      ParallelChunks(n, batch, [&](std::size_t begin, std::size_t end) {
        const std::size_t c = begin / chunk;
        record.first[c] = static_cast<long>(begin);
        record.last[c] = static_cast<long>(end);
        ++record.runs[c];
      });
      for (std::size_t c = 0; c < chunks; ++c) {
        EXPECT_EQ(record.runs[c], 1) << threads << " threads, chunk " << chunk << ": chunk " << c;
        EXPECT_EQ(record.first[c], static_cast<long>(c * chunk));
        EXPECT_EQ(record.last[c], static_cast<long>(std::min(n, (c + 1) * chunk)));
      }
      ASSERT_EQ(progress.size(), chunks);
      EXPECT_EQ(progress.back(), n);
      for (std::size_t k = 1; k < progress.size(); ++k) EXPECT_LT(progress[k - 1], progress[k]);
    }
  }
}

TEST(ParallelChunksTest, OnThreadsEveryChunkRunsOnceAndAnErrorIsRethrown) {
  for (const int threads : {1, 2, 7}) {
    std::vector<std::atomic<int>> runs(300);
    RunChunksOnThreads(runs.size(), threads, [&](std::size_t c) { ++runs[c]; });
    for (std::size_t c = 0; c < runs.size(); ++c) EXPECT_EQ(runs[c], 1) << threads << " threads: chunk " << c;

    try {
      RunChunksOnThreads(300, threads, [](std::size_t c) {
        if (c == 5 || c == 200) throw std::invalid_argument("chunk " + std::to_string(c));
      });
      ADD_FAILURE() << threads << " threads: no exception";
    } catch (const std::invalid_argument& error) {
      EXPECT_TRUE(std::string(error.what()) == "chunk 5" || std::string(error.what()) == "chunk 200") << error.what();
    }
  }
}

TEST(ParallelChunksTest, ABodysErrorReachesTheCaller) {
  for (const int threads : {1, 2, 7}) {
    BatchOptions batch;
    batch.threads = threads;
    batch.chunk = 10;
    EXPECT_THROW(ParallelChunks(100, batch,
                                [](std::size_t begin, std::size_t) {
                                  if (begin == 50) throw std::invalid_argument("stance 50");
                                }),
                 std::invalid_argument);
  }
}

TEST(ParallelChunksTest, BadOptionsAreNamed) {
  BatchOptions batch;
  batch.threads = 0;
  EXPECT_THROW(ParallelChunks(10, batch, [](std::size_t, std::size_t) {}), std::invalid_argument);
  batch.threads = 2;
  batch.chunk = 0;
  EXPECT_THROW(ParallelChunks(10, batch, [](std::size_t, std::size_t) {}), std::invalid_argument);
}

}  // namespace
}  // namespace actpoly::internal
