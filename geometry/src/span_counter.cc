#include "actpoly/geometry/internal/span_counter.h"

#include <cmath>

namespace actpoly::internal {

SpanCounter::SpanCounter(int dimension, double relative_tol) : dimension_(dimension), tol_(relative_tol) {
  if (dimension <= kInline) {
    basis_ = inline_basis_.data();
    work_ = inline_work_.data();
  } else {
    heap_.resize(static_cast<std::size_t>(dimension) * (dimension + 1));
    basis_ = heap_.data();
    work_ = heap_.data() + static_cast<std::size_t>(dimension) * dimension;
  }
}

bool SpanCounter::AddWork() {
  // The walks of the structured sum add vectors of R³…R⁶ by the hundred
  // thousand: with the length fixed at compile time the loops unroll.
  switch (dimension_) {
    case 3: return AddWorkIn<3>();
    case 4: return AddWorkIn<4>();
    case 5: return AddWorkIn<5>();
    case 6: return AddWorkIn<6>();
    default: return AddWorkIn<0>();
  }
}

template <int kFixed>
bool SpanCounter::AddWorkIn() {
  const int dimension = kFixed > 0 ? kFixed : dimension_;
  auto dot = [dimension](const double* x, const double* y) {
    // Two partial sums, of the even and the odd entries: the pairs then go
    // through the vector unit together.
    double even = 0.0, odd = 0.0;
    int k = 0;
    for (; k + 1 < dimension; k += 2) {
      even += x[k] * y[k];
      odd += x[k + 1] * y[k + 1];
    }
    if (k < dimension) even += x[k] * y[k];
    return even + odd;
  };
  auto orthogonalise = [&] {
    for (int q = 0; q < rank_; ++q) {
      const double* e = basis_ + static_cast<std::size_t>(q) * dimension;
      const double projection = dot(e, work_);
      for (int k = 0; k < dimension; ++k) work_[k] -= projection * e[k];
    }
  };
  const double length = std::sqrt(dot(work_, work_));
  if (!(length > 0.0)) return false;
  orthogonalise();
  double residual = std::sqrt(dot(work_, work_));
  if (residual <= tol_ * length) return false;
  if (residual < 0.5 * length) {
    // Much of v was cancelled: orthogonalise once more ("twice is enough")
    // so that the new basis vector is orthogonal to working precision.
    orthogonalise();
    residual = std::sqrt(dot(work_, work_));
  }
  double* e = basis_ + static_cast<std::size_t>(rank_) * dimension;
  for (int k = 0; k < dimension; ++k) e[k] = work_[k] / residual;
  ++rank_;
  return true;
}

void SpanCounter::CompleteBasis() {
  // Each unit vector in turn; one at least keeps a part of length ≥ 1/√d
  // orthogonal to any proper subspace, so the loop fills the space.
  for (int j = 0; j < dimension_ && rank_ < dimension_; ++j) {
    for (int k = 0; k < dimension_; ++k) work_[k] = k == j ? 1.0 : 0.0;
    const double saved = tol_;
    tol_ = std::max(tol_, 0.5 / std::sqrt(static_cast<double>(dimension_)));
    AddWork();
    tol_ = saved;
  }
  for (int j = 0; j < dimension_ && rank_ < dimension_; ++j) {
    for (int k = 0; k < dimension_; ++k) work_[k] = k == j ? 1.0 : 0.0;
    AddWork();
  }
}

}  // namespace actpoly::internal
