#include "actpoly/geometry/interior.h"
#include "conversion_steps.h"

namespace actpoly::internal {
namespace {

// Whether `columns` lists all n columns in order.
bool AllOf(const std::vector<int>& columns, Eigen::Index n) {
  return static_cast<Eigen::Index>(columns.size()) == n && (columns.empty() || columns.back() == static_cast<int>(n) - 1);
}

}  // namespace

std::optional<HPolytope> WithImplicitEqualities(const HPolytope& P, const PointedReduction& reduction, double tol,
                                                bool& empty) {
  const bool reduce = reduction.reduced;
  const HPolytope pointed(reduce ? reduction.A_y : P.A(), reduce ? reduction.b_y : P.b());
  const InscribedBall ball = LargestInscribedBall(pointed);
  empty = ball.status == LpStatus::kOptimal && ball.radius < -tol;
  if (empty || !(ball.status == LpStatus::kOptimal && ball.radius <= tol)) return std::nullopt;
  const std::vector<int> implicit = ImplicitEqualities(pointed, tol);
  if (implicit.empty()) return std::nullopt;
  std::vector<bool> is_implicit(P.num_inequalities(), false);
  for (const int i : implicit) is_implicit[reduce ? reduction.rows[i] : i] = true;
  std::vector<int> inequalities;
  std::vector<int> equalities;
  for (int i = 0; i < P.num_inequalities(); ++i) (is_implicit[i] ? equalities : inequalities).push_back(i);
  Eigen::MatrixXd C(P.num_equalities() + static_cast<Eigen::Index>(equalities.size()), P.ambient_dimension());
  C << P.C(), P.A()(equalities, Eigen::all);
  Eigen::VectorXd d(C.rows());
  d << P.d(), P.b()(equalities);
  return HPolytope(P.A()(inequalities, Eigen::all), P.b()(inequalities), C, d);
}

std::pair<Eigen::MatrixXd, Eigen::MatrixXd> LiftGenerators(const PointedReduction& reduction, Eigen::MatrixXd Py,
                                                           Eigen::MatrixXd Ry, CanonicalForm& form, int dimension) {
  Eigen::MatrixXd vertices =
      AllOf(form.vertex_columns, Py.cols()) ? std::move(Py) : Eigen::MatrixXd(Py(Eigen::all, form.vertex_columns));
  const Eigen::Index lines = reduction.L.cols();
  Eigen::MatrixXd rays(dimension, static_cast<Eigen::Index>(form.ray_columns.size()) + 2 * lines);
  if (reduction.reduced) {
    const Eigen::MatrixXd NQ = reduction.N * reduction.Q;
    vertices = (NQ * vertices).colwise() + reduction.x0;
    rays << NQ * Ry(Eigen::all, form.ray_columns), reduction.N * reduction.L, -reduction.N * reduction.L;
    for (int& f : form.facet_rows) f = reduction.rows[f];
  } else if (AllOf(form.ray_columns, Ry.cols())) {
    rays = std::move(Ry);
  } else {
    rays = Ry(Eigen::all, form.ray_columns);
  }
  return {std::move(vertices), std::move(rays)};
}

}  // namespace actpoly::internal
