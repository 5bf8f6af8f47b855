#pragma once

#include <cstddef>
#include <functional>

namespace actpoly::cli {

/** A progress line on stderr once a batch has run for a second ("120 of
 * 400 samples, 850/s, 0.3 s left"), redrawn at most four times a second;
 * only on a terminal unless `forced`, never when `quiet`. `unit` names what
 * is counted. */
std::function<void(std::size_t done, std::size_t total)> ProgressLine(bool quiet, bool forced, const char* unit);

}  // namespace actpoly::cli
