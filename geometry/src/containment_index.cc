#include "actpoly/geometry/containment_index.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "actpoly/geometry/internal/validation.h"

namespace actpoly {
namespace {

constexpr int kKMeansPasses = 10;

// Unit cluster centres of the unit rows of A by k-means on directions:
// farthest-point seeding from row 0, then assign-to-the-nearest (largest
// dot product) and re-centre passes. Returns each row's cluster.
std::vector<int> ClusterRows(const Eigen::MatrixXd& A, int clusters) {
  const Eigen::Index m = A.rows();
  Eigen::MatrixXd centres(clusters, A.cols());
  Eigen::VectorXd nearest = Eigen::VectorXd::Constant(m, -2.0);  // best dot product so far
  Eigen::Index next = 0;
  for (int k = 0; k < clusters; ++k) {
    centres.row(k) = A.row(next);
    nearest = nearest.cwiseMax(A * centres.row(k).transpose());
    nearest.minCoeff(&next);
  }
  std::vector<int> label(static_cast<std::size_t>(m), 0);
  for (int pass = 0; pass < kKMeansPasses; ++pass) {
    const Eigen::MatrixXd similarity = A * centres.transpose();
    for (Eigen::Index i = 0; i < m; ++i) similarity.row(i).maxCoeff(&label[i]);
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(clusters, A.cols());
    for (Eigen::Index i = 0; i < m; ++i) sums.row(label[i]) += A.row(i);
    for (int k = 0; k < clusters; ++k) {
      const double norm = sums.row(k).norm();
      if (norm > 0.0) centres.row(k) = sums.row(k) / norm;  // an empty cluster keeps its centre
    }
  }
  return label;
}

}  // namespace

ContainmentIndex::ContainmentIndex(const HPolytope& P, const Eigen::Ref<const Eigen::VectorXd>& reference,
                                   int clusters)
    : C_(P.C()), d_(P.d()), reference_(reference) {
  internal::CheckSize("reference", reference.rows(), reference.cols(), P.ambient_dimension(), 1);
  internal::CheckFinite("reference", reference);
  if (clusters < 0) throw std::invalid_argument("clusters = " + std::to_string(clusters) + " must be ≥ 0");
  const Eigen::Index m = P.num_inequalities();
  const int dimension = P.ambient_dimension();
  if (clusters == 0) clusters = static_cast<int>(std::ceil(2.0 * std::sqrt(static_cast<double>(m))));
  clusters = static_cast<int>(std::min<Eigen::Index>(clusters, m));
  scale_ = std::max(1.0, reference.size() > 0 ? reference.cwiseAbs().maxCoeff() : 0.0);
  if (m > 0) scale_ = std::max(scale_, P.b().cwiseAbs().maxCoeff());

  const std::vector<int> label = clusters > 0 ? ClusterRows(P.A(), clusters) : std::vector<int>{};
  std::vector<int> count(static_cast<std::size_t>(clusters), 0);
  for (const int k : label) ++count[k];
  // Non-empty clusters, their rows contiguous.
  std::vector<int> new_index(static_cast<std::size_t>(clusters), -1);
  first_row_.push_back(0);
  for (int k = 0; k < clusters; ++k) {
    if (count[k] == 0) continue;
    new_index[k] = static_cast<int>(first_row_.size()) - 1;
    first_row_.push_back(first_row_.back() + count[k]);
  }
  const int kept = static_cast<int>(first_row_.size()) - 1;
  A_.resize(m, dimension);
  b_.resize(m);
  std::vector<int> fill(first_row_.begin(), first_row_.end() - 1);
  for (Eigen::Index i = 0; i < m; ++i) {
    const int row = fill[new_index[label[i]]]++;
    A_.row(row) = P.A().row(i);
    b_[row] = P.b()[i];
  }
  centres_.resize(kept, dimension);
  radius_.resize(kept);
  offset_.resize(kept);
  for (int k = 0; k < kept; ++k) {
    const auto rows = A_.middleRows(first_row_[k], first_row_[k + 1] - first_row_[k]);
    const Eigen::RowVectorXd mean = rows.colwise().sum();
    centres_.row(k) = mean / mean.norm();
    radius_[k] = (rows.rowwise() - centres_.row(k)).rowwise().norm().maxCoeff();
    offset_[k] = (rows * reference_ - b_.segment(first_row_[k], rows.rows())).maxCoeff();
  }
}

bool ContainmentIndex::Contains(const Eigen::Ref<const Eigen::VectorXd>& x, double tol) const {
  internal::CheckSize("x", x.rows(), x.cols(), ambient_dimension(), 1);
  internal::CheckFinite("x", x);
  internal::CheckTolerance("tol", tol);
  return ContainsChecked(x, tol);
}

bool ContainmentIndex::ContainsChecked(const Eigen::Ref<const Eigen::VectorXd>& x, double tol) const {
  if (C_.rows() > 0 && (C_ * x - d_).cwiseAbs().maxCoeff() > tol) return false;
  // Per-thread scratch: queries allocate nothing once warm.
  thread_local Eigen::VectorXd dx, bound;
  dx = x - reference_;
  const double distance = dx.norm();
  // The bounds are computed in floating point: a cluster is skipped only
  // when its bound clears tol by more than their rounding.
  const double guard = 1e-12 * (distance + scale_);
  const int clusters = num_clusters();
  bound.resize(clusters);
  bound.noalias() = centres_ * dx;
  bound += radius_ * distance + offset_;
  auto violated = [&](int k) {
    for (int row = first_row_[k]; row < first_row_[k + 1]; ++row) {
      if (A_.row(row).dot(x) - b_[row] > tol) return true;
    }
    return false;
  };
  if (clusters == 0) return true;
  int worst = 0;
  if (bound.maxCoeff(&worst) <= tol - guard) return true;
  if (violated(worst)) return false;
  for (int k = 0; k < clusters; ++k) {
    if (k != worst && bound[k] > tol - guard && violated(k)) return false;
  }
  return true;
}

std::vector<bool> ContainmentIndex::ContainsBatch(const Eigen::Ref<const Eigen::MatrixXd>& X, double tol) const {
  internal::CheckSize("X", X.rows(), X.cols(), ambient_dimension(), -1);
  internal::CheckFinite("X", X);
  internal::CheckTolerance("tol", tol);
  std::vector<bool> inside(static_cast<std::size_t>(X.cols()));
  for (Eigen::Index j = 0; j < X.cols(); ++j) inside[j] = ContainsChecked(X.col(j), tol);
  return inside;
}

}  // namespace actpoly
