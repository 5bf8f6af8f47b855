#pragma once

/** @file
 * ACTPOLY_DEMAND(cond): an always-on internal invariant check. A failure is a
 * bug in actpoly, never a user error, and throws std::logic_error naming the
 * condition and its source location. Contract violations by callers throw
 * std::invalid_argument from the public functions instead.
 */

namespace actpoly::internal {
[[noreturn]] void DemandFailed(const char* condition, const char* file, int line);
}  // namespace actpoly::internal

#define ACTPOLY_DEMAND(condition)                                        \
  do {                                                                   \
    if (!(condition)) {                                                  \
      ::actpoly::internal::DemandFailed(#condition, __FILE__, __LINE__); \
    }                                                                    \
  } while (false)
