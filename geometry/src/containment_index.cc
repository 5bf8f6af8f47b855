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

// out[g] = M.row(first + g) · x for g < count, M column-major: one pass per
// column over contiguous entries, which the compiler vectorises; Eigen's
// general product costs more than the arithmetic at these sizes.
void RowProducts(const Eigen::MatrixXd& M, Eigen::Index first, Eigen::Index count, const double* x, double* out) {
  const double* column = M.data() + first;
  const double x0 = M.cols() > 0 ? x[0] : 0.0;
  for (Eigen::Index g = 0; g < count; ++g) out[g] = M.cols() > 0 ? column[g] * x0 : 0.0;
  for (Eigen::Index c = 1; c < M.cols(); ++c) {
    column += M.rows();
    const double xc = x[c];
    for (Eigen::Index g = 0; g < count; ++g) out[g] += column[g] * xc;
  }
}

}  // namespace

ContainmentIndex::ContainmentIndex(const HPolytope& P, const Eigen::Ref<const Eigen::VectorXd>& reference,
                                   int clusters)
    : C_(P.C()), d_(P.d()), reference_(reference) {
  internal::CheckSize("reference", reference.rows(), reference.cols(), P.ambient_dimension(), 1);
  internal::CheckFinite("reference", reference);
  if (clusters < 0) throw std::invalid_argument("clusters = " + std::to_string(clusters) + " must be ≥ 0");
  const Eigen::Index m = P.num_inequalities();
  if (clusters == 0) clusters = static_cast<int>(std::ceil(2.0 * std::sqrt(static_cast<double>(m))));
  clusters = static_cast<int>(std::min<Eigen::Index>(clusters, m));
  scale_ = std::max(1.0, reference.size() > 0 ? reference.cwiseAbs().maxCoeff() : 0.0);
  if (m > 0) scale_ = std::max(scale_, P.b().cwiseAbs().maxCoeff());

  // Rows in their final order: cluster by cluster, and within a cluster
  // sub-cluster by sub-cluster; empty groups are dropped.
  std::vector<int> order;
  clusters_.first.push_back(0);
  subclusters_.first.push_back(0);
  const std::vector<int> label = clusters > 0 ? ClusterRows(P.A(), clusters) : std::vector<int>{};
  for (int k = 0; k < clusters; ++k) {
    std::vector<int> members;
    for (Eigen::Index i = 0; i < m; ++i) {
      if (label[i] == k) members.push_back(static_cast<int>(i));
    }
    if (members.empty()) continue;
    const Eigen::MatrixXd rows = P.A()(members, Eigen::all);
    const int parts = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(members.size()))));
    const std::vector<int> sublabel = ClusterRows(rows, parts);
    for (int s = 0; s < parts; ++s) {
      const std::size_t before = order.size();
      for (std::size_t j = 0; j < members.size(); ++j) {
        if (sublabel[j] == s) order.push_back(members[j]);
      }
      if (order.size() > before) subclusters_.first.push_back(static_cast<int>(order.size()));
    }
    clusters_.first.push_back(static_cast<int>(subclusters_.first.size()) - 1);
  }
  A_ = P.A()(order, Eigen::all);
  b_ = P.b()(order);
  // A group's bound terms from the rows it covers.
  auto describe = [&](Groups& groups, int group, int first_row, int end_row) {
    const auto rows = A_.middleRows(first_row, end_row - first_row);
    const Eigen::RowVectorXd mean = rows.colwise().sum();
    const double norm = mean.norm();
    groups.centres.row(group) = norm > 0.0 ? Eigen::RowVectorXd(mean / norm) : Eigen::RowVectorXd::Zero(mean.size());
    groups.radius[group] = (rows.rowwise() - groups.centres.row(group)).rowwise().norm().maxCoeff();
    groups.offset[group] = (rows * reference_ - b_.segment(first_row, rows.rows())).maxCoeff();
  };
  const int dimension = P.ambient_dimension();
  for (Groups* groups : {&clusters_, &subclusters_}) {
    const int count = static_cast<int>(groups->first.size()) - 1;
    groups->centres.resize(count, dimension);
    groups->radius.resize(count);
    groups->offset.resize(count);
  }
  for (int s = 0; s + 1 < static_cast<int>(subclusters_.first.size()); ++s) {
    describe(subclusters_, s, subclusters_.first[s], subclusters_.first[s + 1]);
  }
  for (int k = 0; k + 1 < static_cast<int>(clusters_.first.size()); ++k) {
    describe(clusters_, k, subclusters_.first[clusters_.first[k]], subclusters_.first[clusters_.first[k + 1]]);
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
  const int clusters = num_clusters();
  if (clusters == 0) return true;
  // Per-thread scratch: queries allocate nothing once warm.
  thread_local Eigen::VectorXd dx, bound, values, slack;
  dx = x - reference_;
  const double distance = dx.norm();
  // The bounds are computed in floating point: a group is skipped only when
  // its bound clears tol by more than their rounding.
  const double clear = tol - 1e-12 * (distance + scale_);
  // Scratch as long as the largest group, used through its head: resizing
  // would reallocate.
  if (bound.size() < clusters) bound.resize(clusters);
  if (values.size() < subclusters_.centres.rows()) values.resize(subclusters_.centres.rows());
  if (slack.size() < A_.rows()) slack.resize(A_.rows());
  RowProducts(clusters_.centres, 0, clusters, dx.data(), bound.data());
  for (int k = 0; k < clusters; ++k) bound[k] += clusters_.radius[k] * distance + clusters_.offset[k];
  auto violated = [&](int k) {
    const int first = clusters_.first[k], count = clusters_.first[k + 1] - first;
    RowProducts(subclusters_.centres, first, count, dx.data(), values.data());
    for (int s = 0; s < count; ++s) {
      if (values[s] + subclusters_.radius[first + s] * distance + subclusters_.offset[first + s] <= clear) continue;
      const int row = subclusters_.first[first + s], rows = subclusters_.first[first + s + 1] - row;
      RowProducts(A_, row, rows, x.data(), slack.data());
      for (int r = 0; r < rows; ++r) {
        if (slack[r] - b_[row + r] > tol) return true;
      }
    }
    return false;
  };
  int worst = 0;
  if (bound.head(clusters).maxCoeff(&worst) <= clear) return true;
  if (violated(worst)) return false;
  for (int k = 0; k < clusters; ++k) {
    if (k != worst && bound[k] > clear && violated(k)) return false;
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
