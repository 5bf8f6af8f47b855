#include "actpoly/scenario/scenario.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <tuple>

#include "actpoly/backends/backend.h"
#include "actpoly/legs/hyq.h"
#include "actpoly/scenario/analysis.h"
#include "actpoly/scenario/stance_view.h"
#include "actpoly/wrench/robot_stance.h"
#include "actpoly/wrench/stance_optimiser.h"
#include "actpoly/wrench/wrench_polytopes.h"
#include "compare.h"

namespace actpoly {
namespace {

std::string Example(const std::string& name) { return std::string(ACTPOLY_SCENARIOS_DIR) + "/" + name; }

// One leg given by encoder-rounded joint angles, a tie the walk cannot
// settle: the FWP comes from the exact walk, its answers agree
// with the lifted LP, and the feasible region is drawn.
TEST(ScenarioTest, EncoderReadingEndsWithAnswersThatAgree) {
  const Scenario scenario = LoadScenario(std::string(ACTPOLY_SCENARIO_DATA_DIR) + "/hyq_encoder_reading.json");
  const Analysis analysis = Analyze(scenario);
  ASSERT_TRUE(analysis.fwp.succeeded()) << analysis.fwp.diagnostics.message;
  EXPECT_NE(analysis.fwp.diagnostics.message.find("facets walked exactly"), std::string::npos);
  for (const ComQueryResult& q : analysis.com_queries) {
    ASSERT_TRUE(q.answer.feasible.has_value());
    EXPECT_EQ(*q.answer.feasible, q.answer.lp_feasible) << q.com.transpose();
  }
  EXPECT_TRUE(analysis.com_queries[0].answer.lp_feasible);
  EXPECT_FALSE(analysis.com_queries[2].answer.lp_feasible);
  ASSERT_TRUE(analysis.feasible_region);
  EXPECT_EQ(analysis.feasible_region->status, Region::Status::kOk) << analysis.feasible_region->message;
  EXPECT_GT(analysis.feasible_region->area, 0.1);
}

// Force sets that are unbounded (a zero or rank-one Jacobian) or so large
// that relative tolerances exceed the queries' scale (torque limits of
// 1e12 N·m): the H-rep either answers as the lifted LP does or does not
// answer, and an unbounded set names its contact.
TEST(ScenarioTest, UnboundedAndHugeForceSetsNeverGiveTwoAnswers) {
  for (const char* name : {"zero_jacobian.json", "rank_one_jacobian.json", "huge_torque_limits.json"}) {
    SCOPED_TRACE(name);
    const Analysis analysis = Analyze(LoadScenario(std::string(ACTPOLY_SCENARIO_DATA_DIR) + "/" + name));
    std::vector<WrenchQueryResult> answers = analysis.wrench_queries;
    for (const ComQueryResult& q : analysis.com_queries) answers.push_back(q.answer);
    ASSERT_FALSE(answers.empty());
    for (const WrenchQueryResult& q : answers) {
      EXPECT_TRUE(q.lp_feasible);
      if (q.feasible) {
        EXPECT_TRUE(*q.feasible);
      }
    }
    if (analysis.fwp.status == ConversionStatus::kUnsupported) {
      EXPECT_NE(analysis.fwp.diagnostics.message.find("unbounded at A"), std::string::npos)
          << analysis.fwp.diagnostics.message;
    }
  }
}

// The shipped HyQ URDF changed as a user's robot might be: a continuous
// knee, two legs ending on one foot link, effort limits of 1e300 N·m, a
// joint that loops back to the base. Each either answers (the H-rep and the
// lifted LP agreeing wherever the H-rep decides) or is refused naming the
// contact and the reason; none runs for long.
TEST(ScenarioTest, UrdfRobotsAtTheEdgesAnswerOrSayWhy) {
  std::ifstream file(std::string(ACTPOLY_ROBOTS_DIR) + "/hyq.urdf");
  const std::string hyq((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::string folder = ::testing::TempDir();
  const auto scenario = [&](const std::string& name, std::string urdf, const std::string& rf_foot) {
    const std::string path = folder + "/" + name + ".urdf";
    std::ofstream(path) << urdf;
    nlohmann::json j = {{"robot",
                         {{"urdf", path},
                          {"base", "trunk"},
                          {"feet", {{"LF", "lf_foot"}, {"RF", rf_foot}, {"LH", "lh_foot"}, {"RH", "rh_foot"}}}}},
                        {"mass", 85.0},
                        {"contacts",
                         {{{"leg", "LF"}, {"position", {0.35, 0.25, -0.55}}},
                          {{"leg", "RF"}, {"position", {0.35, rf_foot == "lf_foot" ? 0.25 : -0.25, -0.55}}},
                          {{"leg", "LH"}, {"position", {-0.35, 0.25, -0.55}}},
                          {{"leg", "RH"}, {"position", {-0.35, -0.25, -0.55}}}}},
                        {"queries", {{"com_positions", {{-0.1, 0.1, 0.0}, {0.0, 0.3, 0.0}}}}}};
    return ParseScenario(j.dump(), name + ".json");
  };
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = hyq;
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
      text.replace(at, from.size(), to);
    }
    return text;
  };
  for (const auto& [name, urdf, rf_foot] :
       {std::tuple<std::string, std::string, std::string>{
            "continuous_knee",
            replaced(R"(name="lf_kfe_joint" type="revolute")", R"(name="lf_kfe_joint" type="continuous")"), "rf_foot"},
        {"two_legs_one_foot", hyq, "lf_foot"}}) {
    SCOPED_TRACE(name);
    const Analysis analysis = Analyze(scenario(name, urdf, rf_foot));
    ASSERT_EQ(analysis.com_queries.size(), 2u);
    for (const ComQueryResult& q : analysis.com_queries) {
      if (q.answer.feasible) {
        EXPECT_EQ(*q.answer.feasible, q.answer.lp_feasible);
      }
    }
    EXPECT_TRUE(analysis.com_queries[0].answer.lp_feasible);   // inside the support triangle or square
    EXPECT_FALSE(analysis.com_queries[1].answer.lp_feasible);  // beyond the feet
  }
  try {
    (void)Analyze(scenario("huge_effort", replaced(R"(effort="100")", R"(effort="1e300")"), "rf_foot"));
    ADD_FAILURE() << "effort limits of 1e300 N·m accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("huge_effort.json: contacts[0] (leg 'LF'): "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("beyond the largest torque handled"), std::string::npos) << e.what();
  }
  const std::string loop = replaced(R"(<link name="rf_hipassembly">)", R"(<joint name="loop" type="fixed">
    <parent link="lf_foot"/><child link="trunk"/></joint>
  <link name="rf_hipassembly">)");
  try {
    (void)scenario("loop_back", loop, "rf_foot");
    ADD_FAILURE() << "a joint looping back to the base accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not a valid URDF"), std::string::npos) << e.what();
  }
}

