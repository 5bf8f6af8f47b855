#include "actpoly/scenario/analysis.h"

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "actpoly/backends/backend.h"
#include "actpoly/geometry/tolerances.h"
#include "actpoly/wrench/wrench_polytopes.h"
#include "eigen_json.h"

namespace actpoly {
namespace {

using Clock = std::chrono::steady_clock;
using internal::Json;
using internal::JsonList;
using internal::JsonPoints;
using internal::JsonRows;

double MicrosecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

WrenchQueryResult Answer(const Analysis& analysis, LiftedLp& lifted_lp, const Wrench& w) {
  WrenchQueryResult result;
  result.wrench = w;
  if (analysis.fwp.succeeded()) {
    // The H-rep's rows are known to a fraction of its scale (relative
    // tolerances): closer to its boundary than that, it does not decide.
    const HPolytope& fwp = *analysis.fwp.h_rep;
    const double accuracy = kRelativeVerificationTolerance * std::max({1.0, DataScale(fwp.b()), DataScale(fwp.d())});
    result.margin = Margin(fwp, w, analysis.characteristic_length, accuracy).margin;
    if (std::abs(result.margin) > accuracy) result.feasible = result.margin > 0.0;
  } else if (analysis.fwp.status == ConversionStatus::kEmpty) {
    result.feasible = false;
    result.margin = -std::numeric_limits<double>::infinity();  // an empty FWP holds nothing
  } else {
    result.margin = std::numeric_limits<double>::quiet_NaN();  // not known: the FWP failed
  }
  const LiftedContainment lifted = lifted_lp.Contains(w);
  result.lp_feasible = lifted.feasible;
  if (lifted.feasible) result.contact_forces = lifted.forces;
  return result;
}

Json Polytope(const Conversion& c) {
  if (!c.succeeded()) return Json{{"status", std::string(ToString(c.status))}, {"message", c.diagnostics.message}};
  return Json{{"vertices", JsonPoints(c.v_rep->vertices())}, {"A", JsonRows(c.h_rep->A())}, {"b", JsonList(c.h_rep->b())}};
}

Json WrenchSet(const Conversion& c) {
  Json set{{"status", std::string(ToString(c.status))}};
  if (!c.succeeded()) {
    set["message"] = c.diagnostics.message;
    return set;
  }
  set["A"] = JsonRows(c.h_rep->A());
  set["b"] = JsonList(c.h_rep->b());
  set["C"] = JsonRows(c.h_rep->C());
  set["d"] = JsonList(c.h_rep->d());
  set["dimension"] = c.dimension();
  set["n_facets"] = c.h_rep->num_inequalities();
  return set;
}

Json RegionJson(const Region& r) {
  static const char* kStatus[] = {"ok", "empty", "unbounded", "failed"};
  Json region{{"status", kStatus[static_cast<int>(r.status)]}, {"vertices", JsonPoints(r.vertices)}, {"area", r.area}};
  if (!r.message.empty()) region["message"] = r.message;
  return region;
}

Json Query(const WrenchQueryResult& q) {
  Json forces = Json::array();
  for (const Eigen::Vector3d& f : q.contact_forces) forces.push_back(JsonList(f));
  // JSON has no infinity: an empty FWP's margin is null, and so are the
  // H-rep's answer and margin when the FWP failed.
  return Json{{"feasible", q.feasible ? Json(*q.feasible) : Json(nullptr)},
              {"lp_feasible", q.lp_feasible},
              {"margin", std::isfinite(q.margin) ? Json(q.margin) : Json(nullptr)},
              {"contact_forces", forces}};
}

}  // namespace

Analysis Analyze(const Scenario& scenario, const Progress& progress) {
  const std::unique_ptr<ConversionBackend> backend = MakeBackend(scenario.backend);
  Clock::time_point start = Clock::now();
  std::vector<ResolvedContact> resolved = ResolveContacts(scenario);
  std::vector<Contact> contacts;
  for (const ResolvedContact& r : resolved) contacts.push_back(r.contact);
  Analysis analysis{.contacts = std::move(resolved), .stance = Stance(contacts, scenario.reference_point, *backend)};
  analysis.backend = scenario.backend;
  analysis.timings_us["stance"] = MicrosecondsSince(start);

  start = Clock::now();
  analysis.awp = ComputeAWP(analysis.stance, SumMethod::kZonotope, *backend, true);
  if (analysis.awp.status == ConversionStatus::kUnsupported) {  // not every leg a parallelepiped
    analysis.awp = ComputeAWP(analysis.stance, SumMethod::kStructured, *backend, true);
  }
  analysis.timings_us["awp"] = MicrosecondsSince(start);
  start = Clock::now();
  analysis.fwp = ComputeFWP(analysis.stance, SumMethod::kStructured, *backend, true);
  analysis.timings_us["fwp"] = MicrosecondsSince(start);
  start = Clock::now();
  analysis.cwc = ComputeCWC(analysis.stance, *backend);
  analysis.timings_us["cwc"] = MicrosecondsSince(start);

  start = Clock::now();
  const std::size_t total = scenario.queries.wrenches.size() + scenario.queries.com_positions.size();
  std::size_t done = 0;
  LiftedLp lifted_lp(analysis.stance);  // warm-started from query to query
  for (const Wrench& w : scenario.queries.wrenches) {
    analysis.wrench_queries.push_back(Answer(analysis, lifted_lp, w));
    if (progress) progress(++done, total);
  }
  for (const Eigen::Vector3d& com : scenario.queries.com_positions) {
    const Wrench w = RequiredWrench(*scenario.mass, com, scenario.reference_point, scenario.gravity);
    analysis.com_queries.push_back({com, Answer(analysis, lifted_lp, w)});
    if (progress) progress(++done, total);
  }
  analysis.timings_us["queries"] = MicrosecondsSince(start);

  if (scenario.queries.region_height) {
    start = Clock::now();
    const RegionQuery query{*scenario.mass, *scenario.queries.region_height, scenario.gravity};
    // A wrench set that could not be computed leaves the iterative
    // projection, which needs no H-rep of it.
    const auto region = [&](const Conversion& set, ContactLimits limits) {
      if (set.status == ConversionStatus::kEmpty) {
        Region none;
        none.status = Region::Status::kEmpty;
        none.message = "the wrench set is empty";
        return none;
      }
      if (!set.succeeded()) {
        Region projected = RegionByProjection(analysis.stance, limits, query);
        projected.message = "by iterative projection: the wrench set is " + std::string(ToString(set.status)) +
                            (projected.message.empty() ? "" : "; " + projected.message);
        return projected;
      }
      return RegionByPreimage(*set.h_rep, scenario.reference_point, query, *backend);
    };
    analysis.feasible_region = region(analysis.fwp, ContactLimits::kFrictionAndActuation);
    analysis.support_region = region(analysis.cwc, ContactLimits::kFrictionOnly);
    analysis.actuation_region = region(analysis.awp, ContactLimits::kActuationOnly);
    analysis.timings_us["regions"] = MicrosecondsSince(start);
  }

  if (scenario.queries.optimise_stance) {
    start = Clock::now();
    StandingRobot standing{*scenario.robot, {}, FrictionCone{}, scenario.include_leg_gravity};
    for (const ScenarioContact& c : scenario.contacts) standing.feet.push_back(FootOf(c));
    standing.mass = *scenario.mass;
    standing.p_WCoM = scenario.com;
    standing.p_WO = scenario.reference_point;
    standing.gravity = scenario.gravity;
    StanceOptimiserOptions options;
    options.characteristic_length = analysis.characteristic_length;
    analysis.stance_optimum = OptimiseStance(standing, *backend, options);
    analysis.timings_us["optimise_stance"] = MicrosecondsSince(start);
  }
  return analysis;
}

std::string AnalysisJson(const Analysis& analysis) {
  Json result;
  Json contacts = Json::array();
  for (std::size_t i = 0; i < analysis.contacts.size(); ++i) {
    const ResolvedContact& r = analysis.contacts[i];
    const ContactSets& sets = analysis.stance.contacts()[i];
    contacts.push_back(Json{{"leg", r.contact.name},
                            {"position", JsonList(r.contact.p_WC)},
                            {"joint_positions", JsonList(r.q)},
                            {"jacobian", JsonRows(r.jacobian)},
                            {"actuation_polytope", Polytope(sets.actuation)},
                            {"force_polytope", Polytope(sets.feasible)}});
  }
  result["contacts"] = std::move(contacts);
  result["awp"] = WrenchSet(analysis.awp);
  result["fwp"] = WrenchSet(analysis.fwp);
  result["cwc"] = WrenchSet(analysis.cwc);
  Json wrench_queries = Json::array();
  for (const WrenchQueryResult& q : analysis.wrench_queries) {
    Json entry{{"wrench", JsonList(q.wrench)}};
    entry.update(Query(q));
    wrench_queries.push_back(std::move(entry));
  }
  result["wrench_queries"] = std::move(wrench_queries);
  Json com_queries = Json::array();
  for (const ComQueryResult& q : analysis.com_queries) {
    Json entry{{"com", JsonList(q.com)}, {"wrench", JsonList(q.answer.wrench)}};
    entry.update(Query(q.answer));
    com_queries.push_back(std::move(entry));
  }
  result["com_queries"] = std::move(com_queries);
  if (analysis.feasible_region) {
    result["feasible_region"] = RegionJson(*analysis.feasible_region);
    result["support_region"] = RegionJson(*analysis.support_region);
    result["actuation_region"] = RegionJson(*analysis.actuation_region);
  }
  result["characteristic_length"] = analysis.characteristic_length;
  result["backend"] = analysis.backend;
  if (analysis.stance_optimum) {
    const StanceOptimum& o = *analysis.stance_optimum;
    Json q = Json::array();
    for (const Eigen::VectorXd& angles : o.q) q.push_back(JsonList(angles));
    const auto finite = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
    result["stance_optimisation"] = Json{{"com", JsonList(o.p_WCoM)},
                                         {"margin", finite(o.margin)},
                                         {"initial_margin", finite(o.initial_margin)},
                                         {"margin_gain", finite(o.margin_gain())},
                                         {"joint_positions", q},
                                         {"evaluations", o.evaluations},
                                         {"rejected", o.rejected},
                                         {"nlopt_status", o.nlopt_status},
                                         {"converged", o.converged},
                                         {"feasible_anywhere", std::isfinite(o.margin)}};
  }
  result["timings_us"] = Json(analysis.timings_us);
  return result.dump(2) + "\n";
}

}  // namespace actpoly
