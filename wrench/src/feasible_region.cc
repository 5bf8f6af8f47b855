#include "actpoly/wrench/feasible_region.h"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <list>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "actpoly/geometry/convex_polygon.h"
#include "actpoly/geometry/internal/validation.h"
#include "actpoly/geometry/tolerances.h"
#include "actpoly/wrench/internal/stance_summands.h"
#include "actpoly/wrench/wrench_polytopes.h"

namespace actpoly {
namespace {

void CheckQuery(const RegionQuery& query) {
  if (!std::isfinite(query.mass) || query.mass <= 0.0) {
    std::ostringstream message;
    message << "mass = " << query.mass << " kg must be finite and positive";
    throw std::invalid_argument(message.str());
  }
  if (!std::isfinite(query.height)) throw std::invalid_argument("height is not finite");
  internal::CheckFinite("gravity", query.gravity);
}

/** w_req(x, y) = w0 + M (x, y). */
struct AffineWrench {
  Wrench w0;
  Eigen::Matrix<double, 6, 2> M;
};

AffineWrench RequiredWrenchMap(const Eigen::Vector3d& p_WO, const RegionQuery& query) {
  AffineWrench map;
  map.w0 = RequiredWrench(query.mass, Eigen::Vector3d(0.0, 0.0, query.height), p_WO, query.gravity);
  const Eigen::Vector3d force = -query.mass * query.gravity;
  map.M.setZero();
  map.M.block<3, 1>(3, 0) = Eigen::Vector3d::UnitX().cross(force);
  map.M.block<3, 1>(3, 1) = Eigen::Vector3d::UnitY().cross(force);
  return map;
}

// One side (−1 lower, +1 upper) of the box of CoM positions (x, y) that the
// bounded contact forces allow: (x, y) = K (G f − w0) with K = M⁺, over the
// box of f, padded by kRelativeBoxPadding; ±∞ when a force is unbounded or M
// has rank < 2 (then the forces do not fix the CoM).
Eigen::Vector2d CoMBox(const LiftedSystem& system, const AffineWrench& map, double side) {
  const Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix<double, 6, 2>> M_decomposition(map.M);
  if (!system.lower.allFinite() || !system.upper.allFinite() || M_decomposition.rank() < 2) {
    return Eigen::Vector2d::Constant(side * std::numeric_limits<double>::infinity());
  }
  const Eigen::Matrix<double, 2, 6> K = M_decomposition.pseudoInverse();
  const Eigen::MatrixXd KG = K * system.G;
  const Eigen::VectorXd centre = 0.5 * (system.lower + system.upper);
  const Eigen::VectorXd half_width = 0.5 * (system.upper - system.lower);
  const Eigen::Vector2d mid = KG * centre - K * map.w0;
  const Eigen::Vector2d radius = KG.cwiseAbs() * half_width;
  const double pad = kRelativeBoxPadding * std::max(1.0, mid.cwiseAbs().maxCoeff() + radius.maxCoeff());
  return mid + side * (radius + Eigen::Vector2d::Constant(pad));
}

/** The lifted LP of a region over (f, x, y): A f ≤ b; G f − M (x, y) = w0;
 * f in its box and (x, y) in the box K (G f − w0) takes over it, K = M⁺. */
DualSimplex CoMProgram(const LiftedSystem& system, const AffineWrench& map) {
  const Eigen::Index n = system.A.cols();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(system.A.rows(), n + 2);
  A.leftCols(n) = system.A;
  Eigen::MatrixXd C(6, n + 2);
  C << system.G, -map.M;
  Eigen::VectorXd lower(n + 2), upper(n + 2);
  lower << system.lower, CoMBox(system, map, -1.0);
  upper << system.upper, CoMBox(system, map, 1.0);
  return DualSimplex(std::move(A), std::move(C), std::move(lower), std::move(upper));
}

// The region of the polygon with these vertices (any order).
Region Polygon(const Eigen::Matrix2Xd& points, double tol) {
  ConvexPolygon polygon = OrderConvexPolygon(points, tol);
  Region region;
  region.status = Region::Status::kOk;
  region.vertices = std::move(polygon.vertices);
  region.area = polygon.area;
  return region;
}

Region Outcome(Region::Status status, std::string message = "") {
  Region region;
  region.status = status;
  region.message = std::move(message);
  return region;
}

/** The rows G (w0 + M xy) ≤ h (or = h) as rows in (x, y); false when a row
 * without (x, y) fails (its constant part exceeds tol). */
bool PlanarRows(const Eigen::MatrixXd& G, const Eigen::VectorXd& h, const AffineWrench& map, double row_floor,
                double tol, bool equality, Eigen::MatrixXd& rows, Eigen::VectorXd& rhs) {
  rows.resize(G.rows(), 2);
  rhs.resize(G.rows());
  Eigen::Index kept = 0;
  for (Eigen::Index j = 0; j < G.rows(); ++j) {
    const Eigen::RowVector2d a = G.row(j) * map.M;
    const double beta = h[j] - G.row(j).dot(map.w0);
    if (a.norm() > row_floor) {
      rows.row(kept) = a;
      rhs[kept++] = beta;
    } else if (equality ? std::abs(beta) > tol : beta < -tol) {
      return false;
    }
  }
  rows.conservativeResize(kept, 2);
  rhs.conservativeResize(kept);
  return true;
}

}  // namespace

Region RegionByPreimage(const HPolytope& wrench_set, const Eigen::Vector3d& p_WO, const RegionQuery& query,
                        const ConversionBackend& backend) {
  CheckQuery(query);
  internal::CheckFinite("p_WO", p_WO);
  if (wrench_set.ambient_dimension() != 6) {
    throw std::invalid_argument("wrench_set must be in R^6, not R^" + std::to_string(wrench_set.ambient_dimension()));
  }
  const Region empty = Outcome(Region::Status::kEmpty);
  const AffineWrench map = RequiredWrenchMap(p_WO, query);
  // A (w0 + M xy) ≤ b and C (w0 + M xy) = d; rows that do not involve
  // (x, y) either hold everywhere or nowhere.
  const double tol = kRelativeIncidenceTolerance * std::max(1.0, map.w0.cwiseAbs().maxCoeff());
  const double row_floor = kRelativeRankTolerance * map.M.cwiseAbs().maxCoeff();
  Eigen::MatrixXd A, C;
  Eigen::VectorXd b, d;
  if (!PlanarRows(wrench_set.A(), wrench_set.b(), map, row_floor, tol, false, A, b) ||
      !PlanarRows(wrench_set.C(), wrench_set.d(), map, row_floor, tol, true, C, d)) {
    return empty;
  }
  const Conversion polygon = backend.ToVRepresentation(HPolytope(A, b, C, d));
  if (polygon.status == ConversionStatus::kEmpty) return empty;
  if (polygon.status == ConversionStatus::kUnbounded) {
    return Outcome(Region::Status::kUnbounded, "the wrench set does not bound the CoM");
  }
  if (polygon.status != ConversionStatus::kOk) {
    return Outcome(Region::Status::kFailed, "the half-plane intersection failed: " + polygon.diagnostics.message);
  }
  return Polygon(polygon.v_rep->vertices(), kRelativeQueryTolerance);
}

Region RegionByPreimage(const Stance& stance, ContactLimits limits, const RegionQuery& query,
                        const ConversionBackend& backend) {
  CheckQuery(query);
  if (limits == ContactLimits::kFrictionOnly) {
    const Conversion cwc = ComputeCWC(stance, backend);
    if (!cwc.succeeded()) return Outcome(Region::Status::kFailed, "the CWC failed: " + cwc.diagnostics.message);
    return RegionByPreimage(*cwc.h_rep, stance.p_WO(), query, backend);
  }
  const bool actuation = limits == ContactLimits::kActuationOnly;
  // The fallback, its reason in the message.
  auto whole = [&](const std::string& why) {
    const Conversion sum = actuation ? ComputeAWP(stance, SumMethod::kStructured, backend)
                                     : ComputeFWP(stance, SumMethod::kStructured, backend);
    if (sum.status == ConversionStatus::kEmpty) return Outcome(Region::Status::kEmpty);
    if (!sum.succeeded()) return Outcome(Region::Status::kFailed, "the wrench polytope failed: " + sum.diagnostics.message);
    Region region = RegionByPreimage(*sum.h_rep, stance.p_WO(), query, backend);
    region.message = "the whole H-rep cut (" + why + ")" + (region.message.empty() ? "" : ": " + region.message);
    return region;
  };
  if (stance.num_contacts() < 3) return whole("fewer than three contacts");
  if (!actuation && !stance.EmptyContacts().empty()) return whole("a contact's force set is empty");
  // One support point of the region, in a generic direction, by the lifted
  // LP; its multipliers y give the sum's outward normal −y there.
  const LiftedSystem system = MakeLiftedSystem(stance, limits);
  const AffineWrench map = RequiredWrenchMap(stance.p_WO(), query);
  DualSimplex lp_solver = CoMProgram(system, map);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(lp_solver.num_variables());
  c.tail<2>() << std::cos(0.3141592653), std::sin(0.3141592653);
  const LinearProgramResult lp = lp_solver.Maximise(c, system.b, map.w0, kRelativeLpTolerance);
  if (lp.status == LpStatus::kInfeasible) return Outcome(Region::Status::kEmpty);
  Eigen::VectorXd y;
  if (lp.status != LpStatus::kOptimal || !lp_solver.EqualityMultipliers(y)) return whole("no multipliers");
  const internal::PlaneSection section = internal::StructuredPlaneSection(
      internal::StanceSummands(stance, actuation ? &ContactSets::actuation : &ContactSets::feasible), map.w0, map.M,
      -y);
  if (section.status != ConversionStatus::kOk) return whole(section.message);
  return Polygon(section.corners, kRelativeQueryTolerance);
}

Region RegionByProjection(const Stance& stance, ContactLimits limits, const RegionQuery& query, double tol) {
  CheckQuery(query);
  internal::CheckTolerance("tol", tol);
  const LiftedSystem system = MakeLiftedSystem(stance, limits);
  const AffineWrench map = RequiredWrenchMap(stance.p_WO(), query);
  DualSimplex lp_solver = CoMProgram(system, map);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(lp_solver.num_variables());
  auto support = [&](const Eigen::Vector2d& direction, Eigen::Vector2d& point) -> LpStatus {
    c.tail<2>() = direction;
    const LinearProgramResult lp = lp_solver.Maximise(c, system.b, map.w0, kRelativeLpTolerance);
    if (lp.status == LpStatus::kOptimal) point = lp.x.tail<2>();
    return lp.status;
  };
  // Three generic directions to start; then every edge of the inner polygon
  // is tested with its outward normal until all of them support the region.
  std::list<Eigen::Vector2d> inner;
  for (int j = 0; j < 3; ++j) {
    const double angle = 0.3141592653 + 2.0 * std::numbers::pi * j / 3.0;
    Eigen::Vector2d point;
    const LpStatus status = support(Eigen::Vector2d(std::cos(angle), std::sin(angle)), point);
    if (status == LpStatus::kInfeasible) {
      return Outcome(Region::Status::kEmpty);
    }
    if (status == LpStatus::kUnbounded) {
      return Outcome(Region::Status::kUnbounded, "the contact limits do not bound the CoM");
    }
    if (status != LpStatus::kOptimal) {
      return Outcome(Region::Status::kFailed, "the lifted LP hit its iteration limit");
    }
    inner.push_back(point);
  }
  constexpr int kMaxEdges = 10000;
  auto edge = inner.begin();
  int confirmed_in_a_row = 0;
  for (int steps = 0; confirmed_in_a_row < static_cast<int>(inner.size()); ++steps) {
    if (steps == kMaxEdges) return Outcome(Region::Status::kFailed, "the projection did not converge");
    auto next = std::next(edge) == inner.end() ? inner.begin() : std::next(edge);
    const Eigen::Vector2d along = *next - *edge;
    if (along.norm() <= tol) {
      // Repeated point (a segment or point region so far): test the
      // perpendicular both ways from here.
      ++confirmed_in_a_row;
      edge = next;
      continue;
    }
    const Eigen::Vector2d normal = Eigen::Vector2d(along.y(), -along.x()).normalized();  // outward for ccw
    Eigen::Vector2d point;
    if (support(normal, point) != LpStatus::kOptimal) {
      return Outcome(Region::Status::kFailed, "the lifted LP failed on an edge");
    }
    // A new vertex lies beyond the edge. A support point at one of its ends
    // — the same vertex from another LP, rounded a little past tol off the
    // edge — confirms the edge: inserted, it would be found again and again.
    const double end_tol = 100.0 * tol;
    const bool at_an_end = (point - *edge).norm() <= end_tol || (point - *next).norm() <= end_tol;
    if (normal.dot(point - *edge) > tol && !at_an_end) {
      inner.insert(next == inner.begin() ? inner.end() : next, point);
      confirmed_in_a_row = 0;
    } else {
      ++confirmed_in_a_row;
      edge = next;
    }
  }
  // The start may be clockwise (three points are always ordered, but a
  // degenerate start is not): Polygon orders them.
  Eigen::Matrix2Xd points(2, static_cast<Eigen::Index>(inner.size()));
  Eigen::Index col = 0;
  for (const Eigen::Vector2d& p : inner) points.col(col++) = p;
  return Polygon(points, tol);
}

}  // namespace actpoly
