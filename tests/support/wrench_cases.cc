#include "wrench_cases.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "actpoly/legs/hyq.h"
#include "actpoly/wrench/actuation_polytope.h"
#include "actpoly/wrench/robot_stance.h"

namespace actpoly::testing {
namespace {

const Robot& DefaultHyQ() {
  static const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  return hyq;
}

}  // namespace

Contact RandomContact(int index, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0), entry(-0.4, 0.4);
  const double sx = index % 2 ? -1.0 : 1.0, sy = index / 2 % 2 ? -1.0 : 1.0;
  Contact c;
  c.name = "leg" + std::to_string(index);
  c.p_WC << sx * (0.2 + 0.2 * unit(rng)), sy * (0.1 + 0.2 * unit(rng)), -0.45 - 0.1 * unit(rng);
  Eigen::Matrix3d J;
  for (Eigen::Index i = 0; i < 9; ++i) J.data()[i] = entry(rng);
  J(2, 1) += 0.35;  // keep the leg away from singular configurations
  const Eigen::Vector3d limit(30 + 70 * unit(rng), 60 + 90 * unit(rng), 60 + 90 * unit(rng));
  // A leg weight inside the limits: the set need not contain 0.
  const Eigen::Vector3d g =
      (2 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).array() - 1).matrix().cwiseProduct(0.3 * limit);
  c.actuation = ActuationHRepresentation(J, g, -limit, limit);
  c.friction.normal << 0.4 * (unit(rng) - 0.5), 0.4 * (unit(rng) - 0.5), 1.0;
  c.friction.mu = 0.3 + 0.9 * unit(rng);
  c.friction.edges = 3 + static_cast<int>(4 * unit(rng));
  c.friction.approximation = unit(rng) < 0.5 ? ConeApproximation::kInner : ConeApproximation::kOuter;
  return c;
}

Stance RandomQuadrupedStance(int legs, std::uint64_t seed, const ConversionBackend& backend) {
  std::mt19937_64 rng(seed);
  std::vector<Contact> contacts;
  for (int i = 0; i < legs; ++i) contacts.push_back(RandomContact(i, rng));
  return Stance(contacts, Eigen::Vector3d::Zero(), backend);
}

Stance MirroredQuadrupedStance(int legs, std::uint64_t seed, const ConversionBackend& backend) {
  std::mt19937_64 rng(seed);
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();
  std::vector<Contact> contacts;
  for (int i = 0; i < 2; ++i) {
    Contact left = RandomContact(i, rng);
    left.friction.normal.y() = 0.0;  // the cone's frame is then its own mirror image
    // {f : A f ≤ b} mirrored is {f : A M f ≤ b}, M = M⁻¹.
    Contact right = left;
    right.name += "_mirrored";
    right.p_WC = mirror * left.p_WC;
    right.actuation =
        HPolytope(left.actuation.A() * mirror, left.actuation.b(), left.actuation.C() * mirror, left.actuation.d());
    contacts.push_back(left);
    contacts.push_back(right);
  }
  contacts.resize(legs);
  return Stance(contacts, Eigen::Vector3d::Zero(), backend);
}

std::shared_ptr<CallbackLeg> HyQThroughCallbacks(HyQLegName name) {
  auto hyq = std::make_shared<HyQLeg>(name, HyQDefaultTorqueLimits());
  auto position = [hyq](const Eigen::VectorXd& q) -> Eigen::Vector3d {
    LegKinematics k = hyq->MakeKinematics();
    hyq->Compute(q, k);
    return k.p_WF;
  };
  auto jacobian = [hyq](const Eigen::VectorXd& q) -> Eigen::MatrixXd {
    LegKinematics k = hyq->MakeKinematics();
    hyq->Compute(q, k);
    return k.J_WF;
  };
  return std::make_shared<CallbackLeg>(std::string(ToString(name)), position, jacobian, hyq->q_min(), hyq->q_max(),
                                       hyq->tau_min(), hyq->tau_max());
}

VPolytope VertexSums(const Stance& stance, Conversion ContactSets::*set) {
  Eigen::MatrixXd points = Eigen::MatrixXd::Zero(6, 1);
  for (int i = 0; i < stance.num_contacts(); ++i) {
    const Eigen::MatrixXd mapped = stance.G(i) * (stance.contacts()[i].*set).v_rep->vertices();
    Eigen::MatrixXd next(6, points.cols() * mapped.cols());
    for (Eigen::Index a = 0; a < points.cols(); ++a) {
      for (Eigen::Index c = 0; c < mapped.cols(); ++c) next.col(a * mapped.cols() + c) = points.col(a) + mapped.col(c);
    }
    points = std::move(next);
  }
  return VPolytope(std::move(points));
}

