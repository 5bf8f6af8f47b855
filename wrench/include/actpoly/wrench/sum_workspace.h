#pragma once

#include <memory>

namespace actpoly {
namespace internal::minkowski {
class WalkWorkspace;
}  // namespace internal::minkowski

/**
 * The scratch memory of the structured sums (the facet walk's tables, one
 * set per nesting depth). A thread that computes wrench polytope after
 * wrench polytope keeps one and passes it to ComputeFWP / ComputeAWP, so
 * that each sum reuses the memory of the last instead of allocating
 * thousands of facets' and tens of thousands of ridges' worth anew (for
 * HyQ that costs more than the walk). Without one, each call makes its own.
 * Movable, not copyable; used by one thread at a time.
 */
class SumWorkspace {
 public:
  SumWorkspace();
  ~SumWorkspace();
  SumWorkspace(SumWorkspace&&) noexcept;
  SumWorkspace& operator=(SumWorkspace&&) noexcept;

  internal::minkowski::WalkWorkspace& walk() { return *walk_; }

 private:
  std::unique_ptr<internal::minkowski::WalkWorkspace> walk_;
};

}  // namespace actpoly
