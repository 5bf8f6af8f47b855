#include "progress.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>

namespace actpoly::cli {

std::function<void(std::size_t done, std::size_t total)> ProgressLine(bool quiet, bool forced, const char* unit) {
  if (quiet || (!forced && !isatty(STDERR_FILENO))) return nullptr;
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  auto shown = std::make_shared<Clock::time_point>(start);
  return [start, shown, unit](std::size_t done, std::size_t total) {
    const Clock::time_point now = Clock::now();
    const double seconds = std::chrono::duration<double>(now - start).count();
    if (seconds < 1.0) return;
    if (done < total && now - *shown < std::chrono::milliseconds(250)) return;
    *shown = now;
    const double rate = static_cast<double>(done) / seconds;
    const double left = rate > 0.0 ? static_cast<double>(total - done) / rate : 0.0;
    std::fprintf(stderr, "\ractpoly: %zu of %zu %s, %.0f/s, %.1f s left  %s", done, total, unit, rate, left,
                 done == total ? "\n" : "");
  };
}

}  // namespace actpoly::cli
