#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "actpoly/backends/backend.h"
#include "actpoly/wrench/friction_cone.h"

namespace actpoly {

/** The 6×3 map from a contact force at p_WC to the wrench about p_WO:
 * G = [I₃ ; [p_WC − p_WO]×], so G f = [f ; (p_WC − p_WO) × f]. */
Eigen::Matrix<double, 6, 3> WrenchMap(const Eigen::Vector3d& p_WC, const Eigen::Vector3d& p_WO);

/** One active contact as the user describes it: where the foot is (W, m),
 * the force polytope P its motors allow (N; an H-rep, possibly unbounded),
 * and its friction cone. */
struct Contact {
  std::string name;
  Eigen::Vector3d p_WC = Eigen::Vector3d::Zero();
  HPolytope actuation = HPolytope::MakeEmpty(3);
  FrictionCone friction;
};

/** A box lower ≤ f ≤ upper (N). */
struct ForceBox {
  Eigen::Vector3d lower, upper;
};

/** The bounding box of P when its H-rep is a non-empty parallelepiped —
 * six rows in three exactly opposite pairs (as ActuationHRepresentation
 * writes a three-joint leg's), their normals N with ‖N‖_F‖N⁻¹‖_F ≤ 1e8 (away
 * from a singularity) — from the rows alone: centre N⁻¹s_c and half-widths
 * |N⁻¹| s_h for N f within s_c ± s_h, padded by kRelativeBoxPadding.
 * std::nullopt for any other H-rep. */
std::optional<ForceBox> ParallelepipedBox(const HPolytope& P);

/** @throws std::invalid_argument for a non-finite position, an invalid
 * friction cone or a P not in R³, naming the contact. */
void ValidateContact(const Contact& contact);

/** A contact's rows, from its description alone: its friction cone's H-rep
 * C and every limit P ∩ C (ContactSets::limits: P's rows, then C's).
 * @throws std::invalid_argument as ValidateContact. */
struct ContactRows {
  HPolytope cone;
  HPolytope limits;
};
ContactRows MakeContactRows(const Contact& contact);

/** A contact's sets, both representations each: the actuation polytope P,
 * the friction cone C (H-rep and edge rays) and the feasible contact forces
 * F = P ∩ C. */
struct ContactSets {
  std::string name;
  Eigen::Vector3d p_WC;
  FrictionCone friction;
  Conversion actuation;         ///< P
  Conversion feasible;          ///< F = P ∩ C; status kEmpty when the leg cannot push within its limits
  HPolytope cone;               ///< C
  Eigen::Matrix3Xd cone_edges;  ///< the edge rays of C (unit columns)
  /** Every limit of the contact as unit rows: P's rows as given (the torque
   * limits) and C's (the friction faces, the normal-force bounds), redundant
   * ones kept. A margin measured against these changes continuously with
   * the stance; against F's irredundant rows it would jump where a limit
   * turns redundant. */
  HPolytope limits;
  /** The box the lifted LP keeps f in: P's bounding box (ParallelepipedBox
   * when it applies, else from P's vertices); F's when P is unbounded ({0}
   * when F is then empty, ±∞ when F is unbounded too). It contains F, so it
   * cuts off no force that keeps every limit: it matters only to a negative
   * margin. */
  ForceBox box;
};

/**
 * A stance: the active contacts and the reference point O about which
 * moments are taken (docs/design.md §1). Constructing it converts every P and F
 * with the named backend, once.
 */
class Stance {
 public:
  /** @throws std::invalid_argument for no contacts, a non-finite position or
   * p_WO, an invalid friction cone (naming the contact), or an actuation
   * polytope not in R³. */
  Stance(const std::vector<Contact>& contacts, const Eigen::Vector3d& p_WO, const ConversionBackend& backend);

  int num_contacts() const { return static_cast<int>(contacts_.size()); }
  const std::vector<ContactSets>& contacts() const { return contacts_; }
  const Eigen::Vector3d& p_WO() const { return p_WO_; }
  /** G_i of contact i. */
  Eigen::Matrix<double, 6, 3> G(int i) const { return WrenchMap(contacts_.at(i).p_WC, p_WO_); }

  /** The names of the contacts whose F is empty (their FWP is then empty). */
  std::vector<std::string> EmptyContacts() const;

 private:
  std::vector<ContactSets> contacts_;
  Eigen::Vector3d p_WO_;
};

}  // namespace actpoly