// Input no scenario is made of is refused with its reason before it can
// exhaust the stack or the memory: 100 000 nested lists, NUL bytes.
TEST(ScenarioTest, HostileTextIsRefusedWithItsReason) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_THROW(
      {
        try {
          (void)ParseScenario(deep, "deep.json");
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("deep.json: not a scenario: nested deeper than"), std::string::npos)
              << e.what();
          throw;
        }
      },
      std::invalid_argument);
  EXPECT_THROW((void)ParseScenario(std::string("{}\0", 3), "nul.json"), std::invalid_argument);
}

// The HyQ example analysed from its file gives the FWP of the same stance
// built through the C++ API.
TEST(ScenarioTest, HyQExampleMatchesTheStanceBuiltInCode) {
  const Scenario scenario = LoadScenario(Example("hyq_stance.json"));
  ASSERT_TRUE(scenario.robot);
  ASSERT_EQ(scenario.contacts.size(), 4u);
  EXPECT_EQ(scenario.contacts[3].friction.mu, 0.5);
  EXPECT_EQ(scenario.contacts[0].friction.mu, 0.8);
  const Analysis analysis = Analyze(scenario);

  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  FrictionCone slippery;
  slippery.mu = 0.5;
  const std::vector<FootContact> feet = {{"LF", {0.35, 0.25, -0.55}},
                                         {"RF", {0.35, -0.25, -0.55}},
                                         {"LH", {-0.35, 0.25, -0.55}},
                                         {"RH", {-0.35, -0.25, -0.55}, slippery}};
  const auto dd = MakeBackend("dd");
  const Stance stance(Contacts(MakeRobotContacts(hyq, feet, FrictionCone{}, kDefaultGravity)), Eigen::Vector3d::Zero(),
                      *dd);
  const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd);
  ASSERT_EQ(analysis.fwp.status, ConversionStatus::kOk) << analysis.fwp.diagnostics.message;
  EXPECT_TRUE(testing::SameFacets(*analysis.fwp.h_rep, *fwp.h_rep, 1e-9));
  ASSERT_EQ(analysis.com_queries.size(), 3u);
  for (const ComQueryResult& q : analysis.com_queries) {
    EXPECT_EQ(q.answer.feasible, std::optional<bool>(q.answer.lp_feasible)) << q.com.transpose();
    EXPECT_EQ(q.answer.feasible,
              std::optional<bool>(fwp.h_rep->Contains(RequiredWrench(85.0, q.com, Eigen::Vector3d::Zero()), 1e-9)));
  }
  ASSERT_TRUE(analysis.feasible_region);
  EXPECT_EQ(analysis.feasible_region->status, Region::Status::kOk);
  EXPECT_LE(analysis.feasible_region->area, analysis.support_region->area + 1e-12);
}

