#include "actpoly/legs/robot.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "actpoly/legs/hyq.h"

namespace actpoly {

Robot::Robot(std::string name, std::vector<std::shared_ptr<const LegModel>> legs, double mass)
    : name_(std::move(name)), legs_(std::move(legs)), mass_(mass) {
  if (!std::isfinite(mass_) || mass_ < 0.0) {
    std::ostringstream message;
    message << "robot '" << name_ << "': mass = " << mass_ << " kg must be finite and non-negative";
    throw std::invalid_argument(message.str());
  }
  for (size_t i = 0; i < legs_.size(); ++i) {
    if (!legs_[i]) throw std::invalid_argument("robot '" + name_ + "': leg " + std::to_string(i) + " is null");
    if (legs_[i]->name().empty()) {
      throw std::invalid_argument("robot '" + name_ + "': leg " + std::to_string(i) + " has no name");
    }
    for (size_t j = 0; j < i; ++j) {
      if (legs_[j]->name() == legs_[i]->name()) {
        throw std::invalid_argument("robot '" + name_ + "': two legs are called '" + legs_[i]->name() + "'");
      }
    }
  }
}

const LegModel& Robot::leg(std::string_view name) const {
  for (const std::shared_ptr<const LegModel>& leg : legs_) {
    if (leg->name() == name) return *leg;
  }
  std::string known;
  for (const std::shared_ptr<const LegModel>& leg : legs_) known += (known.empty() ? "" : ", ") + leg->name();
  throw std::invalid_argument("robot '" + name_ + "' has no leg '" + std::string(name) + "' (legs: " + known + ")");
}

Robot WithTorqueLimits(const Robot& robot, const std::map<std::string, TorqueLimits>& limits) {
  for (const auto& entry : limits) (void)robot.leg(entry.first);  // throws, listing the legs
  std::vector<std::shared_ptr<const LegModel>> legs;
  for (const std::shared_ptr<const LegModel>& leg : robot.legs()) {
    const auto given = limits.find(leg->name());
    legs.push_back(given == limits.end() ? leg : leg->WithTorqueLimits(given->second.tau_min, given->second.tau_max));
  }
  return Robot(robot.name(), std::move(legs), robot.mass());
}

Robot MakeHyQ(const Eigen::Vector3d& tau_limit) {
  constexpr double kHyQMass = 85.0;  // kg (Semini et al., 2011)
  std::vector<std::shared_ptr<const LegModel>> legs;
  for (HyQLegName leg : {HyQLegName::kLF, HyQLegName::kRF, HyQLegName::kLH, HyQLegName::kRH}) {
    legs.push_back(std::make_shared<HyQLeg>(leg, tau_limit));
  }
  return Robot("hyq", std::move(legs), kHyQMass);
}

}  // namespace actpoly
