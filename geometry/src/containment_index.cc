#include "actpoly/geometry/containment_index.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "actpoly/geometry/internal/clones.h"
#include "actpoly/geometry/internal/validation.h"

namespace actpoly {
namespace {

constexpr int kKMeansPasses = 10;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kFloatRange = 1e30;  // ‖y‖ up to which the group bounds are evaluated in float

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

// 32 bytes of Scalar: GCC and Clang lower arithmetic on this type to the
// widest registers the function it is inlined into is compiled for (two SSE2
// registers, or one AVX register).
template <typename Scalar>
struct Simd {
  typedef Scalar Lanes __attribute__((vector_size(32)));
  using Mask = decltype(Lanes{} > Lanes{});  // a comparison's lanes: −1 or 0
  static constexpr int kLanes = 32 / sizeof(Scalar);
};

// sums[b] = the products of the kLanes rows at block + b·kLanes of a
// column-major matrix (columns `stride` apart) with v, summed column by column,
// so every clone rounds alike; one pass per column reads contiguous entries.
template <int kBlocks, typename Scalar>
[[gnu::always_inline]] inline void BlockSums(const Scalar* block, Eigen::Index stride, Eigen::Index columns,
                                             const Scalar* v, typename Simd<Scalar>::Lanes (&sums)[kBlocks]) {
  using Lanes = typename Simd<Scalar>::Lanes;
  for (Lanes& sum : sums) sum = Lanes{};
#pragma GCC unroll 8
  for (Eigen::Index c = 0; c < columns; ++c) {
    for (int b = 0; b < kBlocks; ++b) {
      Lanes column;
      std::memcpy(&column, block + c * stride + b * Simd<Scalar>::kLanes, sizeof column);
      sums[b] += column * v[c];
    }
  }
}

// Appends the lanes of sum above limit: g + lane to found, the sum to values.
template <typename Scalar>
[[gnu::always_inline]] inline void Collect(const typename Simd<Scalar>::Lanes& sum,
                                           const typename Simd<Scalar>::Lanes& limit, int g, int* found, Scalar* values,
                                           int& n) {
  const typename Simd<Scalar>::Mask above = sum > limit;
  std::uint64_t words[4];
  static_assert(sizeof words == sizeof above);
  std::memcpy(words, &above, sizeof words);
  if ((words[0] | words[1] | words[2] | words[3]) == 0) return;
  for (int i = 0; i < Simd<Scalar>::kLanes; ++i) {
    found[n] = g + i;
    values[n] = sum[i];
    n += above[i] != 0;
  }
}

// The rows g < count (a multiple of the lane count) of M, column-major, whose
// product M.row(first + g) · v exceeds threshold, in order: g to found and the
// product to values; returns how many. Two blocks of rows share a pass.
template <typename Scalar>
[[gnu::always_inline]] inline int ExceedingLanes(const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& M,
                                                 Eigen::Index first, int count, const Scalar* v, Scalar threshold,
                                                 int* found, Scalar* values) {
  using Lanes = typename Simd<Scalar>::Lanes;
  constexpr int kLanes = Simd<Scalar>::kLanes;
  const Lanes limit = Lanes{} + threshold;
  int n = 0, g = 0;
  for (; g + 2 * kLanes <= count; g += 2 * kLanes) {
    Lanes sums[2];
    BlockSums(M.data() + first + g, M.rows(), M.cols(), v, sums);
    Collect(sums[0], limit, g, found, values, n);
    Collect(sums[1], limit, g + kLanes, found, values, n);
  }
  if (g < count) {
    Lanes sums[1];
    BlockSums(M.data() + first + g, M.rows(), M.cols(), v, sums);
    Collect(sums[0], limit, g, found, values, n);
  }
  return n;
}

// out = Mv for M with a multiple of the lane count of rows, summed as
// ExceedingLanes sums.
ACTPOLY_CLONES void Product(const Eigen::MatrixXd& M, const double* v, double* out) {
  using Lanes = Simd<double>::Lanes;
  for (Eigen::Index g = 0; g < M.rows(); g += Simd<double>::kLanes) {
    Lanes sums[1];
    BlockSums(M.data() + g, M.rows(), M.cols(), v, sums);
    std::memcpy(out + g, &sums[0], sizeof sums[0]);
  }
}

// ExceedingLanes in double (the rows) and in float (the group bounds).
ACTPOLY_CLONES int Exceeding(const Eigen::MatrixXd& M, Eigen::Index first, int count, const double* v, double threshold,
                             int* found, double* values) {
  return ExceedingLanes(M, first, count, v, threshold, found, values);
}

ACTPOLY_CLONES int Exceeding(const Eigen::MatrixXf& M, Eigen::Index first, int count, const float* v, float threshold,
                             int* found, float* values) {
  return ExceedingLanes(M, first, count, v, threshold, found, values);
}

constexpr int kRowLanes = Simd<double>::kLanes, kGroupLanes = Simd<float>::kLanes;

// value in float, rounded up (RoundedUp) or down (RoundedDown); beyond float's
// range, ±∞ on the side that keeps the rounding's direction, the largest float
// on the other.
float RoundedUp(double value) {
  constexpr double kLargest = std::numeric_limits<float>::max();
  if (value > kLargest) return std::numeric_limits<float>::infinity();
  const float rounded = static_cast<float>(std::max(value, -kLargest));
  return rounded >= value ? rounded : std::nextafter(rounded, std::numeric_limits<float>::infinity());
}

float RoundedDown(double value) { return -RoundedUp(-value); }

int Padded(std::size_t count, int lanes) { return static_cast<int>((count + lanes - 1) / lanes * lanes); }

}  // namespace

ContainmentIndex::ContainmentIndex(const HPolytope& P, const Eigen::Ref<const Eigen::VectorXd>& reference, int clusters)
    : C_(P.C()), d_(P.d()), reference_(reference) {
  internal::CheckSize("reference", reference.rows(), reference.cols(), P.ambient_dimension(), 1);
  internal::CheckFinite("reference", reference);
  if (clusters < 0) throw std::invalid_argument("clusters = " + std::to_string(clusters) + " must be ≥ 0");
  const Eigen::Index m = P.num_inequalities();
  if (clusters == 0) clusters = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(m))));
  clusters = static_cast<int>(std::min<Eigen::Index>(clusters, m));
  const int dimension = P.ambient_dimension();

  // Whitening y = T(x − c). With c strictly inside, x ∈ P iff pⱼᵀ(x − c) ≤ 1
  // for the polar points pⱼ = aⱼ/(bⱼ − aⱼᵀc); T = Lᵀ for the Cholesky factor
  // of their second moment M = LLᵀ gives polar points L⁻¹pⱼ of unit second
  // moment, so P is about as wide in y in every direction and one bound
  // radius fits every cluster. Otherwise T = I.
  const Eigen::VectorXd room = P.b() - P.A() * reference_;
  Eigen::MatrixXd lower = Eigen::MatrixXd::Identity(dimension, dimension);
  if (m > dimension && room.minCoeff() > 0.0) {
    const Eigen::MatrixXd polar = room.cwiseInverse().asDiagonal() * P.A();
    const Eigen::LLT<Eigen::MatrixXd> moment(polar.transpose() * polar / static_cast<double>(m));
    if (moment.info() == Eigen::Success) lower = moment.matrixL();
  }
  // (T, −Tc), padded with zero rows to a multiple of kRowLanes.
  whiten_ = Eigen::MatrixXd::Zero(Padded(dimension, kRowLanes), dimension + 1);
  whiten_.topLeftCorner(dimension, dimension) = lower.transpose();
  whiten_.topRightCorner(dimension, 1) = -lower.transpose() * reference_;
  whiten_scale_ = lower.cwiseAbs().maxCoeff();
  // The rows in y: aⱼᵀx − bⱼ = nⱼ(ûⱼᵀy + βⱼ) with ûⱼ = L⁻¹aⱼ/nⱼ, nⱼ = ‖L⁻¹aⱼ‖
  // (> 0: an H-rep has no zero rows) and βⱼ = −(bⱼ − aⱼᵀc)/nⱼ.
  // (Eigen's triangular solve reads a null pointer for no right-hand side.)
  Eigen::MatrixXd units =
      m > 0 ? Eigen::MatrixXd(lower.triangularView<Eigen::Lower>().solve(P.A().transpose()).transpose())
            : Eigen::MatrixXd(0, dimension);
  const Eigen::VectorXd lengths = units.rowwise().norm();
  units = lengths.cwiseInverse().asDiagonal() * units;
  const Eigen::VectorXd offsets = -room.cwiseQuotient(lengths);
  widest_ = m > 0 ? lengths.maxCoeff() : 1.0;
  inner_radius_ = m > 0 ? (-offsets).minCoeff() : kInfinity;
  scale_ = std::max({1.0, m > 0 ? offsets.cwiseAbs().maxCoeff() : 0.0,
                     whiten_scale_ * (dimension > 0 ? reference_.cwiseAbs().maxCoeff() : 0.0)});

  // Rows in their final order, cluster by cluster and within a cluster
  // sub-cluster by sub-cluster; empty groups are dropped. Every group's
  // members are padded to a multiple of its lane count (kRowLanes for rows,
  // kGroupLanes for groups) with members that never bind
  // (−1 in `order`): a zero row with bound −∞.
  std::vector<int> order;
  clusters_.first.push_back(0);
  subclusters_.first.push_back(0);
  const std::vector<int> label = clusters > 0 ? ClusterRows(units, clusters) : std::vector<int>{};
  for (int k = 0; k < clusters; ++k) {
    std::vector<int> members;
    for (Eigen::Index i = 0; i < m; ++i) {
      if (label[i] == k) members.push_back(static_cast<int>(i));
    }
    if (members.empty()) continue;
    const int parts = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(members.size()))));
    const std::vector<int> sublabel = ClusterRows(units(members, Eigen::all), parts);
    auto subclusters = [&] { return static_cast<int>(subclusters_.first.size()) - 1; };
    const int first = subclusters();
    for (int s = 0; s < parts; ++s) {
      const std::size_t before = order.size();
      for (std::size_t j = 0; j < members.size(); ++j) {
        if (sublabel[j] == s) order.push_back(members[j]);
      }
      if (order.size() == before) continue;
      order.resize(before + Padded(order.size() - before, kRowLanes), -1);
      subclusters_.first.push_back(static_cast<int>(order.size()));
    }
    const int end = first + Padded(static_cast<std::size_t>(subclusters() - first), kGroupLanes);
    while (subclusters() < end) subclusters_.first.push_back(static_cast<int>(order.size()));  // empty: padding
    clusters_.first.push_back(end);
  }
  num_clusters_ = static_cast<int>(clusters_.first.size()) - 1;
  for (int k = num_clusters_; k < Padded(num_clusters_, kGroupLanes); ++k) {
    clusters_.first.push_back(clusters_.first.back());
  }

  rows_.resize(static_cast<Eigen::Index>(order.size()), dimension + 1);
  for (std::size_t r = 0; r < order.size(); ++r) {
    if (order[r] < 0) {
      rows_.row(r).setZero();
      rows_(r, dimension) = -kInfinity;
    } else {
      rows_.row(r) << P.A().row(order[r]), -P.b()[order[r]];
    }
  }
  // A group's bound terms (ā_Gᵀ, ε_G, β_G) from the rows it covers, in
  // float: ε_G and β_G rounded up, ε_G also by the rounding of ā_G, so that
  // the float bound is above the double one at every y; (0, 0, −∞) for
  // padding.
  auto describe = [&](Groups& groups, int group, int first_row, int end_row) {
    std::vector<int> rows;
    for (int r = first_row; r < end_row; ++r) {
      if (order[r] >= 0) rows.push_back(order[r]);
    }
    auto terms = groups.bounds.row(group);
    terms.setZero();
    if (rows.empty()) {
      terms[dimension + 1] = -std::numeric_limits<float>::infinity();
      return;
    }
    const Eigen::MatrixXd normals = units(rows, Eigen::all);
    const Eigen::RowVectorXd mean = normals.colwise().sum();
    const Eigen::RowVectorXd centre =
        mean.norm() > 0.0 ? Eigen::RowVectorXd(mean / mean.norm()) : Eigen::RowVectorXd::Zero(dimension);
    terms.head(dimension) = centre.cast<float>();
    const double radius = (normals.rowwise() - centre).rowwise().norm().maxCoeff() +
                          (terms.head(dimension).cast<double>() - centre).norm();
    terms[dimension] = RoundedUp(radius);
    terms[dimension + 1] = RoundedUp(offsets(rows).maxCoeff());
  };
  for (Groups* groups : {&clusters_, &subclusters_}) {
    const int count = static_cast<int>(groups->first.size()) - 1;
    groups->bounds.resize(count, dimension + 2);
  }
  for (int s = 0; s < static_cast<int>(subclusters_.first.size()) - 1; ++s) {
    describe(subclusters_, s, subclusters_.first[s], subclusters_.first[s + 1]);
  }
  for (int k = 0; k < static_cast<int>(clusters_.first.size()) - 1; ++k) {
    describe(clusters_, k, subclusters_.first[clusters_.first[k]], subclusters_.first[clusters_.first[k + 1]]);
  }
}

