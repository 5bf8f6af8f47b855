#include "actpoly/wrench/actuation_polytope.h"

#include <Eigen/LU>
#include <Eigen/SVD>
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
 * normals pins one f; keep those satisfying all 2n limits. */
Eigen::MatrixXd ChiacchioVertices(const HPolytope& P) {
  const Eigen::MatrixXd& A = P.A();
  const Eigen::VectorXd& b = P.b();
  const Eigen::Index m = A.rows();
  const double tol = kRelativeVerificationTolerance * DataScale(b);
  std::vector<Eigen::Vector3d> vertices;
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = i + 1; j < m; ++j) {
      for (Eigen::Index k = j + 1; k < m; ++k) {
        Eigen::Matrix3d M;
        M << A.row(i), A.row(j), A.row(k);
        const double det = M.determinant();
        if (std::abs(det) <= kRelativeRankTolerance) continue;  // rows are unit: det is scale-free
        const Eigen::Vector3d f = M.partialPivLu().solve(Eigen::Vector3d(b[i], b[j], b[k]));
        if (((A * f - b).array() > tol).any()) continue;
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
  return HPolytope(A.topRows(rows), b.head(rows));
}

ActuationPolytope ComputeActuationPolytope(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                           const Eigen::Ref<const Eigen::VectorXd>& g,
                                           const Eigen::Ref<const Eigen::VectorXd>& tau_min,
                                           const Eigen::Ref<const Eigen::VectorXd>& tau_max, ActuationMethod method,
                                           const ConversionBackend& backend) {
  CheckLegArguments(J, g, tau_min, tau_max);
  ActuationPolytope result;
  result.method = method;
  const Eigen::Index n = J.cols();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const bool full_rank = n >= 3 && sigma[2] > kRelativeRankTolerance * sigma[0];
  result.condition_number = full_rank ? sigma[0] / sigma[2] : std::numeric_limits<double>::infinity();

  if (method == ActuationMethod::kHRep) {
    result.status = ActuationStatus::kOk;
    result.polytope = backend.ToVRepresentation(ActuationHRepresentation(J, g, tau_min, tau_max));
    return result;
  }
  std::ostringstream why;
  if (!full_rank) {
    why << ToString(method) << " needs a 3×n Jacobian of rank 3 (n = " << n << ", singular values "
        << sigma.transpose() << "); the polytope is unbounded along ker Jᵀ: use hrep";
  } else if (method == ActuationMethod::kVertexMapping && n != 3) {
    why << "vertex_mapping needs n = 3 joints (n = " << n << "); use chiacchio or hrep";
  }
  if (!why.str().empty()) {
    result.status = ActuationStatus::kNotApplicable;
    result.message = why.str();
    return result;
  }
  if (method != ActuationMethod::kChiacchio && result.condition_number > kMaxConditionNumber) {
    why << ToString(method) << ": the Jacobian's condition number " << result.condition_number << " exceeds "
        << kMaxConditionNumber << " (the leg is at a singularity); use chiacchio or hrep";
    result.status = ActuationStatus::kIllConditioned;
    result.message = why.str();
    return result;
  }
  Eigen::MatrixXd points;
  switch (method) {
    case ActuationMethod::kVertexMapping:
      points = MapTorqueBoxVertices(J.transpose().partialPivLu().inverse(), g, tau_min, tau_max);
      break;
    case ActuationMethod::kPseudoInverse:
      // (Jᵀ)⁺ = (J Jᵀ)⁻¹ J for J of full row rank.
      points = MapTorqueBoxVertices((J * J.transpose()).ldlt().solve(J), g, tau_min, tau_max);
      break;
    case ActuationMethod::kChiacchio:
      points = ChiacchioVertices(ActuationHRepresentation(J, g, tau_min, tau_max));
      break;
    case ActuationMethod::kHRep: break;
  }
  result.status = ActuationStatus::kOk;
  result.polytope = backend.ToHRepresentation(VPolytope(std::move(points)));
  return result;
}

}  // namespace actpoly
