#include "actpoly/backends/internal/canonical_form.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "actpoly/geometry/tolerances.h"

namespace actpoly::internal {

bool SpanCounter::Add(const double* v) {
  if (rank_ == dimension_) return false;
  work_.assign(v, v + dimension_);
  double length = 0.0;
  for (const double x : work_) length += x * x;
  length = std::sqrt(length);
  if (!(length > 0.0)) return false;
  for (int q = 0; q < rank_; ++q) {
    const double* e = &basis_[static_cast<std::size_t>(q) * dimension_];
    double dot = 0.0;
    for (int k = 0; k < dimension_; ++k) dot += e[k] * work_[k];
    for (int k = 0; k < dimension_; ++k) work_[k] -= dot * e[k];
  }
  double residual = 0.0;
  for (const double x : work_) residual += x * x;
  residual = std::sqrt(residual);
  if (residual <= tol_ * length) return false;
  double* e = &basis_[static_cast<std::size_t>(rank_) * dimension_];
  for (int k = 0; k < dimension_; ++k) e[k] = work_[k] / residual;
  ++rank_;
  return true;
}

CanonicalForm Canonicalise(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::MatrixXd& points,
                           const Eigen::MatrixXd& rays, double tol) {
  const int k = static_cast<int>(A.cols());
  const int m = static_cast<int>(A.rows());
  const int n = static_cast<int>(points.cols());
  const int r = static_cast<int>(rays.cols());
  CanonicalForm form;

  // Slacks: bᵢ − aᵢᵀp for points, −aᵢᵀr for rays; zero means incident.
  const Eigen::MatrixXd point_slack = (-A * points).colwise() + b;
  const Eigen::MatrixXd ray_slack = -A * rays;
  if (n > 0 && m > 0) form.max_violation = std::max(form.max_violation, -point_slack.minCoeff());
  if (r > 0 && m > 0) form.max_violation = std::max(form.max_violation, -ray_slack.minCoeff());
  const double ray_tol = kRelativeIncidenceTolerance;

  // Facets: rows whose incident generators have homogenised rank k. The
  // points are measured from their centroid and scaled to O(1) so that the
  // rank tolerance is relative.
  const Eigen::VectorXd centre = n > 0 ? Eigen::VectorXd(points.rowwise().mean()) : Eigen::VectorXd::Zero(k);
  const double spread = n > 0 ? DataScale(points.colwise() - centre) : 1.0;
  SpanCounter span(k + 1, kRelativeRankTolerance);
  std::vector<double> h(k + 1);
  std::map<std::pair<std::vector<int>, std::vector<int>>, int> seen_facets;
  for (int i = 0; i < m; ++i) {
    std::vector<int> on_points;
    std::vector<int> on_rays;
    for (int j = 0; j < n; ++j) {
      if (std::abs(point_slack(i, j)) <= tol) on_points.push_back(j);
    }
    for (int j = 0; j < r; ++j) {
      if (std::abs(ray_slack(i, j)) <= ray_tol) on_rays.push_back(j);
    }
    if (static_cast<int>(on_points.size() + on_rays.size()) < k) continue;
    span.Reset();
    for (const int j : on_points) {
      h[0] = 1.0;
      for (int c = 0; c < k; ++c) h[c + 1] = (points(c, j) - centre(c)) / spread;
      span.Add(h.data());
    }
    for (const int j : on_rays) {
      h[0] = 0.0;
      for (int c = 0; c < k; ++c) h[c + 1] = rays(c, j);
      span.Add(h.data());
    }
    if (span.rank() != k) continue;  // rank k + 1 would mean tight everywhere
    if (!seen_facets.emplace(std::make_pair(on_points, on_rays), i).second) continue;
    form.facet_rows.push_back(i);
  }

  // The rank ρ of the facet normals, then the generators at rank ρ (ρ − 1).
  SpanCounter normals(k, kRelativeRankTolerance);
  for (const int i : form.facet_rows) normals.Add(A.row(i).eval().data());
  const int rho = normals.rank();
  std::vector<double> a(k);
  auto tight_rank = [&](const std::vector<int>& facets) {
    normals.Reset();
    for (const int f : facets) {
      for (int c = 0; c < k; ++c) a[c] = A(form.facet_rows[f], c);
      normals.Add(a.data());
      if (normals.rank() == rho) break;
    }
    return normals.rank();
  };
  const int F = static_cast<int>(form.facet_rows.size());
  std::map<std::vector<int>, int> seen_points;
  std::vector<std::vector<int>> point_facets;
  for (int j = 0; j < n; ++j) {
    std::vector<int> facets;
    for (int f = 0; f < F; ++f) {
      if (std::abs(point_slack(form.facet_rows[f], j)) <= tol) facets.push_back(f);
    }
    if (tight_rank(facets) != rho || !seen_points.emplace(facets, j).second) continue;
    form.vertex_columns.push_back(j);
    point_facets.push_back(std::move(facets));
  }
  std::map<std::vector<int>, int> seen_rays;
  std::vector<std::vector<int>> ray_facets;
  for (int j = 0; j < r; ++j) {
    std::vector<int> facets;
    for (int f = 0; f < F; ++f) {
      if (std::abs(ray_slack(form.facet_rows[f], j)) <= ray_tol) facets.push_back(f);
    }
    const int rank = tight_rank(facets);
    if (rank == rho) {
      // A line direction: keep it unless a kept ray points the same way.
      bool duplicate = false;
      for (const int kept : form.ray_columns) duplicate |= (rays.col(kept) - rays.col(j)).norm() <= ray_tol;
      if (duplicate) continue;
    } else if (rank != rho - 1 || !seen_rays.emplace(facets, j).second) {
      continue;
    }
    form.ray_columns.push_back(j);
    ray_facets.push_back(std::move(facets));
  }

  form.incidence.facet_vertices.assign(F, {});
  form.incidence.facet_rays.assign(F, {});
  for (int v = 0; v < static_cast<int>(point_facets.size()); ++v) {
    for (const int f : point_facets[v]) form.incidence.facet_vertices[f].push_back(v);
  }
  for (int v = 0; v < static_cast<int>(ray_facets.size()); ++v) {
    for (const int f : ray_facets[v]) form.incidence.facet_rays[f].push_back(v);
  }
  return form;
}

}  // namespace actpoly::internal
