#pragma once

#include <CGAL/Convex_hull_3/dual/halfspace_intersection_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation.h>
#include <CGAL/convex_hull_3.h>

#include <Eigen/LU>
#include <string>
#include <vector>

#include "actpoly/backends/backend.h"
#include "actpoly/geometry/interior.h"
#include "actpoly/geometry/tolerances.h"

/** @file
 * The CGAL backends, templated on the kernels: "cgal" (Epick, Epick_d:
 * exact predicates, floating constructions) and "cgal_exact" (Epeck,
 * Epeck_d: exact constructions too). Each is instantiated in its own
 * translation unit. The base class reduces every input to a bounded,
 * full-dimensional core, merges the triangulated hull's coplanar simplices
 * into facets by incidence and canonicalises.
 *
 * - V→H in R³: CGAL::convex_hull_3 into a Surface_mesh, one row per
 *   (outward-oriented) triangle. In Rᵏ, k ≠ 3: the dD Triangulation (the
 *   successor of the deprecated Convex_hull_d); the hull facets are the
 *   finite facets of the full cells incident to the infinite vertex.
 * - H→V in R³: CGAL::halfspace_intersection_3 about an interior point (the
 *   centre of the largest inscribed ball), the vertices it duplicates at
 *   degenerate apexes merged; in Rᵏ, k ≠ 3: polarity
 *   (GeneratorsByPolarity) over the V→H above.
 */

namespace actpoly::internal {

template <typename Kernel3, typename KernelD>
class CgalBackend final : public ConversionBackend {
 public:
  explicit CgalBackend(std::string name, bool exact)
      : ConversionBackend(std::move(name), {.unbounded = false, .exact = exact, .needs_interior_point = true}) {}

 protected:
  CoreFacets DoFacets(const Eigen::MatrixXd& points, const Eigen::MatrixXd& rays) const final {
    CoreFacets result;
    if (rays.cols() > 0) {
      result.status = ConversionStatus::kUnsupported;
      result.message = name() + " does not take rays";
      return result;
    }
    if (points.rows() == 1) {  // a segment's facets are its ends
      result.A = Eigen::Vector2d(1.0, -1.0);
      result.b = Eigen::Vector2d(points.maxCoeff(), -points.minCoeff());
      return result;
    }
    const std::vector<std::vector<Eigen::Index>> simplices =
        points.rows() == 3 ? HullTriangles(points) : HullSimplices(points, result);
    if (result.status != ConversionStatus::kOk) return result;
    // The hyperplane through each simplex, oriented away from the centroid
    // (which is interior: the points span Rᵏ). Rounded input can make CGAL's
    // exact predicates see a facet as slightly folded and fill the fold with
    // flat slivers: a simplex whose plane is not determined (rank < k) or
    // cuts off an input point carries no facet and is skipped; the true
    // facet's other simplices give it.
    const Eigen::Index k = points.rows();
    const Eigen::VectorXd centroid = points.rowwise().mean();
    const double tol = kRelativeIncidenceTolerance * std::max(1.0, DataScale(points));
    std::vector<Eigen::VectorXd> planes;
    Eigen::MatrixXd system(k, k + 1);
    for (const std::vector<Eigen::Index>& simplex : simplices) {
      for (Eigen::Index i = 0; i < k; ++i) system.row(i) << points.col(simplex[i]).transpose(), -1.0;
      Eigen::FullPivLU<Eigen::MatrixXd> lu(system);
      lu.setThreshold(kRelativeRankTolerance);
      if (lu.rank() < k) continue;
      Eigen::VectorXd plane = lu.kernel().col(0);  // (a, β) with aᵀx = β on the simplex
      plane /= plane.head(k).norm();
      if (plane.head(k).dot(centroid) > plane(k)) plane = -plane;
      if (((points.transpose() * plane.head(k)).array() - plane(k)).maxCoeff() > tol) continue;
      planes.push_back(std::move(plane));
    }
    result.A.resize(static_cast<Eigen::Index>(planes.size()), k);
    result.b.resize(static_cast<Eigen::Index>(planes.size()));
    for (std::size_t f = 0; f < planes.size(); ++f) {
      result.A.row(static_cast<Eigen::Index>(f)) = planes[f].head(k).transpose();
      result.b(static_cast<Eigen::Index>(f)) = planes[f](k);
    }
    return result;
  }