bool ContainmentIndex::Contains(const Eigen::Ref<const Eigen::VectorXd>& x, double tol) const {
  internal::CheckSize("x", x.rows(), x.cols(), ambient_dimension(), 1);
  internal::CheckFinite("x", x);
  internal::CheckTolerance("tol", tol);
  ContainmentWorkspace workspace;
  return ContainsChecked(x, tol, workspace);
}

bool ContainmentIndex::Contains(const Eigen::Ref<const Eigen::VectorXd>& x, double tol,
                                ContainmentWorkspace& workspace) const {
  internal::CheckSize("x", x.rows(), x.cols(), ambient_dimension(), 1);
  internal::CheckFinite("x", x);
  internal::CheckTolerance("tol", tol);
  return ContainsChecked(x, tol, workspace);
}

bool ContainmentIndex::ContainsChecked(const Eigen::Ref<const Eigen::VectorXd>& x, double tol,
                                       ContainmentWorkspace& workspace) const {
  if (C_.rows() > 0 && (C_ * x - d_).cwiseAbs().maxCoeff() > tol) return false;
  if (num_clusters_ == 0) return true;
  // The caller's scratch, grown only. A level's groups that do not clear go
  // to found (their indices) and bounds (their values), after those of the
  // level above.
  Eigen::VectorXd &point = workspace.point, &y = workspace.y, &slack = workspace.slack;
  Eigen::VectorXf &query = workspace.query, &bounds = workspace.bounds;
  std::vector<int>& found = workspace.found;
  const int n = ambient_dimension();
  const Eigen::Index clusters = clusters_.bounds.rows(), groups = clusters + subclusters_.bounds.rows();
  if (bounds.size() < groups) bounds.resize(groups);
  if (static_cast<Eigen::Index>(found.size()) < groups + rows_.rows()) found.resize(groups + rows_.rows());
  if (slack.size() < rows_.rows()) slack.resize(rows_.rows());
  point.resize(n + 1);
  point << x, 1.0;
  // y = (T, −Tc)(x, 1), then (y, ‖y‖, 1) in float.
  y.resize(whiten_.rows());
  Product(whiten_, point.data(), y.data());
  const double distance = y.head(n).norm();
  // Far from c (or with y beyond float's range), the rows alone.
  if (!(distance <= kFloatRange)) {
    return Exceeding(rows_, 0, static_cast<int>(rows_.rows()), point.data(), tol, found.data(), slack.data()) == 0;
  }
  // Inside the ball ‖y‖ < ρ = min −β_j every row is negative: û_jᵀy + β_j ≤
  // ‖y‖ − ρ (with y's rounding).
  const double whitening_rounding = 1e-10 * (distance + scale_ + x.cwiseAbs().maxCoeff() * whiten_scale_);
  if (distance + whitening_rounding < inner_radius_) return true;
  query.resize(n + 2);
  query << y.head(n).cast<float>(), static_cast<float>(distance), 1.0f;
  // A group is skipped when its float bound is below tol/max nⱼ by more than
  // the rounding of y and the rows' whitening (double), and of the bound in
  // float: its n + 2 terms are at most 4‖y‖ + max |β_G| in all, each rounded
  // once in y's conversion and n + 2 times in the sum; this is four times that.
  const double float_rounding = 2.0 * (n + 5) * std::numeric_limits<float>::epsilon() * (4.0 * distance + scale_);
  const float clear = RoundedDown(tol / widest_ - whitening_rounding - float_rounding);
  int* pending = found.data();
  const int count =
      Exceeding(clusters_.bounds, 0, static_cast<int>(clusters), query.data(), clear, pending, bounds.data());
  if (count == 0) return true;
  // The largest bound first: a point outside usually stops at once.
  int worst = 0;
  for (int i = 1; i < count; ++i) {
    if (bounds[i] > bounds[worst]) worst = i;
  }
  std::swap(pending[0], pending[worst]);
  int* open = pending + count;
  for (int i = 0; i < count; ++i) {
    const int first = clusters_.first[pending[i]], size = clusters_.first[pending[i] + 1] - first;
    const int opened = Exceeding(subclusters_.bounds, first, size, query.data(), clear, open, bounds.data() + count);
    for (int o = 0; o < opened; ++o) {
      const int row = subclusters_.first[first + open[o]], rows = subclusters_.first[first + open[o] + 1] - row;
      if (Exceeding(rows_, row, rows, point.data(), tol, open + opened, slack.data()) > 0) return false;
    }
  }
  return true;
}

std::vector<bool> ContainmentIndex::ContainsBatch(const Eigen::Ref<const Eigen::MatrixXd>& X, double tol) const {
  internal::CheckSize("X", X.rows(), X.cols(), ambient_dimension(), -1);
  internal::CheckFinite("X", X);
  internal::CheckTolerance("tol", tol);
  std::vector<bool> inside(static_cast<std::size_t>(X.cols()));
  ContainmentWorkspace workspace;
  for (Eigen::Index j = 0; j < X.cols(); ++j) inside[j] = ContainsChecked(X.col(j), tol, workspace);
  return inside;
}

}  // namespace actpoly
