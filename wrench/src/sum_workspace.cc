#include "actpoly/wrench/sum_workspace.h"

#include "minkowski/exact_walk.h"
#include "minkowski/facet_walk.h"

namespace actpoly {

SumWorkspace::SumWorkspace() : walk_(std::make_unique<internal::minkowski::WalkWorkspace>()) {}
SumWorkspace::~SumWorkspace() = default;
SumWorkspace::SumWorkspace(SumWorkspace&&) noexcept = default;
SumWorkspace& SumWorkspace::operator=(SumWorkspace&&) noexcept = default;

internal::minkowski::ExactWorkspace& SumWorkspace::exact() {
  if (!exact_) exact_ = std::make_unique<internal::minkowski::ExactWorkspace>();
  return *exact_;
}

}  // namespace actpoly