// RESULT.json carries the numbers: counts match, and the contact forces of
// a feasible query produce its wrench, Σ G_i f_i = w.
// The 3-D view's FWP slice at the required moment: the required force's
// arrow ends inside it where the CoM can stand; where it cannot (the CoM
// moved beyond the feet) no contact forces make that moment at all, and the
// legend says the slice is empty. Its facets are named by the limits
// binding on them.
TEST(ScenarioTest, TheViewsFwpSliceHoldsTheRequiredForceExactlyWhereTheCoMCanStand) {
  Scenario scenario = LoadScenario(Example("hyq_stance.json"));
  const auto dd = MakeBackend("dd");
  int outside = 0, empty = 0;
  for (const double x : {0.0, 0.4, 0.45, 0.6}) {
    scenario.com.x() = x;
    const Analysis analysis = Analyze(scenario);
    const SceneView scene = StanceScene(scenario, analysis);
    const Wrench w = RequiredWrench(*scenario.mass, scenario.com, scenario.reference_point, scenario.gravity);
    const bool feasible = analysis.fwp.h_rep->Contains(w, 1e-9);
    const auto slice = std::find_if(scene.meshes.begin(), scene.meshes.end(),
                                    [](const SceneMesh& m) { return m.layer == "FWP slice at the required moment"; });
    if (slice == scene.meshes.end()) {
      EXPECT_FALSE(feasible) << x;
      EXPECT_NE(scene.legend.back().find("slice at the required moment: empty"), std::string::npos) << x;
      ++empty;
      continue;
    }
    const auto arrow = std::find_if(scene.lines.begin(), scene.lines.end(), [](const SceneLine& l) {
      return l.label == "the force the contacts must produce";
    });
    ASSERT_NE(arrow, scene.lines.end());
    EXPECT_NE(slice->labels.front().find("FWP facet: "), std::string::npos);
    const Conversion hull = dd->ToHRepresentation(VPolytope(slice->vertices));
    ASSERT_TRUE(hull.h_rep);
    EXPECT_EQ(hull.h_rep->Contains(Eigen::Vector3d(arrow->points.col(1)), 1e-9), feasible) << x;
    outside += !feasible;
    if (x != 0.0) continue;
    EXPECT_TRUE(feasible);
    // The legs by their links: the base origin, HAA, HFE, KFE, the foot.
    const auto leg =
        std::find_if(scene.lines.begin(), scene.lines.end(), [](const SceneLine& l) { return l.label == "LF leg"; });
    ASSERT_NE(leg, scene.lines.end());
    ASSERT_EQ(leg->points.cols(), 5);
    EXPECT_LT((leg->points.col(4) - analysis.stance.contacts()[0].p_WC).norm(), 1e-9);
  }
  EXPECT_GT(outside, 0);  // an infeasible CoM whose moment some forces (not the weight) make
  EXPECT_GT(empty, 0);
}

