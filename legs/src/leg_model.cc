#include "actpoly/legs/leg_model.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "actpoly/geometry/internal/validation.h"

namespace actpoly {

LegModel::LegModel(std::string name, Eigen::VectorXd q_min, Eigen::VectorXd q_max, Eigen::VectorXd tau_min,
                   Eigen::VectorXd tau_max, Eigen::VectorXd qd_max)
    : name_(std::move(name)),
      q_min_(std::move(q_min)),
      q_max_(std::move(q_max)),
      tau_min_(std::move(tau_min)),
      tau_max_(std::move(tau_max)),
      qd_max_(std::move(qd_max)) {
  const Eigen::Index n = q_min_.size();
  if (qd_max_.size() == 0) qd_max_ = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  if (n < 1 || q_max_.size() != n || tau_min_.size() != n || tau_max_.size() != n || qd_max_.size() != n) {
    std::ostringstream message;
    message << "leg '" << name_ << "': q_min, q_max, tau_min, tau_max, qd_max must have one entry per joint (sizes "
            << q_min_.size() << ", " << q_max_.size() << ", " << tau_min_.size() << ", " << tau_max_.size() << ", "
            << qd_max_.size() << ")";
    throw std::invalid_argument(message.str());
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    if (qd_max_[j] > 0.0) continue;  // also refuses NaN
    std::ostringstream message;
    message << "leg '" << name_ << "': qd_max[" << j << "] = " << qd_max_[j] << " rad/s must be > 0 (∞ for none)";
    throw std::invalid_argument(message.str());
  }
  internal::CheckFinite("tau_min", tau_min_);
  internal::CheckFinite("tau_max", tau_max_);
  internal::CheckOrdered("q_min", q_min_, "q_max", q_max_);
  internal::CheckOrdered("tau_min", tau_min_, "tau_max", tau_max_);
}

LegKinematics LegModel::MakeKinematics() const {
  LegKinematics out;
  out.J_WF.setZero(3, num_joints());
  out.g.setZero(num_joints());
  out.workspace = DoMakeWorkspace();
  return out;
}

void LegModel::Compute(const Eigen::Ref<const Eigen::VectorXd>& q, LegKinematics& out,
                       const Eigen::Vector3d& gravity) const {
  if (q.size() != num_joints()) {
    std::ostringstream message;
    message << "leg '" << name_ << "': q has " << q.size() << " entries, the leg has " << num_joints() << " joints";
    throw std::invalid_argument(message.str());
  }
  internal::CheckFinite("q", q);
  internal::CheckFinite("gravity", gravity);
  if (out.J_WF.cols() != num_joints() || out.g.size() != num_joints()) {
    throw std::invalid_argument("leg '" + name_ + "': the LegKinematics was not made by this leg's MakeKinematics()");
  }
  DoCompute(q, out);
  DoGravityTorques(q, gravity, out);
}

void LegModel::DoGravityTorques(const Eigen::Ref<const Eigen::VectorXd>&, const Eigen::Vector3d&,
                                LegKinematics& out) const {
  out.g.setZero();
}

std::shared_ptr<const LegModel> LegModel::WithTorqueLimits(const Eigen::VectorXd& tau_min,
                                                           const Eigen::VectorXd& tau_max) const {
  try {
    internal::CheckSize("tau_min", tau_min.rows(), tau_min.cols(), num_joints(), 1);
    internal::CheckSize("tau_max", tau_max.rows(), tau_max.cols(), num_joints(), 1);
    internal::CheckFinite("tau_min", tau_min);
    internal::CheckFinite("tau_max", tau_max);
    internal::CheckOrdered("tau_min", tau_min, "tau_max", tau_max);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("leg '" + name_ + "': " + e.what());
  }
  std::unique_ptr<LegModel> copy = DoClone();
  copy->tau_min_ = tau_min;
  copy->tau_max_ = tau_max;
  return copy;
}

void LegModel::ComputeDynamics(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
                               const Eigen::Ref<const Eigen::VectorXd>& qdd, const Eigen::Vector3d& gravity,
                               LegKinematics& out) const {
  const auto check = [&](const char* label, const Eigen::Ref<const Eigen::VectorXd>& v) {
    if (v.size() != num_joints()) {
      std::ostringstream message;
      message << "leg '" << name_ << "': " << label << " has " << v.size() << " entries, the leg has " << num_joints()
              << " joints";
      throw std::invalid_argument(message.str());
    }
    internal::CheckFinite(label, v);
  };
  check("qd", qd);
  check("qdd", qdd);
  Compute(q, out, gravity);
  if (qd.isZero(0.0) && qdd.isZero(0.0)) {
    out.h = out.g;
    return;
  }
  if (!has_inertia()) {
    throw std::invalid_argument("leg '" + name_ +
                                "': the model has no link inertias, so only q̇ = q̈ = 0 (static) is known; a URDF "
                                "with the links' masses and inertias gives M(q) and c(q, q̇)");
  }
  out.h = DoInertialTorques(q, qd, qdd, out) + out.g;
}

Eigen::VectorXd LegModel::DoInertialTorques(const Eigen::Ref<const Eigen::VectorXd>&,
                                            const Eigen::Ref<const Eigen::VectorXd>&,
                                            const Eigen::Ref<const Eigen::VectorXd>&, LegKinematics&) const {
  return Eigen::VectorXd::Zero(num_joints());
}

IkResult LegModel::InverseKinematics(const Eigen::Vector3d& p_WF, const Eigen::VectorXd* seed) const {
  internal::CheckFinite("p_WF", p_WF);
  if (seed) {
    internal::CheckSize("seed", seed->rows(), seed->cols(), num_joints(), 1);
    internal::CheckFinite("seed", *seed);
  }
  return DoInverseKinematics(p_WF, seed);
}

std::string LegModel::SpeedLimitViolation(const Eigen::Ref<const Eigen::VectorXd>& qd,
                                          const std::vector<std::string>& joint_names) const {
  internal::CheckSize("qd", qd.rows(), qd.cols(), num_joints(), 1);
  for (Eigen::Index j = 0; j < qd.size(); ++j) {
    if (!(std::abs(qd[j]) > qd_max_[j])) continue;
    std::ostringstream message;
    message << "joint " << j;
    if (static_cast<std::size_t>(j) < joint_names.size()) message << " (" << joint_names[j] << ")";
    message << " turns at " << qd[j] << " rad/s, beyond its speed limit of " << qd_max_[j] << " rad/s";
    return message.str();
  }
  return "";
}

Eigen::Matrix3Xd LegModel::LinkPoints(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  LegKinematics kinematics = MakeKinematics();
  Compute(q, kinematics);
  const Eigen::Matrix3Xd joints = DoJointPoints(q);
  Eigen::Matrix3Xd points(3, joints.cols() + 1);
  points << joints, kinematics.p_WF;
  return points;
}

Eigen::Matrix3Xd LegModel::DoJointPoints(const Eigen::Ref<const Eigen::VectorXd>&) const {
  return Eigen::Matrix3Xd(3, 0);
}

bool LegModel::WithinJointLimits(const Eigen::Ref<const Eigen::VectorXd>& q, double tol) const {
  return q.size() == num_joints() && (q.array() >= q_min_.array() - tol).all() &&
         (q.array() <= q_max_.array() + tol).all();
}

}  // namespace actpoly
