#include "actpoly/wrench/internal/minkowski_sum.h"

#include <algorithm>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "actpoly/geometry/demand.h"
#include "minkowski/exact_walk.h"
#include "minkowski/facet_enumeration.h"
#include "minkowski/facet_walk.h"
#include "minkowski/section_walk.h"

namespace actpoly::internal {
namespace {

using minkowski::Basis6;
using minkowski::FacetWalk;
using minkowski::Mask;
using minkowski::PointSummand;
using minkowski::SectionWalk;
using minkowski::Vec6;
using minkowski::VertexKey;
using minkowski::VertexKeyHash;
using minkowski::WalkWorkspace;

/** kOk when the walk takes these summands, else why not: kUnsupported for
 * too many summands or vertices, kEmpty for an empty summand. */
ConversionStatus CheckSummands(const std::vector<Summand>& summands, std::string& message) {
  if (summands.empty() || static_cast<int>(summands.size()) > kMaxSummands) {
    message = "the structured sum takes 1 to " + std::to_string(kMaxSummands) + " summands, not " +
              std::to_string(summands.size());
    return ConversionStatus::kUnsupported;
  }
  for (size_t i = 0; i < summands.size(); ++i) {
    const Eigen::Index n = summands[i].vertices.cols();
    if (n == 0) {
      message = "summand " + std::to_string(i) + " is empty";
      return ConversionStatus::kEmpty;
    }
    if (n > kMaxSummandVertices) {
      message = "summand " + std::to_string(i) + " has " + std::to_string(n) + " vertices, more than " +
                std::to_string(kMaxSummandVertices);
      return ConversionStatus::kUnsupported;
    }
  }
  return ConversionStatus::kOk;
}

/** A structured sum's result before it is formed: backend "structured",
 * status CheckSummands' (with the empty sets for kEmpty). */
Conversion CheckedSummands(const std::vector<Summand>& summands) {
  Conversion out;
  out.diagnostics.backend = "structured";
  out.status = CheckSummands(summands, out.diagnostics.message);
  if (out.status == ConversionStatus::kEmpty) {
    out.h_rep = HPolytope::MakeEmpty(6);
    out.v_rep = VPolytope::MakeEmpty(6);
  }
  return out;
}

/** The summands G_i Q_i as the walk's: mapped points, facets as vertex sets. */
std::vector<PointSummand> PointSummands(const std::vector<Summand>& summands) {
  std::vector<PointSummand> points;
  for (const Summand& summand : summands) {
    PointSummand p{summand.G * summand.vertices, {}};
    for (const std::vector<int>& facet : summand.facet_vertices) {
      Mask m = 0;
      for (int v : facet) m |= Mask{1} << v;
      p.facets.push_back(m);
    }
    points.push_back(std::move(p));
  }
  return points;
}

}  // namespace

Conversion StructuredMinkowskiSum(const std::vector<Summand>& summands, bool with_vertices, SumWorkspace* workspace) {
  Conversion out = CheckedSummands(summands);
  if (out.status != ConversionStatus::kOk) return out;
  SumWorkspace own;
  FacetWalk walk((workspace ? *workspace : own).walk(), PointSummands(summands));
  if (!walk.Walk()) {
    out.status = ConversionStatus::kNumericalFailure;
    out.diagnostics.message = walk.message();
    return out;
  }
  const int m = walk.num_facets();
  Eigen::MatrixXd A(m, 6);
  Eigen::VectorXd b(m);
  for (int f = 0; f < m; ++f) {
    A.row(f) = walk.AmbientNormal(f).transpose();
    b[f] = walk.value(f) + A.row(f).dot(walk.offset());
  }
  const Eigen::MatrixXd C = walk.complement().transpose();
  const Eigen::VectorXd d = C * walk.offset();
  out.h_rep = HPolytope(std::move(A), std::move(b), C, d);
  out.status = ConversionStatus::kOk;
  if (!with_vertices) return out;

  std::unordered_map<VertexKey, int, VertexKeyHash> vertex_index;
  std::vector<VertexKey> vertices;
  std::vector<VertexKey> keys;
  auto index_of = [&](const VertexKey& key) {
    auto [it, inserted] = vertex_index.try_emplace(key, static_cast<int>(vertices.size()));
    if (inserted) vertices.push_back(key);
    return it->second;
  };
  if (walk.dimension() == 0) index_of(VertexKey{});
  out.incidence.facet_vertices.resize(m);
  for (int f = 0; f < m; ++f) {
    if (!walk.FacetVertexKeys(f, keys)) {
      out.status = ConversionStatus::kNumericalFailure;
      out.diagnostics.message = walk.message();
      return out;
    }
    std::vector<int>& on = out.incidence.facet_vertices[f];
    for (const VertexKey& key : keys) on.push_back(index_of(key));
    std::sort(on.begin(), on.end());
  }
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(6, static_cast<Eigen::Index>(vertices.size()));
  for (size_t c = 0; c < vertices.size(); ++c) {
    for (size_t i = 0; i < summands.size(); ++i) {
      V.col(static_cast<Eigen::Index>(c)) += summands[i].G * summands[i].vertices.col(vertices[c][i]);
    }
  }
  out.v_rep = VPolytope(std::move(V));
  return out;
}

Conversion ExactMinkowskiSum(const std::vector<Summand>& summands, bool with_vertices, SumWorkspace* workspace) {
  Conversion out = CheckedSummands(summands);
  if (out.status != ConversionStatus::kOk) return out;
  std::unique_ptr<minkowski::ExactWorkspace> own;
  if (!workspace) own = std::make_unique<minkowski::ExactWorkspace>();
  minkowski::ExactWorkspace& tables = workspace ? workspace->exact() : *own;
  minkowski::FacetEnumeration& choices = tables.choices;
  minkowski::ExactWalk& walk = tables.walk;
  choices.Reset(summands);
  std::vector<VertexKey> keys;
  if (!walk.Run()) {
    out.status = ConversionStatus::kNumericalFailure;
    out.diagnostics.message = "exact walk: " + walk.message();
    return out;
  }
  if (with_vertices) choices.Vertices(keys, out.incidence.facet_vertices);
  const std::vector<minkowski::EnumeratedFacet>& facets = choices.facets();
  const Eigen::Index m = static_cast<Eigen::Index>(facets.size());
  Eigen::MatrixXd A(m, 6);
  Eigen::VectorXd b(m);
  for (Eigen::Index f = 0; f < m; ++f) {
    A.row(f) = facets[f].normal.transpose();
    b[f] = facets[f].value;
  }
  out.h_rep = HPolytope(std::move(A), std::move(b));
  out.diagnostics.message = "facets walked exactly (" + std::to_string(choices.leaves()) + " choices of faces, " +
                            std::to_string(choices.refined_leaves()) + " beyond double precision, " +
                            std::to_string(choices.exact_leaves()) + " of them in rational arithmetic)";
  if (with_vertices) out.v_rep = VPolytope(choices.Points(keys));
  return out;
}

PlaneSection StructuredPlaneSection(const std::vector<Summand>& summands, const Eigen::Matrix<double, 6, 1>& w0,
                                    const Eigen::Matrix<double, 6, 2>& M, const Eigen::Matrix<double, 6, 1>& normal) {
  PlaneSection out;
  out.status = CheckSummands(summands, out.message);
  if (out.status != ConversionStatus::kOk) return out;
  WalkWorkspace workspace;
  FacetWalk walk(workspace, PointSummands(summands));
  // A sum of full dimension: its basis is 6 × 6 and orthonormal.
  const Basis6& B = walk.basis();
  if (walk.dimension() != 6) {
    out.status = ConversionStatus::kNumericalFailure;
    out.message = "the sum is not of full dimension";
    return out;
  }
  std::vector<int> facets;
  std::vector<Eigen::Vector2d> corners;
  SectionWalk section(walk, Vec6(B.transpose() * (w0 - walk.offset())), B.transpose() * M);
  if (!section.Walk(Vec6(B.transpose() * normal), facets, corners)) {
    out.status = ConversionStatus::kNumericalFailure;
    out.message = section.message();
    return out;
  }
  const Eigen::Index m = static_cast<Eigen::Index>(facets.size());
  out.A.resize(m, 6);
  out.b.resize(m);
  out.corners.resize(2, m);
  for (Eigen::Index e = 0; e < m; ++e) {
    out.A.row(e) = walk.AmbientNormal(facets[e]).transpose();
    out.b[e] = walk.value(facets[e]) + out.A.row(e).dot(walk.offset());
    out.corners.col(e) = corners[e];
  }
  return out;
}

Conversion GenericMinkowskiSum(const std::vector<Eigen::Matrix<double, 6, 3>>& G,
                               const std::vector<VPolytope>& summands, const ConversionBackend& backend) {
  ACTPOLY_DEMAND(G.size() == summands.size());
  Eigen::MatrixXd points = Eigen::MatrixXd::Zero(6, 1);
  Eigen::MatrixXd rays(6, 0);
  for (size_t i = 0; i < summands.size(); ++i) {
    const Eigen::MatrixXd mapped = G[i] * summands[i].vertices();
    Eigen::MatrixXd next(6, points.cols() * mapped.cols());
    for (Eigen::Index a = 0; a < points.cols(); ++a) {
      for (Eigen::Index c = 0; c < mapped.cols(); ++c) next.col(a * mapped.cols() + c) = points.col(a) + mapped.col(c);
    }
    points = std::move(next);
    const Eigen::MatrixXd mapped_rays = G[i] * summands[i].rays();
    rays.conservativeResize(6, rays.cols() + mapped_rays.cols());
    rays.rightCols(mapped_rays.cols()) = mapped_rays;
  }
  Conversion out = backend.ToHRepresentation(VPolytope(std::move(points), std::move(rays)));
  out.diagnostics.backend = "generic_" + backend.name();
  return out;
}

}  // namespace actpoly::internal