TEST(ScenarioTest, ResultJsonHoldsTheSetsAndForcesThatRealiseEachWrench) {
  const Analysis analysis = Analyze(LoadScenario(Example("hyq_stance.json")));
  const nlohmann::json result = nlohmann::json::parse(AnalysisJson(analysis));
  ASSERT_EQ(result["contacts"].size(), 4u);
  EXPECT_EQ(result["fwp"]["n_facets"].get<int>(), analysis.fwp.h_rep->num_inequalities());
  EXPECT_EQ(result["fwp"]["dimension"].get<int>(), 6);
  EXPECT_EQ(result["fwp"]["A"].size(), result["fwp"]["b"].size());
  EXPECT_EQ(result["contacts"][0]["force_polytope"]["vertices"].size(),
            static_cast<std::size_t>(analysis.stance.contacts()[0].feasible.v_rep->num_vertices()));
  int feasible = 0;
  for (const auto& query : result["wrench_queries"]) {
    if (!query["lp_feasible"].get<bool>()) continue;
    ++feasible;
    Wrench sum = Wrench::Zero();
    for (int i = 0; i < 4; ++i) {
      const std::vector<double> f = query["contact_forces"][i].get<std::vector<double>>();
      sum += analysis.stance.G(i) * Eigen::Vector3d(f[0], f[1], f[2]);
    }
    const std::vector<double> w = query["wrench"].get<std::vector<double>>();
    EXPECT_LT((sum - Eigen::Map<const Wrench>(w.data())).norm(), 1e-6);
  }
  EXPECT_GT(feasible, 0);
  EXPECT_TRUE(result["feasible_region"]["area"].get<double>() > 0.0);
  EXPECT_TRUE(result["timings_us"].contains("fwp"));
}

TEST(ScenarioTest, ContactsGivenByJacobiansNeedNoRobot) {
  const Scenario scenario = LoadScenario(Example("jacobians.json"));
  EXPECT_FALSE(scenario.robot);
  EXPECT_EQ(*scenario.contacts[0].torque_max, Eigen::Vector3d(60, 60, 60));
  EXPECT_EQ(*scenario.contacts[2].torque_max, Eigen::Vector3d(40, 80, 80));
  const Analysis analysis = Analyze(scenario);
  EXPECT_EQ(analysis.fwp.status, ConversionStatus::kOk) << analysis.fwp.diagnostics.message;
  ASSERT_EQ(analysis.wrench_queries.size(), 1u);
  EXPECT_EQ(analysis.wrench_queries[0].feasible, std::optional<bool>(analysis.wrench_queries[0].lp_feasible));
}

TEST(ScenarioTest, UrdfRobotScenarioGivesNestedRegions) {
  const Analysis analysis = Analyze(LoadScenario(Example("solo12_urdf.json")));
  // A mirror-symmetric stance: its FWP is the walk's, not the generic hull's
  // after a failed walk (which takes minutes with dd).
  EXPECT_EQ(analysis.fwp.status, ConversionStatus::kOk);
  EXPECT_EQ(analysis.fwp.diagnostics.message.find("structured walk failed"), std::string::npos)
      << analysis.fwp.diagnostics.message;
  ASSERT_TRUE(analysis.feasible_region);
  ASSERT_EQ(analysis.feasible_region->status, Region::Status::kOk) << analysis.feasible_region->message;
  EXPECT_GT(analysis.feasible_region->area, 0.0);
  EXPECT_LE(analysis.feasible_region->area, analysis.support_region->area + 1e-12);
  EXPECT_LE(analysis.feasible_region->area, analysis.actuation_region->area + 1e-12);
}

