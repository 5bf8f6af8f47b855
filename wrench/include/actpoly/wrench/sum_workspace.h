#pragma once

#include <memory>

namespace actpoly {
namespace internal::minkowski {
class WalkWorkspace;
struct ExactWorkspace;
}  // namespace internal::minkowski

/**
 * The scratch memory of the structured sums (the facet walk's tables, one
 * set per nesting depth, and the exact walk's, made when a sum first needs
 * them). A thread that computes wrench polytope after wrench polytope
 * keeps one and passes it to ComputeFWP / ComputeAWP, so that each sum
 * reuses the memory of the last instead of allocating thousands of facets'
 * and tens of thousands of ridges' worth anew (for HyQ that costs more than
 * the walk). Without one, each call makes its own. Movable, not copyable;
 * used by one thread at a time.
 */
class SumWorkspace {
 public:
  SumWorkspace();
  ~SumWorkspace();
  SumWorkspace(SumWorkspace&&) noexcept;
  SumWorkspace& operator=(SumWorkspace&&) noexcept;

  internal::minkowski::WalkWorkspace& walk() { return *walk_; }
  internal::minkowski::ExactWorkspace& exact();

 private:
  std::unique_ptr<internal::minkowski::WalkWorkspace> walk_;
  std::unique_ptr<internal::minkowski::ExactWorkspace> exact_;
};

}  // namespace actpoly
