#include "actpoly/wrench/stance.h"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "actpoly/geometry/internal/validation.h"
#include "actpoly/geometry/operations.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly {
namespace {

// ParallelepipedBox's bound on ‖N‖_F‖N⁻¹‖_F.
constexpr double kMaxParallelepipedCondition = 1e8;

}  // namespace

Eigen::Matrix<double, 6, 3> WrenchMap(const Eigen::Vector3d& p_WC, const Eigen::Vector3d& p_WO) {
  const Eigen::Vector3d r = p_WC - p_WO;
  Eigen::Matrix<double, 6, 3> G;
  G.topRows<3>().setIdentity();
  G.bottomRows<3>() << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return G;
}

std::optional<ForceBox> ParallelepipedBox(const HPolytope& P) {
  if (P.ambient_dimension() != 3 || P.num_inequalities() != 6 || P.num_equalities() != 0) return std::nullopt;
  const Eigen::MatrixXd& A = P.A();
  const Eigen::VectorXd& b = P.b();
  // Each row i < its opposite j: a_i·f ∈ [−b_j, b_i].
  Eigen::Matrix3d N;
  Eigen::Vector3d centre, half;
  int pairs = 0;
  std::array<bool, 6> used{};
  for (int i = 0; i < 6; ++i) {
    if (used[i]) continue;
    int opposite = -1;
    for (int j = i + 1; j < 6 && opposite < 0; ++j) {
      if (!used[j] && A(j, 0) == -A(i, 0) && A.row(j) == -A.row(i)) opposite = j;
    }
    if (opposite < 0 || -b[opposite] > b[i]) return std::nullopt;
    used[i] = used[opposite] = true;
    N.row(pairs) = A.row(i);
    centre[pairs] = 0.5 * (b[i] - b[opposite]);
    half[pairs] = 0.5 * (b[i] + b[opposite]);
    ++pairs;
  }
  const double det = N.determinant();
  if (!(std::abs(det) > 0.0)) return std::nullopt;
  const Eigen::Matrix3d inverse = N.inverse();
  if (!inverse.allFinite() || N.norm() * inverse.norm() > kMaxParallelepipedCondition) return std::nullopt;
  const Eigen::Vector3d middle = inverse * centre, reach = inverse.cwiseAbs() * half;
  ForceBox box{middle - reach, middle + reach};
  const double pad =
      kRelativeBoxPadding * std::max({1.0, box.lower.cwiseAbs().maxCoeff(), box.upper.cwiseAbs().maxCoeff()});
  box.lower.array() -= pad;
  box.upper.array() += pad;
  return box;
}

void ValidateContact(const Contact& c) {
  if (!c.p_WC.allFinite()) internal::CheckFinite("contact '" + c.name + "' position", c.p_WC);
  if (c.actuation.ambient_dimension() != 3) {
    throw std::invalid_argument("contact '" + c.name + "': the actuation polytope must be in R^3, not R^" +
                                std::to_string(c.actuation.ambient_dimension()));
  }
  try {
    c.friction.Validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("contact '" + c.name + "': " + e.what());
  }
}

ContactRows MakeContactRows(const Contact& c) {
  ValidateContact(c);
  HPolytope cone = c.friction.ToHPolytope();
  HPolytope limits = Intersection(c.actuation, cone);
  return ContactRows{std::move(cone), std::move(limits)};
}

namespace {

// The bounding box of a converted set, padded by kRelativeBoxPadding against
// the rounding of its vertices; nullopt when it is unbounded or failed, {0}
// when it is empty.
std::optional<ForceBox> ConvertedBox(const Conversion& set) {
  if (set.status == ConversionStatus::kEmpty) return ForceBox{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  if (set.status != ConversionStatus::kOk || !set.v_rep || set.v_rep->rays().cols() > 0 ||
      set.v_rep->num_vertices() == 0) {
    return std::nullopt;
  }
  const Eigen::MatrixXd& V = set.v_rep->vertices();
  const double pad = kRelativeBoxPadding * std::max(1.0, V.cwiseAbs().maxCoeff());
  return ForceBox{V.rowwise().minCoeff().array() - pad, V.rowwise().maxCoeff().array() + pad};
}

// ContactSets::box: P's, else F's, else unbounded.
ForceBox LiftedBox(const HPolytope& P_rows, const Conversion& P, const Conversion& F) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (std::optional<ForceBox> box = ParallelepipedBox(P_rows)) return *box;
  if (P.status != ConversionStatus::kEmpty) {
    if (std::optional<ForceBox> box = ConvertedBox(P)) return *box;
  }
  if (std::optional<ForceBox> box = ConvertedBox(F)) return *box;
  return ForceBox{Eigen::Vector3d::Constant(-kInf), Eigen::Vector3d::Constant(kInf)};
}

}  // namespace

Stance::Stance(const std::vector<Contact>& contacts, const Eigen::Vector3d& p_WO, const ConversionBackend& backend)
    : p_WO_(p_WO) {
  if (contacts.empty()) throw std::invalid_argument("a stance needs at least one contact");
  internal::CheckFinite("p_WO", p_WO);
  for (const Contact& c : contacts) {
    ContactRows rows = MakeContactRows(c);
    Conversion P = backend.ToVRepresentation(c.actuation);
    Conversion F = backend.ToVRepresentation(rows.limits);
    const ForceBox box = LiftedBox(c.actuation, P, F);
    contacts_.push_back(ContactSets{c.name, c.p_WC, c.friction, std::move(P), std::move(F), std::move(rows.cone),
                                    c.friction.EdgeRays(), std::move(rows.limits), box});
  }
}

std::vector<std::string> Stance::EmptyContacts() const {
  std::vector<std::string> names;
  for (const ContactSets& c : contacts_) {
    if (c.feasible.status == ConversionStatus::kEmpty) names.push_back(c.name);
  }
  return names;
}

}  // namespace actpoly