// Each broken scenario names its JSON path and the value.
TEST(ScenarioTest, BadScenariosNameThePathAndTheValue) {
  const std::string hyq = R"("robot": "hyq", "mass": 85, )";
  const std::string feet = R"("contacts": [{"leg": "LF", "position": [0.35, 0.25, -0.55]}])";
  const std::pair<std::string, std::string> cases[] = {
      {"{" + hyq + feet + R"(, "masss": 3})", "test.json: masss: unknown key"},
      {R"({"robot": "hyq", "contacts": [{"leg": "LF", "position": [0.35, 0.25, -0.55], "mu": -0.5}]})",
       "test.json: contacts[0].mu: must be > 0, got -0.5"},
      {R"({"robot": "hyq"})", "test.json: contacts: missing (required)"},
      {"{" + hyq + feet + R"(, "com": [0, 0]})", "test.json: com: must have 3 entries, got 2"},
      {R"({"robot": "hyq", "mass": "heavy", )" + feet + "}", "test.json: mass: must be a number, got \"heavy\""},
      {R"({"robot": "hyq", "mass": -85, )" + feet + "}", "test.json: mass: must be > 0, got -85"},
      {R"({"robot": "hyq", "contacts": [{"leg": "LF", "position": [0.3, 0.2, -0.5], "joint_positions": [0, 0, 0]}]})",
       "test.json: contacts[0]: give exactly one of position"},
      {R"({"contacts": [{"leg": "A", "position": [0, 0, 0]}]})",
       "test.json: contacts[0].jacobian: missing (required without a robot)"},
      {R"({"contacts": [{"leg": "A", "position": [0, 0, 0], "jacobian": [[1, 0], [0, 1], [0, 0]], "torque_min": [-1, -1],
           "torque_max": [1, 1, 1]}]})",
       "test.json: contacts[0].torque_max: must have 2 entries (the Jacobian's columns)"},
      {"{" + hyq + feet + R"(, "backend": "lrs"})", "test.json: backend: unknown backend \"lrs\" (known: "},
      {R"({"robot": "hyq", )" + feet + R"(, "queries": {"com_positions": [[0, 0, 0]]}})",
       "test.json: mass: missing (required by queries.com_positions)"},
      {"{" + hyq + feet + R"(, "friction": {"cone_edges": 2}})",
       "test.json: friction.cone_edges: must be in [3, 16], got 2"},
      {"{" + hyq + feet + R"(, "friction": {"approximation": "tangent"}})",
       "test.json: friction.approximation: must be \"inner\" or \"outer\", got \"tangent\""},
      {R"({"robot": "spot", )" + feet + "}", "test.json: robot: must be \"hyq\" or {\"urdf\": …}, got \"spot\""},
      {"{" + hyq + feet + R"(, "queries": {"wrenches": [[0, 0, 1]]}})",
       "test.json: queries.wrenches[0]: must have 6 entries, got 3"},
      {"{" + hyq + feet + R"(, "torque_limits": 100})", "test.json: torque_limits: must be a list"},
      {R"({"robot": "hyq", )", "test.json: not valid JSON"},
      {R"({"robot": "hyq", )" + feet + R"(, "queries": {"optimise_stance": true}})",
       "test.json: mass: missing (required by queries.optimise_stance)"},
      {R"({"mass": 85, "contacts": [{"leg": "A", "position": [0, 0, 0], "jacobian": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
           "torque_min": [-1, -1, -1], "torque_max": [1, 1, 1]}], "queries": {"optimise_stance": true}})",
       "test.json: queries.optimise_stance: needs a robot"},
      {"{" + hyq +
           R"("contacts": [{"leg": "LF", "joint_positions": [0, 0.5, -1]}], "queries": {"optimise_stance": true}})",
       "test.json: queries.optimise_stance: needs every contact placed by \"position\"; contacts[0]"},
  };
  for (const auto& [text, expected] : cases) {
    try {
      (void)ParseScenario(text, "test.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(expected), std::string::npos)
          << "got: " << error.what() << "\nexpected: " << expected;
    }
  }
}

// Errors that only the kinematics or the analysis can find.
TEST(ScenarioTest, UnreachableFeetAndUnknownLegsAreErrors) {
  const auto expect_error = [](const std::string& text, const std::string& expected) {
    try {
      (void)Analyze(ParseScenario(text, "test.json"));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
    }
  };
  expect_error(R"({"robot": "hyq", "contacts": [{"leg": "LF", "position": [0.35, 0.25, -1.5]}]})",
               "test.json: contacts[0] (leg 'LF'): ");
  expect_error(R"({"robot": "hyq", "contacts": [{"leg": "XX", "position": [0.35, 0.25, -0.5]}]})",
               "test.json: contacts[0] (leg 'XX'): robot 'hyq' has no leg 'XX' (legs: LF, RF, LH, RH)");
  expect_error(R"({"robot": "hyq", "contacts": [{"leg": "LF", "joint_positions": [0, 0, 0]}]})",
               "contacts[0] (leg 'LF'): joint_positions");
}

