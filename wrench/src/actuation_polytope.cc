#include "actpoly/wrench/actuation_polytope.h"

#include <Eigen/LU>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "actpoly/geometry/internal/validation.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly {
namespace {

void CheckLegArguments(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& g,
                       const Eigen::Ref<const Eigen::VectorXd>& tau_min,
                       const Eigen::Ref<const Eigen::VectorXd>& tau_max) {
  const Eigen::Index n = J.cols();
  internal::CheckSize("J", J.rows(), J.cols(), 3, -1);
  if (n < 1) throw std::invalid_argument("J has no columns: a leg needs at least one joint");
  internal::CheckSize("g", g.rows(), g.cols(), n, 1);
  internal::CheckSize("tau_min", tau_min.rows(), tau_min.cols(), n, 1);
  internal::CheckSize("tau_max", tau_max.rows(), tau_max.cols(), n, 1);
  internal::CheckFinite("J", J);
  internal::CheckFinite("g", g);
  internal::CheckFinite("tau_min", tau_min);
  internal::CheckFinite("tau_max", tau_max);
  internal::CheckOrdered("tau_min", tau_min, "tau_max", tau_max);
  const auto check_magnitude = [](const char* name, const Eigen::Ref<const Eigen::VectorXd>& v) {
    for (Eigen::Index j = 0; j < v.size(); ++j) {
      if (std::abs(v[j]) <= kMaxTorque) continue;
      std::ostringstream message;
      message << name << "[" << j << "] = " << v[j] << " N·m is beyond the largest torque handled, " << kMaxTorque
              << " N·m";
      throw std::invalid_argument(message.str());
    }
  };
  check_magnitude("g", g);
  check_magnitude("tau_min", tau_min);
  check_magnitude("tau_max", tau_max);
}

/** The points M (g − τ_k) over the 2ⁿ vertices τ_k of the torque box. */
Eigen::MatrixXd MapTorqueBoxVertices(const Eigen::Matrix3Xd& M, const Eigen::Ref<const Eigen::VectorXd>& g,
                                     const Eigen::Ref<const Eigen::VectorXd>& tau_min,
                                     const Eigen::Ref<const Eigen::VectorXd>& tau_max) {
  const Eigen::Index n = g.size();
  const Eigen::Vector3d center = M * (g - 0.5 * (tau_min + tau_max));
  const Eigen::Matrix3Xd half = M * (0.5 * (tau_max - tau_min)).asDiagonal();
  Eigen::MatrixXd points(3, Eigen::Index{1} << n);
  for (Eigen::Index k = 0; k < points.cols(); ++k) {
    Eigen::Vector3d f = center;
    for (Eigen::Index j = 0; j < n; ++j) f += (((k >> j) & 1) ? -1.0 : 1.0) * half.col(j);  // bit set: τ_j at max
    points.col(k) = f;
  }
  return points;
}

/** Chiacchio et al.: every choice of three torque limits with independent
 * normals pins one f; keep those satisfying all 2n limits. By Cramer's rule
 * with the rows' pairwise cross products, computed once. */
Eigen::MatrixXd ChiacchioVertices(const HPolytope& P) {
  const Eigen::Index m = P.num_inequalities();
  std::vector<Eigen::Vector3d> a(m);
  for (Eigen::Index i = 0; i < m; ++i) a[i] = P.A().row(i).transpose();
  const Eigen::VectorXd& b = P.b();
  std::vector<Eigen::Vector3d> cross(static_cast<size_t>(m * m));
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = i + 1; j < m; ++j) cross[i * m + j] = a[i].cross(a[j]);
  }
  const double tol = kRelativeVerificationTolerance * DataScale(b);
  std::vector<Eigen::Vector3d> vertices;
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = i + 1; j < m; ++j) {
      for (Eigen::Index k = j + 1; k < m; ++k) {
        const Eigen::Vector3d& jk = cross[j * m + k];
        const double det = a[i].dot(jk);
        if (std::abs(det) <= kRelativeRankTolerance) continue;  // rows are unit: det is scale-free
        const Eigen::Vector3d f = (b[i] * jk - b[j] * cross[i * m + k] + b[k] * cross[i * m + j]) / det;
        bool feasible = true;
        for (Eigen::Index r = 0; r < m && feasible; ++r) feasible = a[r].dot(f) <= b[r] + tol;
        if (!feasible) continue;
        bool duplicate = false;
        for (const Eigen::Vector3d& v : vertices) duplicate = duplicate || (v - f).cwiseAbs().maxCoeff() <= tol;
        if (!duplicate) vertices.push_back(f);
      }
    }
  }
  Eigen::MatrixXd points(3, static_cast<Eigen::Index>(vertices.size()));
  for (size_t c = 0; c < vertices.size(); ++c) points.col(static_cast<Eigen::Index>(c)) = vertices[c];
  return points;
}

