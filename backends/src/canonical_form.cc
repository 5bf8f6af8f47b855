#include "actpoly/backends/internal/canonical_form.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "actpoly/geometry/internal/span_counter.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly::internal {
namespace {

// Rows of bits: row i is words() consecutive 64-bit words.
class BitRows {
 public:
  BitRows(int rows, int bits) : words_((bits + 63) / 64), data_(static_cast<std::size_t>(rows) * words_, 0) {}
  void Set(int row, int bit) {
    data_[static_cast<std::size_t>(row) * words_ + bit / 64] |= std::uint64_t{1} << (bit % 64);
  }
  bool Test(int row, int bit) const {
    return (data_[static_cast<std::size_t>(row) * words_ + bit / 64] >> (bit % 64)) & 1;
  }
  bool Equal(int a, int b) const { return std::equal(Row(a), Row(a) + words_, Row(b)); }
  int Count(int row) const {
    int count = 0;
    for (int w = 0; w < words_; ++w) count += std::popcount(Row(row)[w]);
    return count;
  }

 private:
  const std::uint64_t* Row(int row) const { return &data_[static_cast<std::size_t>(row) * words_]; }
  int words_;
  std::vector<std::uint64_t> data_;
};

}  // namespace

CanonicalForm Canonicalise(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::MatrixXd& points,
                           const Eigen::MatrixXd& rays, double tol) {
  const int k = static_cast<int>(A.cols());
  const int m = static_cast<int>(A.rows());
  const int n = static_cast<int>(points.cols());
  const int r = static_cast<int>(rays.cols());
  CanonicalForm form;

  // Incidence of rows and generators (points first, then rays): the slack
  // bᵢ − aᵢᵀp of a point, −aᵢᵀr of a ray, is zero up to tolerance.
  const Eigen::MatrixXd point_slack = (-A.lazyProduct(points)).colwise() + b;
  const Eigen::MatrixXd ray_slack = -A.lazyProduct(rays);
  if (n > 0 && m > 0) form.max_violation = std::max(form.max_violation, -point_slack.minCoeff());
  if (r > 0 && m > 0) form.max_violation = std::max(form.max_violation, -ray_slack.minCoeff());
  BitRows on_row(m, n + r);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < m; ++i) {
      if (std::abs(point_slack(i, j)) <= tol) on_row.Set(i, j);
    }
  }
  for (int j = 0; j < r; ++j) {
    for (int i = 0; i < m; ++i) {
      if (std::abs(ray_slack(i, j)) <= kRelativeIncidenceTolerance) on_row.Set(i, n + j);
    }
  }

  // Facets: rows whose generators have homogenised rank exactly k (rank
  // k + 1 would mean tight everywhere); equal incidence means the same facet.
  // Points are centred and scaled to O(1) so that the rank test is relative.
  const Eigen::VectorXd centre = n > 0 ? Eigen::VectorXd(points.rowwise().mean()) : Eigen::VectorXd::Zero(k);
  const double spread = n > 0 ? DataScale(points.colwise() - centre) : 1.0;
  SpanCounter span(k + 1, kRelativeRankTolerance);
  std::vector<double> h(k + 1);
  for (int i = 0; i < m; ++i) {
    if (on_row.Count(i) < k) continue;
    span.Reset();
    for (int j = 0; j < n + r && span.rank() <= k; ++j) {
      if (!on_row.Test(i, j)) continue;
      h[0] = j < n ? 1.0 : 0.0;
      for (int c = 0; c < k; ++c) h[c + 1] = j < n ? (points(c, j) - centre(c)) / spread : rays(c, j - n);
      span.Add(h.data());
    }
    if (span.rank() != k) continue;
    const bool duplicate =
        std::any_of(form.facet_rows.begin(), form.facet_rows.end(), [&](int f) { return on_row.Equal(f, i); });
    if (!duplicate) form.facet_rows.push_back(i);
  }
  const int F = static_cast<int>(form.facet_rows.size());

  // Generators: with ρ the rank of the facet normals (ρ < k when the set has
  // lines), a point is kept when its facets have rank ρ, a ray when they have
  // rank ρ − 1 (extreme) or ρ (a line); equal facet sets mean the same one.
  SpanCounter normals(k, kRelativeRankTolerance);
  for (int f = 0; f < F && normals.rank() < k; ++f) normals.Add(A.row(form.facet_rows[f]));
  const int rho = normals.rank();
  BitRows on_generator(n + r, F);
  std::vector<int> kept;
  for (int j = 0; j < n + r; ++j) {
    normals.Reset();
    for (int f = 0; f < F; ++f) {
      if (!on_row.Test(form.facet_rows[f], j)) continue;
      on_generator.Set(j, f);
      if (normals.rank() < rho) normals.Add(A.row(form.facet_rows[f]));
    }
    const int rank = normals.rank();
    const bool is_point = j < n;
    bool keep = is_point ? rank == rho : (rank == rho - 1 || rank == rho);
    if (keep && !is_point && rank == rho) {
      // A line direction: a duplicate only if it points the same way.
      for (const int other : kept) {
        keep &= other < n || (rays.col(other - n) - rays.col(j - n)).norm() > kRelativeIncidenceTolerance;
      }
    } else if (keep) {
      for (const int other : kept) keep &= (other < n) != is_point || !on_generator.Equal(other, j);
    }
    if (!keep) continue;
    kept.push_back(j);
    (is_point ? form.vertex_columns : form.ray_columns).push_back(is_point ? j : j - n);
  }

  form.incidence.facet_vertices.assign(F, {});
  form.incidence.facet_rays.assign(F, {});
  int vertex = 0;
  int ray = 0;
  for (const int j : kept) {
    const bool is_point = j < n;
    for (int f = 0; f < F; ++f) {
      if (!on_generator.Test(j, f)) continue;
      (is_point ? form.incidence.facet_vertices[f] : form.incidence.facet_rays[f]).push_back(is_point ? vertex : ray);
    }
    ++(is_point ? vertex : ray);
  }
  return form;
}

}  // namespace actpoly::internal