// queries.optimise_stance: the optimum in RESULT.json, no worse than the
// start, its margin the one a fresh StaticMargin computes there.
TEST(ScenarioTest, OptimiseStanceReportsTheOptimumAndItsMargin) {
  const std::string text = R"({"robot": "hyq", "mass": 85, "com": [0.1, 0.06, 0], "torque_limits": [50, 100, 100],
    "contacts": [{"leg": "LF", "position": [0.32, 0.21, -0.5]}, {"leg": "RF", "position": [0.3, -0.2, -0.52]},
                 {"leg": "LH", "position": [-0.31, 0.2, -0.49]}, {"leg": "RH", "position": [-0.3, -0.22, -0.51]}],
    "queries": {"optimise_stance": true}})";
  const Scenario scenario = ParseScenario(text, "test.json");
  const Analysis analysis = Analyze(scenario);
  ASSERT_TRUE(analysis.stance_optimum);
  const StanceOptimum& optimum = *analysis.stance_optimum;
  EXPECT_GE(optimum.margin, optimum.initial_margin);
  EXPECT_GT(optimum.evaluations, 1);
  const nlohmann::json result = nlohmann::json::parse(AnalysisJson(analysis));
  const nlohmann::json& reported = result["stance_optimisation"];
  EXPECT_NEAR(reported["margin"].get<double>(), optimum.margin, 1e-9);
  EXPECT_EQ(reported["com"].size(), 3u);
  EXPECT_EQ(reported["joint_positions"].size(), 4u);
  EXPECT_TRUE(result["timings_us"].contains("optimise_stance"));

  StandingRobot standing{*scenario.robot, {}, FrictionCone{}};
  for (const ScenarioContact& c : scenario.contacts) standing.feet.push_back({c.leg, *c.position});
  standing.mass = 85.0;
  standing.p_WCoM = scenario.com;
  const auto dd = MakeBackend("dd");
  EXPECT_NEAR(StaticMargin(standing, optimum.p_WCoM - scenario.com, *dd), optimum.margin, 1e-9);
}

}  // namespace
}  // namespace actpoly

namespace actpoly {
namespace {

// ScenarioJson writes a file that reads back to the same stance: the same
// text again, and the same actuation polytope for every contact.
TEST(ScenarioTest, SavedScenariosReadBackToTheSameStance) {
  for (const char* name : {"hyq_stance.json", "solo12_urdf.json", "jacobians.json"}) {
    const Scenario original = LoadScenario(Example(name));
    const std::string saved = ScenarioJson(original);
    const Scenario again = ParseScenario(saved, "saved.json", "/nonexistent");  // URDF paths are absolute
    EXPECT_EQ(ScenarioJson(again), saved) << name;
    const std::vector<ResolvedContact> a = ResolveContacts(original), b = ResolveContacts(again);
    ASSERT_EQ(a.size(), b.size()) << name;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_TRUE(testing::SameFacets(a[i].contact.actuation, b[i].contact.actuation, 1e-12)) << name << " " << i;
      EXPECT_EQ(a[i].contact.friction.mu, b[i].contact.friction.mu);
    }
    EXPECT_EQ(again.queries.com_positions.size(), original.queries.com_positions.size());
    EXPECT_EQ(again.queries.region_height.has_value(), original.queries.region_height.has_value());
  }
}

TEST(ScenarioTest, SaveScenarioWritesOnlyValidScenarios) {
  const std::string path = ::testing::TempDir() + "/actpoly_saved_scenario.json";
  std::remove(path.c_str());
  EXPECT_THROW(SaveScenario(R"({"robot": "hyq", "contacts": []})", path), std::invalid_argument);
  EXPECT_FALSE(std::ifstream(path).good());
  SaveScenario(ScenarioJson(LoadScenario(Example("hyq_stance.json"))), path);
  EXPECT_EQ(LoadScenario(path).contacts.size(), 4u);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace actpoly
