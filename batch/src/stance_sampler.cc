#include "actpoly/batch/stance_sampler.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace actpoly {
namespace {

std::uint64_t Mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

void CheckRange(const std::string& name, const UniformRange& r) {
  if (!std::isfinite(r.min) || !std::isfinite(r.max) || r.max < r.min) {
    throw std::invalid_argument(name + " = [" + std::to_string(r.min) + ", " + std::to_string(r.max) +
                                "] must be finite with min <= max");
  }
}

void CheckBox(const std::string& name, const Eigen::Vector3d& box) {
  if (!box.allFinite() || (box.array() < 0.0).any()) {
    throw std::invalid_argument(name + " half-widths must be finite and >= 0");
  }
}

// Draws of one stance, in order: a counter that names each number.
class Draws {
 public:
  Draws(std::uint64_t seed, std::uint64_t index) : seed_(seed), index_(index) {}
  double In(const UniformRange& r) { return r.min + (r.max - r.min) * CounterUniform(seed_, index_, next_++); }
  Eigen::Vector3d InBox(const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) p[a] = In({centre[a] - half[a], centre[a] + half[a]});
    return p;
  }

 private:
  std::uint64_t seed_, index_, next_ = 0;
};

}  // namespace

double CounterUniform(std::uint64_t seed, std::uint64_t index, std::uint64_t draw) {
  const std::uint64_t bits = Mix(Mix(seed ^ Mix(index)) + draw);
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

StanceCase SampleStance(const StanceDistribution& d, std::uint64_t index) {
  CheckBox("foot_box", d.foot_box);
  CheckBox("com_box", d.com_box);
  CheckRange("roll", d.roll);
  CheckRange("pitch", d.pitch);
  CheckRange("mu", d.mu);
  CheckRange("torque_scale", d.torque_scale);
  Draws draws(d.seed, index);
  StanceCase s;
  for (const auto& [leg, nominal] : d.nominal_feet) s.feet.emplace_back(leg, draws.InBox(nominal, d.foot_box));
  s.p_WCoM = draws.InBox(d.com_nominal, d.com_box);
  const double roll = draws.In(d.roll), pitch = draws.In(d.pitch);
  s.R_WB = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  s.mu = draws.In(d.mu);
  s.torque_scale = draws.In(d.torque_scale);
  return s;
}

}  // namespace actpoly
