#include "actpoly/legs/torque_speed.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "actpoly/geometry/internal/validation.h"

namespace actpoly {
namespace {

void CheckPositive(const char* name, double value) {
  if (std::isfinite(value) && value > 0.0) return;
  std::ostringstream message;
  message << name << " = " << value << " must be finite and positive";
  throw std::invalid_argument(message.str());
}

[[noreturn]] void Refuse(const char* name, std::size_t i, double value, const char* why) {
  std::ostringstream message;
  message << name << "[" << i << "] = " << value << " " << why;
  throw std::invalid_argument(message.str());
}

}  // namespace

TorqueSpeedCurve TorqueSpeedCurve::MotorLine(double stall_torque, double no_load_speed, double peak_torque) {
  CheckPositive("stall_torque", stall_torque);
  CheckPositive("no_load_speed", no_load_speed);
  CheckPositive("peak_torque", peak_torque);
  TorqueSpeedCurve curve({0.0, no_load_speed}, {stall_torque, 0.0}, peak_torque);
  curve.extrapolate_ = true;
  return curve;
}

TorqueSpeedCurve TorqueSpeedCurve::Table(std::vector<double> speeds, std::vector<double> torques) {
  if (speeds.empty() || speeds.size() != torques.size()) {
    throw std::invalid_argument("a torque-speed table needs as many torques as speeds, at least one (got " +
                                std::to_string(speeds.size()) + " speeds and " + std::to_string(torques.size()) +
                                " torques)");
  }
  if (speeds[0] != 0.0) Refuse("speeds", 0, speeds[0], "must be 0: the table starts at rest");
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    if (!std::isfinite(speeds[i]) || (i > 0 && !(speeds[i] > speeds[i - 1]))) {
      Refuse("speeds", i, speeds[i], "must be finite and above the speed before it");
    }
    if (!std::isfinite(torques[i]) || torques[i] < 0.0 || (i > 0 && torques[i] > torques[i - 1])) {
      Refuse("torques", i, torques[i], "must be finite, >= 0 and at most the torque before it");
    }
  }
  const double peak = torques[0];
  return TorqueSpeedCurve(std::move(speeds), std::move(torques), peak);
}

double TorqueSpeedCurve::Max(double qd) const {
  const double at_rest = std::min(peak_, torques_.front());
  if (!(qd > 0.0)) return at_rest;  // the braking quadrant keeps the static limit
  const auto after = std::upper_bound(speeds_.begin(), speeds_.end(), qd);
  double torque;
  if (after == speeds_.end() && !extrapolate_) {
    torque = torques_.back();
  } else {
    // The segment that holds qd (the last one, continued, past its end).
    const std::size_t hi = after == speeds_.end() ? speeds_.size() - 1 : static_cast<std::size_t>(after - speeds_.begin());
    const std::size_t lo = hi - 1;
    const double t = (qd - speeds_[lo]) / (speeds_[hi] - speeds_[lo]);
    torque = torques_[lo] + t * (torques_[hi] - torques_[lo]);
  }
  return std::min(torque, at_rest);
}

void TorqueLimitsAtSpeed(const std::vector<TorqueSpeedCurve>& curves, const Eigen::Ref<const Eigen::VectorXd>& qd,
                         Eigen::VectorXd& tau_min, Eigen::VectorXd& tau_max) {
  internal::CheckSize("qd", qd.rows(), qd.cols(), static_cast<Eigen::Index>(curves.size()), 1);
  internal::CheckFinite("qd", qd);
  tau_min.resize(qd.size());
  tau_max.resize(qd.size());
  for (Eigen::Index j = 0; j < qd.size(); ++j) {
    tau_min[j] = curves[j].Min(qd[j]);
    tau_max[j] = curves[j].Max(qd[j]);
  }
}

}  // namespace actpoly
