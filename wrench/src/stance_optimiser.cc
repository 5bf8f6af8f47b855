#include "actpoly/wrench/stance_optimiser.h"

#include <nlopt.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "actpoly/geometry/internal/validation.h"
#include "actpoly/wrench/wrench_polytopes.h"

namespace actpoly {
namespace {

// What NLopt sees instead of −∞: far below any real margin, but finite so
// that the simplex arithmetic stays defined.
constexpr double kRejectedMargin = -1e12;

// A tie the structured walk cannot settle happens on a set of measure zero
// (exactly symmetric stances): the body moved by kNudge (0.1 µm; the margin
// changes by about its slope times that) settles it. The generic hull would
// take seconds per candidate instead.
constexpr int kStructuredAttempts = 3;
const Eigen::Vector3d kNudge(1e-7, 0.7e-7, 0.4e-7);

void CheckOptions(const StanceOptimiserOptions& options) {
  auto check_positive = [](const char* name, double value) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      std::ostringstream message;
      message << "StanceOptimiserOptions." << name << " = " << value << " must be finite and > 0";
      throw std::invalid_argument(message.str());
    }
  };
  check_positive("search_radius", options.search_radius);
  check_positive("height_radius", options.height_radius);
  check_positive("initial_step", options.initial_step);
  check_positive("tolerance", options.tolerance);
  check_positive("characteristic_length", options.characteristic_length);
  if (options.max_evaluations < 1) {
    throw std::invalid_argument("StanceOptimiserOptions.max_evaluations = " + std::to_string(options.max_evaluations) +
                                " must be ≥ 1");
  }
}

struct Objective {
  const StandingRobot& standing;
  const ConversionBackend& backend;
  double characteristic_length;
  int evaluations = 0;
  int rejected = 0;
  // The best candidate seen: what is returned, whatever point the
  // optimiser's last trust region sits on.
  Eigen::Vector3d best_shift = Eigen::Vector3d::Zero();
  double best_margin = -std::numeric_limits<double>::infinity();
};

double NegativeInfinityAsRejected(double margin) { return std::isfinite(margin) ? margin : kRejectedMargin; }

double Evaluate(unsigned n, const double* x, double* /*gradient: derivative-free*/, void* data) {
  Objective& objective = *static_cast<Objective*>(data);
  const Eigen::Vector3d shift(x[0], x[1], n > 2 ? x[2] : 0.0);
  const double margin = StaticMargin(objective.standing, shift, objective.backend, objective.characteristic_length);
  ++objective.evaluations;
  if (!std::isfinite(margin)) ++objective.rejected;
  if (margin > objective.best_margin) {
    objective.best_margin = margin;
    objective.best_shift = shift;
  }
  return NegativeInfinityAsRejected(margin);
}

}  // namespace

double StaticMargin(const StandingRobot& standing, const Eigen::Vector3d& shift, const ConversionBackend& backend,
                    double characteristic_length, std::vector<Eigen::VectorXd>* q) {
  internal::CheckFinite("shift", shift);
  const Wrench w = RequiredWrench(standing.mass, standing.p_WCoM, standing.p_WO, standing.gravity);
  for (int attempt = 0; attempt < kStructuredAttempts; ++attempt) {
    std::vector<FootContact> feet = standing.feet;
    for (FootContact& foot : feet) foot.p_WF -= shift + attempt * kNudge;
    const std::optional<std::vector<RobotContact>> contacts = MaybeRobotContacts(
        standing.robot, feet, standing.friction, LegGravity(standing.include_leg_gravity, standing.gravity));
    if (!contacts) return -std::numeric_limits<double>::infinity();
    if (q != nullptr) {
      q->clear();
      for (const RobotContact& c : *contacts) q->push_back(c.q);
    }
    const Stance stance(Contacts(*contacts), standing.p_WO, backend);
    const Conversion fwp = ComputeFWP(stance, SumMethod::kStructuredStrict, backend);
    if (fwp.status == ConversionStatus::kNumericalFailure) continue;
    if (fwp.status != ConversionStatus::kOk) return -std::numeric_limits<double>::infinity();
    return Margin(*fwp.h_rep, w, characteristic_length).margin;
  }
  return -std::numeric_limits<double>::infinity();
}

StanceOptimum OptimiseStance(const StandingRobot& standing, const ConversionBackend& backend,
                             const StanceOptimiserOptions& options) {
  CheckOptions(options);
  for (const FootContact& foot : standing.feet) {
    if (foot.q) {
      throw std::invalid_argument("leg '" + foot.leg +
                                  "': the optimiser moves the body over feet fixed by position, not by joint angles");
    }
  }
  // The start: its feet must be reachable, and every argument error throws
  // here — candidates differ only in the shift, so no exception can cross
  // NLopt's C frames from Evaluate.
  (void)MakeRobotContacts(standing.robot, standing.feet, standing.friction,
                          LegGravity(standing.include_leg_gravity, standing.gravity));
  StanceOptimum result;
  result.initial_margin = StaticMargin(standing, Eigen::Vector3d::Zero(), backend, options.characteristic_length);

  const unsigned n = options.optimise_height ? 3 : 2;
  Objective objective{standing, backend, options.characteristic_length};
  std::vector<double> lower = {-options.search_radius, -options.search_radius, -options.height_radius};
  std::vector<double> upper = {options.search_radius, options.search_radius, options.height_radius};
  nlopt_opt opt = nlopt_create(NLOPT_LN_COBYLA, n);
  nlopt_set_lower_bounds(opt, lower.data());
  nlopt_set_upper_bounds(opt, upper.data());
  nlopt_set_max_objective(opt, &Evaluate, &objective);
  nlopt_set_xtol_abs1(opt, options.tolerance);
  nlopt_set_maxeval(opt, options.max_evaluations);
  nlopt_set_initial_step1(opt, options.initial_step);
  std::vector<double> x(n, 0.0);
  double last = 0.0;
  const nlopt_result status = nlopt_optimize(opt, x.data(), &last);
  nlopt_destroy(opt);

  // COBYLA stops once its steps are shorter than the tolerance, which can be
  // just past a kink of the margin or the edge of a plateau, where the
  // margin still falls steeply. A compass search finishes: from the best
  // point, a step of h = 4, 2, 1 tolerances along ± each coordinate, taken
  // whenever it gains, until none does at the tolerance itself.
  for (double h = 4.0 * options.tolerance; h >= options.tolerance && objective.evaluations < options.max_evaluations;
       h *= 0.5) {
    for (bool moved = true; moved && objective.evaluations < options.max_evaluations;) {
      moved = false;
      for (unsigned c = 0; c < 2 * n && objective.evaluations < options.max_evaluations; ++c) {
        Eigen::Vector3d probe = objective.best_shift;
        probe[c / 2] += c % 2 ? -h : h;
        if (probe[c / 2] < lower[c / 2] || probe[c / 2] > upper[c / 2]) continue;
        const double best = objective.best_margin;
        Evaluate(n, probe.data(), nullptr, &objective);
        moved = moved || objective.best_margin > best;
      }
    }
  }

  const Eigen::Vector3d shift = objective.best_shift;
  result.p_WCoM = standing.p_WCoM + shift;
  result.margin = StaticMargin(standing, shift, backend, options.characteristic_length, &result.q);
  result.evaluations = objective.evaluations;
  result.rejected = objective.rejected;
  result.nlopt_status = nlopt_result_to_string(status);
  result.converged = status > 0;
  return result;
}

}  // namespace actpoly