std::vector<Eigen::Vector3d> HyQFeet() {
  return {{0.32, 0.21, -0.5}, {0.3, -0.2, -0.52}, {-0.31, 0.2, -0.49}, {-0.3, -0.22, -0.51}};
}

Stance HyQStance(int legs, const ConversionBackend& backend, const FrictionCone& friction) {
  const char* names[] = {"LF", "RF", "LH", "RH"};
  std::vector<FootContact> feet;
  for (int i = 0; i < legs; ++i) feet.push_back({names[i], HyQFeet()[i], std::nullopt});
  return Stance(Contacts(MakeRobotContacts(DefaultHyQ(), feet, friction, kDefaultGravity)), Eigen::Vector3d::Zero(),
                backend);
}

Stance HyQSymmetricStance(const ConversionBackend& backend) {
  const std::vector<FootContact> feet = {{"LF", {0.35, 0.25, -0.55}, std::nullopt},
                                         {"RF", {0.35, -0.25, -0.55}, std::nullopt},
                                         {"LH", {-0.35, 0.25, -0.55}, std::nullopt},
                                         {"RH", {-0.35, -0.25, -0.55}, std::nullopt}};
  return Stance(Contacts(MakeRobotContacts(DefaultHyQ(), feet, FrictionCone{}, kDefaultGravity)),
                Eigen::Vector3d::Zero(), backend);
}

Stance NearSymmetricHyQStance(const NearSymmetry& near, std::uint64_t seed, const ConversionBackend& backend) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> sign(-1.0, 1.0);
  const char* names[] = {"LF", "RF", "LH", "RH"};
  std::vector<Eigen::Vector3d> p = {
      {0.35, 0.25, -0.55}, {0.35, -0.25, -0.55}, {-0.35, 0.25, -0.55}, {-0.35, -0.25, -0.55}};
  if (near.collinear_gap > 0.0) {
    p[0] = {0.40, 0.0, -0.55}, p[1] = {0.25, near.collinear_gap, -0.55}, p[2] = {-0.35, 0.0, -0.55};
  }
  if (near.coincident_gap > 0.0) p[0] = {0.35, 0.0, -0.55}, p[1] = {0.35, -near.coincident_gap, -0.55};
  const Robot& hyq = DefaultHyQ();
  const Eigen::Vector3d limits =
      near.uniform_torque > 0.0 ? Eigen::Vector3d::Constant(near.uniform_torque) : HyQDefaultTorqueLimits();
  std::vector<FootContact> feet;
  for (int i = 0; i < 4; ++i) {
    const LegModel& leg = hyq.leg(names[i]);
    Eigen::Vector3d foot = p[i];
    for (int c = 0; c < 3; ++c) foot[c] += near.foot_shift * sign(rng);
    if (near.joint_shift > 0.0 || near.joint_decimals >= 0) {
      const IkResult ik = leg.InverseKinematics(foot);
      if (!ik.ok()) throw std::invalid_argument("NearSymmetricHyQStance: " + ik.message);
      Eigen::VectorXd q = ik.q;
      for (int j = 0; j < 3; ++j) q[j] += near.joint_shift * sign(rng);
      if (near.joint_decimals >= 0 && i == 0) {
        const double scale = std::pow(10.0, near.joint_decimals);
        q = (q * scale).array().round().matrix() / scale;
      }
      LegKinematics kinematics = leg.MakeKinematics();
      leg.Compute(q, kinematics);
      foot = kinematics.p_WF;
    }
    FrictionCone cone;
    const Eigen::Vector3d axis(sign(rng), sign(rng), 0.0);
    cone.normal =
        Eigen::AngleAxisd(near.normal_tilt * std::abs(sign(rng)), axis.normalized()) * Eigen::Vector3d::UnitZ();
    cone.mu *= 1.0 + near.mu_spread * sign(rng);
    FootContact contact(names[i], foot, cone);
    Eigen::Vector3d limit = limits;
    for (int j = 0; j < 3; ++j) limit[j] *= 1.0 + near.torque_spread * sign(rng);
    contact.tau_min = -limit;
    contact.tau_max = limit;
    feet.push_back(contact);
  }
  return Stance(Contacts(MakeRobotContacts(hyq, feet, FrictionCone{}, kDefaultGravity)), Eigen::Vector3d::Zero(),
                backend);
}

}  // namespace actpoly::testing
