#include "actpoly/legs/callback_leg.h"

#include <Eigen/Cholesky>
#include <sstream>
#include <stdexcept>

#include "actpoly/geometry/tolerances.h"

namespace actpoly {
namespace {

template <typename Derived>
void DemandCallbackResult(const Eigen::MatrixBase<Derived>& value, Eigen::Index rows, Eigen::Index cols,
                          const std::string& leg, const char* callback) {
  if (value.rows() != rows || value.cols() != cols) {
    std::ostringstream message;
    message << "leg '" << leg << "': " << callback << " returned a " << value.rows() << "×" << value.cols()
            << " result, expected " << rows << "×" << cols;
    throw std::invalid_argument(message.str());
  }
  if (!value.allFinite()) {
    throw std::invalid_argument("leg '" + leg + "': " + callback + " returned a non-finite value");
  }
}

}  // namespace

CallbackLeg::CallbackLeg(std::string name, Position foot_position, Jacobian foot_jacobian, Eigen::VectorXd q_min,
                         Eigen::VectorXd q_max, Eigen::VectorXd tau_min, Eigen::VectorXd tau_max,
                         GravityTorques gravity_torques, InertialTorques inertial_torques)
    : LegModel(std::move(name), std::move(q_min), std::move(q_max), std::move(tau_min), std::move(tau_max)),
      foot_position_(std::move(foot_position)),
      foot_jacobian_(std::move(foot_jacobian)),
      gravity_torques_(std::move(gravity_torques)),
      inertial_torques_(std::move(inertial_torques)) {
  if (!foot_position_ || !foot_jacobian_) {
    throw std::invalid_argument("leg '" + this->name() + "': foot_position and foot_jacobian must be given");
  }
  ik_seed_ = 0.5 * (this->q_min() + this->q_max());
  for (Eigen::Index i = 0; i < ik_seed_.size(); ++i) {
    if (!std::isfinite(ik_seed_[i])) ik_seed_[i] = 0.0;  // an unlimited joint starts at zero
  }
}

Eigen::VectorXd CallbackLeg::DoInertialTorques(const Eigen::Ref<const Eigen::VectorXd>& q,
                                               const Eigen::Ref<const Eigen::VectorXd>& qd,
                                               const Eigen::Ref<const Eigen::VectorXd>& qdd, LegKinematics&) const {
  Eigen::VectorXd torques = inertial_torques_(q, qd, qdd);
  DemandCallbackResult(torques, num_joints(), 1, name(), "inertial_torques");
  return torques;
}

void CallbackLeg::set_ik_seed(Eigen::VectorXd q) {
  if (q.size() != num_joints() || !q.allFinite()) {
    throw std::invalid_argument("leg '" + name() + "': ik_seed must have " + std::to_string(num_joints()) +
                                " finite entries");
  }
  ik_seed_ = std::move(q);
}

void CallbackLeg::DoCompute(const Eigen::Ref<const Eigen::VectorXd>& q, LegKinematics& out) const {
  const Eigen::VectorXd q_copy = q;
  const Eigen::Vector3d p = foot_position_(q_copy);
  DemandCallbackResult(p, 3, 1, name(), "foot_position");
  const Eigen::MatrixXd J = foot_jacobian_(q_copy);
  DemandCallbackResult(J, 3, num_joints(), name(), "foot_jacobian");
  out.p_WF = p;
  out.J_WF = J;
}

void CallbackLeg::DoGravityTorques(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Vector3d& gravity,
                                   LegKinematics& out) const {
  if (!gravity_torques_) {
    out.g.setZero();
    return;
  }
  const Eigen::VectorXd g = gravity_torques_(q, gravity);
  DemandCallbackResult(g, num_joints(), 1, name(), "gravity_torques");
  out.g = g;
}

IkResult CallbackLeg::DoInverseKinematics(const Eigen::Vector3d& p_WF, const Eigen::VectorXd* seed) const {
  constexpr int kMaxIterations = 200;
  const int n = num_joints();
  LegKinematics kinematics = MakeKinematics();
  IkResult result;
  result.q = (seed ? *seed : ik_seed_).cwiseMax(q_min()).cwiseMin(q_max());
  DoCompute(result.q, kinematics);
  Eigen::Vector3d error = p_WF - kinematics.p_WF;
  double lambda = 1e-3;
  for (int iteration = 0; iteration < kMaxIterations && error.norm() > kFootPositionTolerance; ++iteration) {
    const Eigen::MatrixXd& J = kinematics.J_WF;
    const Eigen::MatrixXd H = J.transpose() * J + lambda * Eigen::MatrixXd::Identity(n, n);
    const Eigen::VectorXd step = H.ldlt().solve(J.transpose() * error);
    const Eigen::VectorXd candidate = (result.q + step).cwiseMax(q_min()).cwiseMin(q_max());
    LegKinematics trial = MakeKinematics();
    DoCompute(candidate, trial);
    const Eigen::Vector3d trial_error = p_WF - trial.p_WF;
    if (trial_error.norm() < error.norm()) {
      result.q = candidate;
      kinematics = std::move(trial);
      error = trial_error;
      lambda = std::max(lambda * 0.3, 1e-12);
    } else {
      lambda *= 10.0;
      if (lambda > 1e8) break;
    }
  }
  result.residual = error.norm();
  if (result.residual <= kFootPositionTolerance) {
    result.status = IkStatus::kOk;
  } else {
    std::ostringstream message;
    message << "leg " << name() << ": no configuration within the joint limits reaches (" << p_WF.transpose()
            << ") m; closest (" << kinematics.p_WF.transpose() << ") m, residual " << result.residual << " m";
    result.status = IkStatus::kNotConverged;
    result.message = message.str();
  }
  return result;
}

}  // namespace actpoly