  CoreGenerators DoGenerators(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) const final {
    if (A.cols() != 3) return GeneratorsByPolarity(A, b);
    CoreGenerators result;
    const InscribedBall ball = LargestInscribedBall(HPolytope(A, b));
    if (ball.status != LpStatus::kOptimal || !(ball.radius > 0.0)) {
      // The base class has moved implicit equalities out and found the set
      // nonempty and bounded, so this is the LP failing.
      result.status = ConversionStatus::kNumericalFailure;
      result.message = "the LP found no interior point for CGAL's halfspace intersection";
      return result;
    }
    using Point = typename Kernel3::Point_3;
    std::vector<typename Kernel3::Plane_3> planes;
    planes.reserve(static_cast<std::size_t>(A.rows()));
    for (Eigen::Index i = 0; i < A.rows(); ++i) planes.emplace_back(A(i, 0), A(i, 1), A(i, 2), -b(i));
    CGAL::Surface_mesh<Point> mesh;
    CGAL::halfspace_intersection_3(planes.begin(), planes.end(), mesh,
                                   Point(ball.centre(0), ball.centre(1), ball.centre(2)));
    // Degenerate apexes come back as several vertices at one place.
    const double tol = kRelativeIncidenceTolerance * std::max(1.0, DataScale(b));
    std::vector<Eigen::Vector3d> vertices;
    for (const auto v : mesh.vertices()) {
      const Point& p = mesh.point(v);
      const Eigen::Vector3d x(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
      bool seen = false;
      for (const Eigen::Vector3d& y : vertices) seen = seen || (x - y).norm() <= tol;
      if (!seen) vertices.push_back(x);
    }
    result.points.resize(3, static_cast<Eigen::Index>(vertices.size()));
    for (std::size_t j = 0; j < vertices.size(); ++j) result.points.col(static_cast<Eigen::Index>(j)) = vertices[j];
    result.rays.resize(3, 0);
    // Every vertex found satisfies the rows (the base class checks that); a
    // vertex dropped (the inexact kernel's constructions round) shows as a
    // facet of their hull that does not support the set.
    if (const std::string missing = MissingVertices(A, b, result.points, tol); !missing.empty()) {
      result.status = ConversionStatus::kVerificationFailed;
      result.message = "CGAL's halfspace intersection " + missing;
    }
    return result;
  }

 private:
  // Empty when the hull of V is {A x ≤ b}: each of its facets' normals n
  // has max nᵀx over the rows (an LP) equal to max nᵀv over V within tol;
  // else which facet of the hull falls short, and by how much.
  static std::string MissingVertices(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::MatrixXd& V,
                                     double tol) {
    if (V.cols() < 4) return "found " + std::to_string(V.cols()) + " vertices of a 3-D set";
    const HPolytope H(A, b);
    for (const std::vector<Eigen::Index>& triangle : HullTriangles(V)) {
      const Eigen::Vector3d origin = V.col(triangle[0]);
      const Eigen::Vector3d e1 = V.col(triangle[1]) - origin, e2 = V.col(triangle[2]) - origin;
      Eigen::Vector3d n = e1.cross(e2);
      if (!(n.norm() > 0.0)) continue;
      n.normalize();
      const double from_v = (n.transpose() * V).maxCoeff();
      const SupportResult from_h = H.Support(n);
      if (from_h.status == SupportStatus::kFinite && from_h.value > from_v + 1e2 * tol) {
        return "dropped vertices: the rows reach " + std::to_string(from_h.value - from_v) +
               " beyond the vertices found along a facet of their hull (use cgal_exact)";
      }
    }
    return "";
  }

  // The triangles of the 3-D hull, by input column.
  static std::vector<std::vector<Eigen::Index>> HullTriangles(const Eigen::MatrixXd& points) {
    using Point = typename Kernel3::Point_3;
    std::vector<Point> input;
    input.reserve(static_cast<std::size_t>(points.cols()));
    for (Eigen::Index j = 0; j < points.cols(); ++j) input.emplace_back(points(0, j), points(1, j), points(2, j));
    CGAL::Surface_mesh<Point> mesh;
    CGAL::convex_hull_3(input.begin(), input.end(), mesh);
    // Hull vertices are input points: find each one's column.
    std::vector<Eigen::Index> column(mesh.number_of_vertices(), -1);
    for (const auto v : mesh.vertices()) {
      for (std::size_t j = 0; j < input.size() && column[v.idx()] < 0; ++j) {
        if (input[j] == mesh.point(v)) column[v.idx()] = static_cast<Eigen::Index>(j);
      }
    }
    std::vector<std::vector<Eigen::Index>> triangles;
    for (const auto f : mesh.faces()) {
      std::vector<Eigen::Index>& triangle = triangles.emplace_back();
      for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) triangle.push_back(column[v.idx()]);
    }
    return triangles;
  }

  // The hull's (k − 1)-simplices in Rᵏ from the dD triangulation, by input
  // column; kNumericalFailure if the triangulation is not k-dimensional.
  static std::vector<std::vector<Eigen::Index>> HullSimplices(const Eigen::MatrixXd& points, CoreOutcome& result) {
    struct Column {
      Eigen::Index index = -1;  // the input column of a triangulation vertex
    };
    using Vertex = CGAL::Triangulation_vertex<KernelD, Column>;
    using Tds =
        CGAL::Triangulation_data_structure<CGAL::Dynamic_dimension_tag, Vertex, CGAL::Triangulation_full_cell<KernelD>>;
    using Triangulation = CGAL::Triangulation<KernelD, Tds>;
    using Point = typename KernelD::Point_d;
    const int k = static_cast<int>(points.rows());
    Triangulation triangulation(k);
    typename Triangulation::Full_cell_handle hint;
    for (Eigen::Index j = 0; j < points.cols(); ++j) {
      const double* x = points.col(j).data();
      const typename Triangulation::Vertex_handle v = triangulation.insert(Point(x, x + k), hint);
      if (v->data().index < 0) v->data().index = j;  // a repeated point keeps its first column
      hint = v->full_cell();
    }
    std::vector<std::vector<Eigen::Index>> simplices;
    if (triangulation.current_dimension() != k) {
      result.status = ConversionStatus::kNumericalFailure;
      result.message = "the CGAL triangulation has dimension " + std::to_string(triangulation.current_dimension()) +
                       " < " + std::to_string(k);
      return simplices;
    }
    for (auto cell = triangulation.full_cells_begin(); cell != triangulation.full_cells_end(); ++cell) {
      if (!triangulation.is_infinite(cell)) continue;
      std::vector<Eigen::Index>& simplex = simplices.emplace_back();
      for (int i = 0; i <= k; ++i) {
        if (!triangulation.is_infinite(cell->vertex(i))) simplex.push_back(cell->vertex(i)->data().index);
      }
    }
    return simplices;
  }
};

}  // namespace actpoly::internal
