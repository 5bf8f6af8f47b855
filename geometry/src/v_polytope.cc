#include "actpoly/geometry/v_polytope.h"

#include <sstream>
#include <stdexcept>

#include "actpoly/geometry/internal/validation.h"
#include "actpoly/geometry/linear_program.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly {

VPolytope::VPolytope(Eigen::MatrixXd vertices) : VPolytope(std::move(vertices), Eigen::MatrixXd()) {}

VPolytope::VPolytope(Eigen::MatrixXd vertices, Eigen::MatrixXd rays)
    : ConvexSet(static_cast<int>(vertices.rows())), vertices_(std::move(vertices)), rays_(std::move(rays)) {
  if (rays_.size() == 0 && rays_.rows() == 0) rays_.resize(vertices_.rows(), 0);  // no rays
  internal::CheckSize("rays", rays_.rows(), rays_.cols(), vertices_.rows(), -1);
  internal::CheckFinite("vertices", vertices_);
  internal::CheckFinite("rays", rays_);
  if (vertices_.cols() == 0 && rays_.cols() > 0) {
    throw std::invalid_argument("rays given without any point: conv(∅) + cone(R) is empty; pass a point such as 0");
  }
  for (Eigen::Index j = 0; j < rays_.cols(); ++j) {
    const double norm = rays_.col(j).norm();
    if (!(norm > 0.0)) {
      std::ostringstream message;
      message << "rays column " << j << " is zero";
      throw std::invalid_argument(message.str());
    }
    rays_.col(j) /= norm;
  }
}

VPolytope VPolytope::MakeEmpty(int ambient_dimension) { return VPolytope(Eigen::MatrixXd(ambient_dimension, 0)); }

bool VPolytope::DoContains(const Eigen::Ref<const Eigen::VectorXd>& x, double tol) const {
  if (vertices_.cols() == 0) return false;
  // Feasibility of  ‖V λ + R μ − x‖∞ ≤ tol,  Σλ = 1,  λ, μ ≥ 0.
  const Eigen::Index d = vertices_.rows();
  const Eigen::Index n = vertices_.cols();
  const Eigen::Index r = rays_.cols();
  const Eigen::Index vars = n + r;
  Eigen::MatrixXd G(d, vars);
  G << vertices_, rays_;
  Eigen::MatrixXd A(2 * d + vars, vars);
  A << G, -G, -Eigen::MatrixXd::Identity(vars, vars);
  Eigen::VectorXd b(A.rows());
  b << x.array() + tol, -(x.array() - tol), Eigen::VectorXd::Zero(vars);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(1, vars);
  C.leftCols(n).setOnes();
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(1);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(vars);
  return SolveLinearProgram(zero, A, b, C, one, kRelativeLpTolerance).status != LpStatus::kInfeasible;
}

SupportResult VPolytope::DoSupport(const Eigen::Ref<const Eigen::VectorXd>& u) const {
  SupportResult result;
  if (vertices_.cols() == 0) return result;
  if (rays_.cols() > 0 && (u.transpose() * rays_).maxCoeff() > 0.0) {
    result.status = SupportStatus::kUnbounded;
    return result;
  }
  Eigen::Index best = 0;
  result.value = (u.transpose() * vertices_).maxCoeff(&best);
  result.point = vertices_.col(best);
  result.status = SupportStatus::kFinite;
  return result;
}

}  // namespace actpoly
