#include "actpoly/wrench/friction_cone.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace actpoly {

std::string_view ToString(ConeApproximation approximation) {
  return approximation == ConeApproximation::kInner ? "inner" : "outer";
}

ConeApproximation ParseConeApproximation(std::string_view name) {
  if (name == "inner") return ConeApproximation::kInner;
  if (name == "outer") return ConeApproximation::kOuter;
  throw std::invalid_argument("unknown friction cone approximation '" + std::string(name) + "' (known: inner, outer)");
}

void FrictionCone::Validate() const {
  const bool normal_ok = normal.allFinite() && normal.cwiseAbs().maxCoeff() != 0.0;
  const bool mu_ok = std::isfinite(mu) && mu > 0.0 && mu <= kMaxMu;
  const bool edges_ok = edges >= 3 && edges <= kMaxEdges;
  const bool f_min_ok = std::isfinite(f_min) && f_min >= 0.0;
  const bool f_max_ok = !std::isnan(f_max) && f_max >= f_min;
  if (normal_ok && mu_ok && edges_ok && f_min_ok && f_max_ok) return;
  std::ostringstream message;
  if (!normal_ok) {
    message << "friction cone normal = (" << normal.transpose() << ") must be finite and non-zero";
  } else if (!mu_ok) {
    message << "friction coefficient mu = " << mu << " must be in (0, " << kMaxMu << "]";
  } else if (!edges_ok) {
    message << "friction cone edges = " << edges << " must be in [3, " << kMaxEdges << "]";
  } else if (!f_min_ok) {
    message << "friction cone f_min = " << f_min << " N must be finite and non-negative";
  } else {
    message << "friction cone f_max = " << f_max << " N must be at least f_min = " << f_min << " N";
  }
  throw std::invalid_argument(message.str());
}

Eigen::Matrix3d FrictionCone::Frame() const {
  Validate();
  // Scaled first, so that a normal like (1e200, 0, 1e200) does not overflow
  // its norm.
  const Eigen::Vector3d n = (normal / normal.cwiseAbs().maxCoeff()).normalized();
  Eigen::Vector3d t1 = Eigen::Vector3d::UnitX() - n.x() * n;
  // n ∥ e_x: e_x − (e_x·n)n vanishes; use e_y.
  if (t1.norm() < 1e-12) t1 = Eigen::Vector3d::UnitY() - n.y() * n;
  t1.normalize();
  Eigen::Matrix3d frame;
  frame << n, t1, n.cross(t1);
  return frame;
}

double FrictionCone::face_mu() const {
  return approximation == ConeApproximation::kInner ? mu * std::cos(std::numbers::pi / edges) : mu;
}

HPolytope FrictionCone::ToHPolytope() const {
  const Eigen::Matrix3d frame = Frame();
  const Eigen::Vector3d n = frame.col(0);
  const bool lower = f_min > 0.0, upper = std::isfinite(f_max);
  Eigen::MatrixXd A(edges + lower + upper, 3);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(A.rows());
  const double mu_face = face_mu();
  for (int j = 0; j < edges; ++j) {
    const double theta = 2.0 * std::numbers::pi * j / edges;
    const Eigen::Vector3d u = std::cos(theta) * frame.col(1) + std::sin(theta) * frame.col(2);
    A.row(j) = (u - mu_face * n).transpose();
  }
  int row = edges;
  if (lower) {
    A.row(row) = -n.transpose();
    b[row++] = -f_min;
  }
  if (upper) {
    A.row(row) = n.transpose();
    b[row++] = f_max;
  }
  return HPolytope(std::move(A), std::move(b));
}

Eigen::Matrix3Xd FrictionCone::EdgeRays() const {
  const Eigen::Matrix3d frame = Frame();
  const double edge_mu = face_mu() / std::cos(std::numbers::pi / edges);
  Eigen::Matrix3Xd rays(3, edges);
  for (int j = 0; j < edges; ++j) {
    const double phi = 2.0 * std::numbers::pi * (j + 0.5) / edges;
    rays.col(j) = (frame.col(0) + edge_mu * (std::cos(phi) * frame.col(1) + std::sin(phi) * frame.col(2))).normalized();
  }
  return rays;
}

}  // namespace actpoly
