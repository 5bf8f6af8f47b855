#include "actpoly/geometry/affine_hull.h"
#include "actpoly/geometry/demand.h"
#include "actpoly/geometry/tolerances.h"
#include "conversion_steps.h"

namespace actpoly::internal {
namespace {

// Whether some row is tight at every generator. dim = k − rank(implicit
// equalities), so without one the set is full-dimensional.
bool HasImplicitEquality(const Eigen::MatrixXd& A_y, const Eigen::VectorXd& b_y, const Eigen::MatrixXd& Py,
                         const Eigen::MatrixXd& Ry, double tol) {
  const Eigen::MatrixXd point_slack = (-A_y.lazyProduct(Py)).colwise() + b_y;
  const Eigen::MatrixXd ray_slack = -A_y.lazyProduct(Ry);
  for (Eigen::Index i = 0; i < A_y.rows(); ++i) {
    if (point_slack.row(i).cwiseAbs().maxCoeff() <= tol &&
        (Ry.cols() == 0 || ray_slack.row(i).cwiseAbs().maxCoeff() <= kRelativeIncidenceTolerance)) {
      return true;
    }
  }
  return false;
}

// The canonical form within the affine hull of the generators, the facet
// rows indexed into A_y.
CanonicalForm CanonicaliseInHull(const Eigen::MatrixXd& A_y, const Eigen::VectorXd& b_y, const Eigen::MatrixXd& Py,
                                 const Eigen::MatrixXd& Ry, double tol) {
  const AffineHull hull = ComputeAffineHull(VPolytope(Py, Ry), kRelativeRankTolerance);
  CanonicalForm form;
  if (hull.dimension() == 0) {
    form.vertex_columns = {0};
    return form;
  }
  Eigen::MatrixXd A_w = A_y * hull.basis;
  Eigen::VectorXd b_w = b_y - A_y * hull.point;
  std::vector<int> kept = Iota(A_w.rows());
  NormaliseRows(A_w, b_w, kept, kRelativeRankTolerance);
  const Eigen::MatrixXd Pw = hull.basis.transpose() * (Py.colwise() - hull.point);
  const Eigen::MatrixXd Rw = NormaliseColumns(hull.basis.transpose() * Ry);
  form = Canonicalise(A_w, b_w, Pw, Rw, tol);
  for (int& f : form.facet_rows) f = kept[f];
  return form;
}

}  // namespace

CanonicalForm CanonicaliseGenerators(const Eigen::MatrixXd& A_y, const Eigen::VectorXd& b_y, const Eigen::MatrixXd& Py,
                                     const Eigen::MatrixXd& Ry, std::unique_ptr<CanonicalForm> core_form, double tol,
                                     bool& lower_dimensional) {
  // A core that returns its form has checked full dimension on its own incidence.
  if (!core_form && HasImplicitEquality(A_y, b_y, Py, Ry, tol)) {
    lower_dimensional = true;
    return CanonicaliseInHull(A_y, b_y, Py, Ry, tol);
  }
  CanonicalForm form = core_form ? std::move(*core_form) : Canonicalise(A_y, b_y, Py, Ry, tol);
  ACTPOLY_DEMAND(form.incidence.num_facets() == static_cast<int>(form.facet_rows.size()));
  return form;
}

}  // namespace actpoly::internal
