#include "actpoly/wrench/sum_workspace.h"

#include "minkowski/facet_walk.h"

namespace actpoly {

SumWorkspace::SumWorkspace() : walk_(std::make_unique<internal::minkowski::WalkWorkspace>()) {}
SumWorkspace::~SumWorkspace() = default;
SumWorkspace::SumWorkspace(SumWorkspace&&) noexcept = default;
SumWorkspace& SumWorkspace::operator=(SumWorkspace&&) noexcept = default;

}  // namespace actpoly