/** σ_max/σ_min of J (∞ below rank 3): for n = 3 from the closed-form
 * eigenvalues of J Jᵀ, otherwise by the SVD. */
double ConditionNumber(const Eigen::Ref<const Eigen::MatrixXd>& J) {
  if (J.cols() < 3) return std::numeric_limits<double>::infinity();
  if (J.cols() == 3) {
    const Eigen::Matrix3d JJt = J * J.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(JJt, Eigen::EigenvaluesOnly);
    const Eigen::Vector3d& lambda = eigen.eigenvalues();  // ascending
    const double floor = kRelativeRankTolerance * kRelativeRankTolerance * lambda[2];
    return lambda[0] > floor ? std::sqrt(lambda[2] / lambda[0]) : std::numeric_limits<double>::infinity();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  const Eigen::VectorXd& sigma = svd.singularValues();
  return sigma[2] > kRelativeRankTolerance * sigma[0] ? sigma[0] / sigma[2] : std::numeric_limits<double>::infinity();
}

}  // namespace

std::string_view ToString(ActuationMethod method) {
  switch (method) {
    case ActuationMethod::kVertexMapping: return "vertex_mapping";
    case ActuationMethod::kPseudoInverse: return "pseudo_inverse";
    case ActuationMethod::kChiacchio: return "chiacchio";
    case ActuationMethod::kHRep: return "hrep";
  }
  return "?";
}

ActuationMethod ParseActuationMethod(std::string_view name) {
  for (ActuationMethod method : {ActuationMethod::kVertexMapping, ActuationMethod::kPseudoInverse,
                                 ActuationMethod::kChiacchio, ActuationMethod::kHRep}) {
    if (ToString(method) == name) return method;
  }
  throw std::invalid_argument("unknown actuation method '" + std::string(name) +
                              "' (known: vertex_mapping, pseudo_inverse, chiacchio, hrep)");
}

HPolytope ActuationHRepresentation(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                   const Eigen::Ref<const Eigen::VectorXd>& g,
                                   const Eigen::Ref<const Eigen::VectorXd>& tau_min,
                                   const Eigen::Ref<const Eigen::VectorXd>& tau_max) {
  CheckLegArguments(J, g, tau_min, tau_max);
  const Eigen::Index n = J.cols();
  const double column_floor = kRelativeRankTolerance * DataScale(J);
  Eigen::MatrixXd A(2 * n, 3);
  Eigen::VectorXd b(2 * n);
  Eigen::Index rows = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (J.col(j).norm() <= column_floor) {
      // The joint cannot push the foot: its torque is g_j whatever f is.
      if (g[j] > tau_max[j] || g[j] < tau_min[j]) return HPolytope::MakeEmpty(3);
      continue;
    }
    A.row(rows) = -J.col(j).transpose();
    b[rows++] = tau_max[j] - g[j];
    A.row(rows) = J.col(j).transpose();
    b[rows++] = g[j] - tau_min[j];
  }
  if (rows == 2 * n) return HPolytope(std::move(A), std::move(b));
  return HPolytope(A.topRows(rows), b.head(rows));
}

