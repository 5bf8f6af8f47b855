#include "actpoly/wrench/binding_limits.h"

#include <algorithm>
#include <cmath>

#include "actpoly/geometry/internal/validation.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly {
namespace {

// Whether row a (unit) of an H-rep is one of the rows of Q (unit rows).
bool IsRowOf(const Eigen::Ref<const Eigen::RowVector3d>& a, double b, const HPolytope& Q, double tol) {
  for (int j = 0; j < Q.num_inequalities(); ++j) {
    if ((Q.A().row(j) - a).norm() <= kUnitNormalTolerance && std::abs(Q.b()[j] - b) <= tol) return true;
  }
  return false;
}

}  // namespace

std::vector<BindingLimits> BindingLimitsOnFacet(const Stance& stance, const Eigen::Ref<const Wrench>& a) {
  internal::CheckFinite("a", a);
  std::vector<BindingLimits> result;
  for (int i = 0; i < stance.num_contacts(); ++i) {
    const ContactSets& c = stance.contacts()[i];
    BindingLimits limits{c.name, 0, 0};
    if (c.feasible.status != ConversionStatus::kOk) {
      result.push_back(limits);
      continue;
    }
    const Eigen::Vector3d u = stance.G(i).transpose() * a;
    const Eigen::MatrixXd& V = c.feasible.v_rep->vertices();
    const Eigen::RowVectorXd heights = u.transpose() * V;
    const double top = heights.maxCoeff();
    const double tol = kRelativeIncidenceTolerance * std::max(1.0, V.cwiseAbs().maxCoeff()) * std::max(1.0, u.norm());
    const HPolytope& F = *c.feasible.h_rep;
    const HPolytope actuation = c.actuation.h_rep ? *c.actuation.h_rep : HPolytope::MakeEmpty(3);
    for (int row = 0; row < F.num_inequalities(); ++row) {
      bool tight = true;
      for (Eigen::Index v = 0; v < V.cols() && tight; ++v) {
        if (heights[v] >= top - tol) tight = std::abs(F.b()[row] - F.A().row(row).dot(V.col(v))) <=
                                          kRelativeTightnessTolerance * (1.0 + std::abs(F.b()[row]));
      }
      if (!tight) continue;
      const double row_tol = kRelativeTightnessTolerance * (1.0 + std::abs(F.b()[row]));
      if (IsRowOf(F.A().row(row), F.b()[row], c.cone, row_tol)) {
        ++limits.friction_faces;
      } else if (IsRowOf(F.A().row(row), F.b()[row], actuation, row_tol)) {
        ++limits.torque_limits;
      }
    }
    result.push_back(limits);
  }
  return result;
}

}  // namespace actpoly
