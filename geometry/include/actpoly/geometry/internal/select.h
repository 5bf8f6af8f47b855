#pragma once

#include <bit>
#include <cstdint>

namespace actpoly::internal {

/** condition ? a : b by bit masks, without a branch. GCC compiles such a
 * ternary on doubles to a branch (it does not evaluate a floating-point
 * operation the source makes conditional: it might trap); where the
 * condition is unpredictable — the winner of a scan — that branch is
 * mispredicted about half the time. */
inline double Select(bool condition, double a, double b) {
  const std::uint64_t mask = std::uint64_t{0} - static_cast<std::uint64_t>(condition);
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(a) & mask) | (std::bit_cast<std::uint64_t>(b) & ~mask));
}

}  // namespace actpoly::internal