Eigen::Matrix3Xd ActuationVertices(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& g,
                                   const Eigen::Ref<const Eigen::VectorXd>& tau_min,
                                   const Eigen::Ref<const Eigen::VectorXd>& tau_max, ActuationMethod method,
                                   ActuationStatus* status, std::string* why, double* condition_number) {
  CheckLegArguments(J, g, tau_min, tau_max);
  if (method == ActuationMethod::kHRep) throw std::invalid_argument("hrep is not a vertex method");
  const Eigen::Index n = J.cols();
  const double kappa = ConditionNumber(J);
  const bool full_rank = std::isfinite(kappa);
  if (condition_number) *condition_number = kappa;
  auto refuse = [&](ActuationStatus s, const std::string& message) {
    if (status) *status = s;
    if (why) *why = message;
    return Eigen::Matrix3Xd(3, 0);
  };
  if (!full_rank) {
    std::ostringstream message;
    message << ToString(method) << " needs a 3×n Jacobian of rank 3 (n = " << n
            << "); the polytope is unbounded along ker Jᵀ: use hrep";
    return refuse(ActuationStatus::kNotApplicable, message.str());
  }
  if (method == ActuationMethod::kVertexMapping && n != 3) {
    std::ostringstream message;
    message << "vertex_mapping needs n = 3 joints (n = " << n << "); use chiacchio or hrep";
    return refuse(ActuationStatus::kNotApplicable, message.str());
  }
  if (method != ActuationMethod::kChiacchio && kappa > kMaxConditionNumber) {
    std::ostringstream message;
    message << ToString(method) << ": the Jacobian's condition number " << kappa << " exceeds " << kMaxConditionNumber
            << " (the leg is at a singularity); use chiacchio or hrep";
    return refuse(ActuationStatus::kIllConditioned, message.str());
  }
  if (status) *status = ActuationStatus::kOk;
  switch (method) {
    case ActuationMethod::kVertexMapping: {
      const Eigen::Matrix3d Jt = J.transpose();
      return MapTorqueBoxVertices(Jt.inverse(), g, tau_min, tau_max);
    }
    case ActuationMethod::kPseudoInverse:
      // (Jᵀ)⁺ = (J Jᵀ)⁻¹ J for J of full row rank.
      return MapTorqueBoxVertices((J * J.transpose()).ldlt().solve(J), g, tau_min, tau_max);
    case ActuationMethod::kChiacchio:
      return ChiacchioVertices(ActuationHRepresentation(J, g, tau_min, tau_max));
    case ActuationMethod::kHRep: break;
  }
  return Eigen::Matrix3Xd(3, 0);
}

ActuationPolytope ComputeActuationPolytope(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                           const Eigen::Ref<const Eigen::VectorXd>& g,
                                           const Eigen::Ref<const Eigen::VectorXd>& tau_min,
                                           const Eigen::Ref<const Eigen::VectorXd>& tau_max, ActuationMethod method,
                                           const ConversionBackend& backend) {
  ActuationPolytope result;
  result.method = method;
  if (method == ActuationMethod::kHRep) {
    const HPolytope P = ActuationHRepresentation(J, g, tau_min, tau_max);
    result.condition_number = ConditionNumber(J);
    result.status = ActuationStatus::kOk;
    result.polytope = backend.ToVRepresentation(P);
    return result;
  }
  Eigen::Matrix3Xd points =
      ActuationVertices(J, g, tau_min, tau_max, method, &result.status, &result.message, &result.condition_number);
  if (result.status != ActuationStatus::kOk) return result;
  result.polytope = backend.ToHRepresentation(VPolytope(std::move(points)));
  return result;
}

}  // namespace actpoly
