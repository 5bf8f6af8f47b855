#include "demo.h"

#include <chrono>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <vector>

#include "actpoly/legs/hyq.h"
#include "actpoly/plot/region_plot.h"
#include "actpoly/wrench/feasible_region.h"
#include "actpoly/wrench/robot_stance.h"
#include "actpoly/wrench/wrench_polytopes.h"

namespace actpoly::cli {
namespace {

using Clock = std::chrono::steady_clock;

double MicrosecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

/** Mean time of `call` in µs over enough repetitions to take ~20 ms. */
template <typename Call>
double MeanMicroseconds(Call&& call) {
  const Clock::time_point start = Clock::now();
  int repetitions = 0;
  do {
    call();
    ++repetitions;
  } while (MicrosecondsSince(start) < 2e4);
  return MicrosecondsSince(start) / repetitions;
}

std::string Time(double us) {
  char text[32];
  if (us < 1e3) std::snprintf(text, sizeof text, "%.2f us", us);
  else if (us < 1e6) std::snprintf(text, sizeof text, "%.2f ms", us / 1e3);
  else std::snprintf(text, sizeof text, "%.2f s", us / 1e6);
  return text;
}

template <typename Vector>
std::string Format(const Vector& v, int precision = 2) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? ", " : "") << std::setw(precision + 4) << v[i];
  s << ")";
  return s.str();
}

