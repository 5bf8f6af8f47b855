#include "actpoly/geometry/interior.h"

#include <algorithm>

#include "actpoly/geometry/internal/validation.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly {

InscribedBall LargestInscribedBall(const HPolytope& P) {
  const Eigen::Index n = P.ambient_dimension();
  const Eigen::Index m = P.num_inequalities();
  Eigen::MatrixXd A(m + 1, n + 1);
  A << P.A(), Eigen::VectorXd::Ones(m), Eigen::RowVectorXd::Unit(n + 1, n);
  Eigen::VectorXd b(m + 1);
  b << P.b(), std::max(1.0, DataScale(P.b()));
  const LinearProgramResult lp = SolveLinearProgram(Eigen::VectorXd::Unit(n + 1, n), A, b, Eigen::MatrixXd(0, n + 1),
                                                    Eigen::VectorXd(0), kRelativeLpTolerance);
  InscribedBall ball;
  ball.status = lp.status;
  if (lp.status == LpStatus::kOptimal) {
    ball.centre = lp.x.head(n);
    ball.radius = lp.x(n);
  }
  return ball;
}

std::vector<int> ImplicitEqualities(const HPolytope& P, double tol) {
  internal::CheckTolerance("tol", tol);
  std::vector<int> rows;
  for (int i = 0; i < P.num_inequalities(); ++i) {
    const LinearProgramResult lp =
        SolveLinearProgram(-P.A().row(i).transpose(), P.A(), P.b(), P.C(), P.d(), kRelativeLpTolerance);
    if (lp.status == LpStatus::kOptimal && P.b()(i) + lp.value <= tol) rows.push_back(i);
  }
  return rows;
}

}  // namespace actpoly
