#pragma once

#include <Eigen/Core>
#include <vector>

namespace actpoly {

/**
 * A joint's torque limits as functions of its speed q̇ (rad/s): the most a
 * motor can drive, τ_max(q̇), falls as it turns faster in the direction it
 * drives (the motoring quadrant, q̇ > 0 for τ_max); in the braking quadrant
 * (q̇ ≤ 0) the static limit τ_max(0) is kept, which is conservative: motors
 * can usually brake harder. The lower limit is point-symmetric,
 * τ_min(q̇) = −τ_max(−q̇). So the torque box, and the force polytope with
 * it, only shrinks as |q̇| grows, and at q̇ = 0 it is the static box.
 */
class TorqueSpeedCurve {
 public:
  /** A motor line: τ_max(q̇) = min(τ_peak, τ_stall (1 − q̇/ω₀)) for q̇ > 0,
   * ω₀ the no-load speed; beyond ω₀ the joint must brake (τ_max < 0).
   * @throws std::invalid_argument for a value not finite and positive. */
  static TorqueSpeedCurve MotorLine(double stall_torque, double no_load_speed, double peak_torque);

  /** A table of τ_max at speeds 0 = s_0 < s_1 < …, linear between them and
   * the last torque beyond the last speed.
   * @throws std::invalid_argument for sizes that differ or are zero, speeds
   * that do not start at 0 and increase, or torques that are not finite,
   * ≥ 0 and non-increasing (each named with its index). */
  static TorqueSpeedCurve Table(std::vector<double> speeds, std::vector<double> torques);

  /** τ_max(q̇) (N·m). */
  double Max(double qd) const;
  /** τ_min(q̇) = −τ_max(−q̇). */
  double Min(double qd) const { return -Max(-qd); }

 private:
  TorqueSpeedCurve(std::vector<double> speeds, std::vector<double> torques, double peak)
      : speeds_(std::move(speeds)), torques_(std::move(torques)), peak_(peak) {}
  // A motor line is the table {0, ω₀} → {τ_stall, 0} continued linearly,
  // capped at the peak; a table is capped at its first torque.
  std::vector<double> speeds_, torques_;
  double peak_;
  bool extrapolate_ = false;
};

/** Each joint's limits at its speed: τ_min(q̇_j), τ_max(q̇_j).
 * @throws std::invalid_argument when qd and the curves differ in size or qd
 * is not finite. */
void TorqueLimitsAtSpeed(const std::vector<TorqueSpeedCurve>& curves, const Eigen::Ref<const Eigen::VectorXd>& qd,
                         Eigen::VectorXd& tau_min, Eigen::VectorXd& tau_max);

}  // namespace actpoly