// The largest distance from a vertex of one polygon to the nearest vertex of the other.
double Deviation(const Region& a, const Region& b) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < a.vertices.cols(); ++i) {
    double best = INFINITY;
    for (Eigen::Index j = 0; j < b.vertices.cols(); ++j) best = std::min(best, (a.vertices.col(i) - b.vertices.col(j)).norm());
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace

int RunDemo(const std::string& figure_path, const std::string& backend_name, std::ostream& out) {
  const auto backend = MakeBackend(backend_name);
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  const std::vector<FootContact> feet = {{"LF", {0.35, 0.25, -0.55}, std::nullopt},
                                         {"RF", {0.35, -0.25, -0.55}, std::nullopt},
                                         {"LH", {-0.35, 0.25, -0.55}, std::nullopt},
                                         {"RH", {-0.35, -0.25, -0.55}, std::nullopt}};
  FrictionCone friction;  // μ = 0.8, 4 faces, inner
  const RegionQuery query{hyq.mass(), 0.0, kDefaultGravity};
  const Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();

  out << "actpoly demo: HyQ (" << hyq.mass() << " kg) on four feet, torque limits HAA/HFE/KFE "
      << HyQDefaultTorqueLimits().transpose() << " N·m, mu = " << friction.mu << " ("
      << ToString(friction.approximation) << " pyramid, " << friction.edges << " faces), backend " << backend_name
      << "\n\n";

  const Clock::time_point stance_start = Clock::now();
  const std::vector<RobotContact> contacts = MakeRobotContacts(hyq, feet, friction, kDefaultGravity);
  const Stance stance(Contacts(contacts), p_WO, *backend);
  const double stance_us = MicrosecondsSince(stance_start);
  out << "contact  foot [m]                   q (HAA, HFE, KFE) [rad]   P vertices/facets  F = P ∩ C vertices/facets\n";
  for (size_t i = 0; i < contacts.size(); ++i) {
    const ContactSets& c = stance.contacts()[i];
    char line[256];
    std::snprintf(line, sizeof line, "%-8s %-26s %-25s %3d / %-3d          %3d / %-3d\n", c.name.c_str(),
                  Format(c.p_WC).c_str(), Format(contacts[i].q).c_str(), c.actuation.v_rep->num_vertices(),
                  c.actuation.incidence.num_facets(), c.feasible.v_rep->num_vertices(),
                  c.feasible.incidence.num_facets());
    out << line;
  }
  out << "(IK, Jacobians and the 8 leg conversions: " << Time(stance_us) << ")\n\n";

  // The wrench polytopes, each checked by a second route.
  Conversion awp, fwp, cwc;
  const double awp_us = MeanMicroseconds([&] { awp = ComputeAWP(stance, SumMethod::kZonotope, *backend); });
  const double fwp_us = MeanMicroseconds([&] { fwp = ComputeFWP(stance, SumMethod::kStructured, *backend); });
  const double cwc_us = MeanMicroseconds([&] { cwc = ComputeCWC(stance, *backend); });
  const Conversion awp_check = ComputeAWP(stance, SumMethod::kStructured, *backend);
  const auto qhull = MakeBackend("qhull");
  const Clock::time_point generic_start = Clock::now();
  const Conversion fwp_check = ComputeFWP(stance, SumMethod::kGeneric, *qhull);
  const double generic_us = MicrosecondsSince(generic_start);
  auto same_rows = [](const HPolytope& P, const HPolytope& Q) {
    if (P.num_inequalities() != Q.num_inequalities()) return false;
    for (int i = 0; i < P.num_inequalities(); ++i) {
      bool found = false;
      for (int j = 0; j < Q.num_inequalities() && !found; ++j) {
        found = (P.A().row(i) - Q.A().row(j)).norm() < 1e-6 && std::abs(P.b()[i] - Q.b()[j]) < 1e-6 * (1 + std::abs(P.b()[i]));
      }
      if (!found) return false;
    }
    return true;
  };
  const bool awp_ok = awp.succeeded() && awp_check.succeeded() && same_rows(*awp.h_rep, *awp_check.h_rep);
  const bool fwp_ok = fwp.succeeded() && fwp_check.succeeded() && same_rows(*fwp.h_rep, *fwp_check.h_rep);
  bool cwc_ok = cwc.succeeded();
  for (int i = 0; i < stance.num_contacts() && cwc_ok; ++i) {
    for (Eigen::Index j = 0; j < stance.contacts()[i].cone_edges.cols(); ++j) {
      cwc_ok = cwc_ok && cwc.h_rep->Contains(stance.G(i) * stance.contacts()[i].cone_edges.col(j), 1e-9);
    }
  }
  out << "set  method      facets  time        independent check\n";
  char line[256];
  std::snprintf(line, sizeof line, "AWP  zonotope    %6d  %-10s  %s: the structured Minkowski sum gives the same %d facets\n",
                awp.h_rep->num_inequalities(), Time(awp_us).c_str(), awp_ok ? "ok" : "MISMATCH",
                awp_check.h_rep->num_inequalities());
  out << line;
  std::snprintf(line, sizeof line,
                "FWP  structured  %6d  %-10s  %s: qhull on all %d vertex sums gives the same %d facets (%s, %.0fx slower)\n",
                fwp.h_rep->num_inequalities(), Time(fwp_us).c_str(), fwp_ok ? "ok" : "MISMATCH",
                [&] {
                  int n = 1;
                  for (const ContactSets& c : stance.contacts()) n *= c.feasible.v_rep->num_vertices();
                  return n;
                }(),
                fwp_check.succeeded() ? fwp_check.h_rep->num_inequalities() : -1, Time(generic_us).c_str(),
                generic_us / fwp_us);
  out << line;
  std::snprintf(line, sizeof line, "CWC  %-10s  %6d  %-10s  %s: every mapped friction edge satisfies it\n\n",
                backend_name.c_str(), cwc.h_rep->num_inequalities(), Time(cwc_us).c_str(), cwc_ok ? "ok" : "MISMATCH");
  out << line;

  // Regions, by the preimage of each H-rep, from the stance (the preimage of
  // only the facets the CoM plane crosses) and by iterative projection.
  struct Kind {
    const char* name;
    const Conversion* set;
    ContactLimits limits;
  };
  const Kind kinds[] = {{"support", &cwc, ContactLimits::kFrictionOnly},
                        {"actuation", &awp, ContactLimits::kActuationOnly},
                        {"feasible", &fwp, ContactLimits::kFrictionAndActuation}};
  RegionPlot plot;
  plot.title = "HyQ: feasible, support and actuation regions of the CoM (z = 0 m)";
  bool regions_ok = true;
  Region feasible;
  out << "region     vertices  area [m^2]  preimage time  from the stance: time, max deviation  "
         "projection: vertices, max deviation, time\n";
  for (const Kind& kind : kinds) {
    Region preimage, section, projection;
    const double pre_us = MeanMicroseconds([&] { preimage = RegionByPreimage(*kind.set->h_rep, p_WO, query, *backend); });
    const double section_us =
        MeanMicroseconds([&] { section = RegionByPreimage(stance, kind.limits, query, *backend); });
    const double proj_us = MeanMicroseconds([&] { projection = RegionByProjection(stance, kind.limits, query); });
    const bool agree = preimage.status == Region::Status::kOk && projection.status == Region::Status::kOk &&
                       section.status == Region::Status::kOk &&
                       preimage.vertices.cols() == projection.vertices.cols() &&
                       preimage.vertices.cols() == section.vertices.cols() && Deviation(preimage, projection) < 1e-6 &&
                       Deviation(preimage, section) < 1e-6;
    regions_ok = regions_ok && agree;
    std::snprintf(line, sizeof line, "%-10s %8d  %10.4f  %-13s  %-10s %.1e m          %d, %.1e m, %s  %s\n",
                  kind.name, static_cast<int>(preimage.vertices.cols()), preimage.area, Time(pre_us).c_str(),
                  Time(section_us).c_str(), Deviation(preimage, section), static_cast<int>(projection.vertices.cols()),
                  Deviation(preimage, projection), Time(proj_us).c_str(), agree ? "ok" : "MISMATCH");
    out << line;
    plot.regions.push_back({std::string(kind.name) + " region", preimage.vertices, RegionColour(kind.name)});
    if (std::string(kind.name) == "feasible") feasible = preimage;
  }
  out << "\n";

  // CoM queries: the required wrench, its containment by the H-rep and by
  // the lifted LP, and its margin.
  const std::vector<Eigen::Vector3d> coms = {{0.0, 0.0, 0.0},   {0.1, 0.05, 0.0}, {0.2, 0.0, 0.0},
                                             {-0.25, 0.1, 0.0}, {0.0, 0.3, 0.0},  {0.35, 0.25, 0.0}};
  out << "CoM [m]                w_req = [f; m about O] [N, N m]                      H-rep  LP    agree  margin [N]  "
         "H-rep time  LP time\n";
  bool queries_ok = true;
  for (const Eigen::Vector3d& com : coms) {
    const Wrench w = RequiredWrench(hyq.mass(), com, p_WO);
    bool by_h = false;
    LiftedContainment by_lp;
    const double h_us = MeanMicroseconds([&] { by_h = fwp.h_rep->Contains(w, 1e-9); });
    const double lp_us = MeanMicroseconds([&] { by_lp = ContainsLifted(stance, w); });
    const WrenchMargin margin = Margin(*fwp.h_rep, w);
    const bool agree = by_h == by_lp.feasible;
    queries_ok = queries_ok && agree;
    std::snprintf(line, sizeof line, "%-22s %-52s %-5s  %-5s %-5s  %9.2f  %-10s  %s\n", Format(com).c_str(),
                  Format(w, 1).c_str(), by_h ? "yes" : "no", by_lp.feasible ? "yes" : "no", agree ? "ok" : "NO",
                  margin.margin, Time(h_us).c_str(), Time(lp_us).c_str());
    out << line;
  }
  const WrenchMargin centre_margin = Margin(*fwp.h_rep, RequiredWrench(hyq.mass(), coms[0], p_WO));
  out << "(margin: signed distance of w_req to the FWP boundary, characteristic length L = "
      << centre_margin.characteristic_length << " m)\n\n";

  plot.feet.resize(2, stance.num_contacts());
  for (int i = 0; i < stance.num_contacts(); ++i) {
    plot.feet.col(i) = stance.contacts()[i].p_WC.head<2>();
    plot.foot_names.push_back(stance.contacts()[i].name);
  }
  plot.com = coms[0].head<2>();
  std::snprintf(line, sizeof line, "CoM, margin %.1f N", centre_margin.margin);
  plot.com_label = line;
  DrawRegionPlot(plot, figure_path);
  const bool all_ok = awp_ok && fwp_ok && cwc_ok && regions_ok && queries_ok;
  out << "figure: " << figure_path << "\n"
      << (all_ok ? "every result above agrees with its independent route\n" : "SOME CHECKS FAILED (see MISMATCH)\n");
  return all_ok ? 0 : 1;
}

}  // namespace actpoly::cli
