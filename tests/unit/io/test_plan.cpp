// Plan parsing, sweep parsing and the sweep summary (foundation issue, defect 10): what
// the parsers build from the YAML, checked value by value.
#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.hpp"
#include "rnsim/io/plan.hpp"
#include "rnsim/io/sweep.hpp"

using namespace rnsim;

namespace {
const std::string kPlans = RNSIM_MODELS_DIR "/plans/";
constexpr double kDeg = M_PI / 180;

template <typename Law>
const Law& lawOf(const Phase& ph) {
  const auto* a = dynamic_cast<const LawAdapter<Law>*>(ph.law.get());
  if (!a) throw std::runtime_error("phase '" + ph.name + "' has another law: " + ph.law->kind());
  return a->law;
}

std::string paperPlan(const std::string& phases) {
  return "model: {urdf: ../paper_3r.urdf}\ninitial: {joints_deg: [0, 30, 30]}\nphases:\n" + phases;
}
}  // namespace

TEST(PlanParser, CapturePlanValues) {
  const Plan p = loadPlan(kPlans + "capture.yaml");
  ASSERT_EQ(p.phases.size(), 4u);
  EXPECT_LT((p.theta0 - Eigen::Vector3d(0, 30, 30) * kDeg).norm(), 1e-15);
  EXPECT_EQ(p.options.mode, SimMode::Dynamic);
  const JointQuinticLaw& l1 = lawOf<JointQuinticLaw>(p.phases[0]);
  EXPECT_EQ(l1.joints, (std::vector<int>{1, 2}));
  EXPECT_EQ(l1.attitude_joints[0], 0);  // plan: attitude_joint 1
  EXPECT_LT((l1.goal - Eigen::Vector2d(170, 0) * kDeg).norm(), 1e-15);
  EXPECT_EQ(l1.duration, 5);
  EXPECT_TRUE(p.phases[1].wheel);
  EXPECT_EQ(p.phases[1].law->kind(), "rw_attitude");
  const SplitPtpLaw& l3 = lawOf<SplitPtpLaw>(p.phases[2]);
  EXPECT_EQ(l3.target.frame, TaskFrame::Inertial);
  EXPECT_EQ(l3.target.position, Eigen::Vector2d(-0.174, 2.69));
  EXPECT_EQ(l3.K_p, 10);
  EXPECT_EQ(l3.ramp_time, 2);
  const SplitPtpLaw& l4 = lawOf<SplitPtpLaw>(p.phases[3]);
  EXPECT_EQ(l4.target.frame, TaskFrame::A);
  EXPECT_EQ(p.phases[3].payload_mass, 10);
  EXPECT_EQ(p.phases[2].max_attitude_deg, 0.05);
  EXPECT_EQ(p.phases[1].max_wheel_torque, 1.0);
  EXPECT_EQ(p.phases[2].goal.kind, PhaseGoal::Kind::EndEffector);
  EXPECT_EQ(p.phases[0].goal.kind, PhaseGoal::Kind::Joints);
  EXPECT_TRUE(std::isnan(p.phases[0].goal.joints(0)));  // joint 1 is not part of Phase I's goal
}

// Keys a phase omits take the registry's declared defaults (one place per default).
TEST(PlanParser, DefaultsComeFromTheRegistry) {
  const Plan p = loadPlanString(paperPlan("  - {duration: 3, controller: far_transpose, goal: {ee: [-0.2, 0.5], frame: A}}\n"
                                          "  - {duration: 3, controller: split_ptp, attitude_joint: joint2, goal: {ee: [-0.2, 0.5], frame: A}}\n"),
                                kPlans + "inline.yaml");
  const ControllerSpec& far = controller("far_transpose");
  EXPECT_EQ(lawOf<FarTransposeLaw>(p.phases[0]).K_v, Eigen::Matrix2d::Identity() * far.param("kv")->default_value);
  EXPECT_EQ(lawOf<FarTransposeLaw>(p.phases[0]).ramp_time, far.param("ramp_time")->default_value);
  EXPECT_EQ(lawOf<SplitPtpLaw>(p.phases[1]).attitude_joints[0], 1);  // by name: joint2 is index 1
  EXPECT_EQ(p.phases[0].name, "phase1");
  EXPECT_EQ(p.phases[1].goal.tolerance, 1e-3);
}

TEST(PlanParser, ErrorsNameFileLineAndKey) {
  auto message = [](const std::string& text) {
    try {
      loadPlanString(text, kPlans + "bad.yaml");
    } catch (const PlanError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(paperPlan("  - {name: a, duration: 1, controller: hold}\n  - {name: a, duration: 1, controller: hold}\n"))
                .find("bad.yaml:5:12: phases[1].name: duplicate phase name 'a'"),
            std::string::npos);
  EXPECT_NE(message(paperPlan("  - {duration: 1, controller: hold, kp: 3}\n")).find("unknown key 'kp'"), std::string::npos);
  EXPECT_NE(message(paperPlan("  - {duration: 1, controller: split_ptp, kpp: 3, goal: {ee: [0, 1]}}\n"))
                .find("unknown key 'kpp' (did you mean 'kp'?"),
            std::string::npos);
  EXPECT_NE(message(paperPlan("  - {duration: 1, controller: joint_pd_quintic, goal: {joints_deg: [1, 2]}}\n"))
                .find("phases[0].goal.joints_deg: expected 3 values (one per controlled joint), got 2"),
            std::string::npos);
  EXPECT_NE(message(paperPlan("  - {duration: 1, controller: rns_pinv, goal: {ee: [0, 1], frame: A}}\n"))
                .find("controller 'rns_pinv' takes inertial targets only"),
            std::string::npos);
  EXPECT_NE(message(paperPlan("  - {duration: 1, controller: joint_pd_quintic, attitude_joint: 1, joints: [1, 2], goal: {joints_deg: [1, 2]}}\n"))
                .find("phases[0].attitude_joint: an attitude joint cannot also be in 'joints'"),
            std::string::npos);
}

TEST(SweepParser, CasesInOrderWithRegionsAndDeterministicRandomness) {
  const std::string text =
      "model: {urdf: ../paper_3r.urdf}\nlaws: [{controller: split_ptp, kp: 4}, {controller: far_transpose}]\n"
      "starts: {grid: {steps: [2, 1, 1]}, ranges_deg: [[-90, 90], [0, 0], [45, 45]]}\n"
      "targets: [{grid: {x: [0, 0.5, 2], y: [0, 0, 1]}}, {random: {count: 50, seed: 9, region: outside}}]\n";
  const SweepPlan pa = loadSweepString(text, RNSIM_MODELS_DIR "/sweeps/inline.yaml");
  const SweepSpec& s = pa.spec;
  const std::vector<SweepCase> cases = allCases(pa);
  EXPECT_EQ(pa.caseCount(), static_cast<long>(cases.size()));
  EXPECT_NEAR(s.r_ex, 1.0, 1e-12);
  EXPECT_NEAR(s.reach, 3.0, 1e-12);
  EXPECT_EQ(s.options.integrator.method, defaultSweepOptions().integrator.method);
  ASSERT_EQ(s.laws.size(), 2u);
  EXPECT_EQ(s.laws[0].params.number("kp"), 4);
  EXPECT_EQ(s.laws[1].params.number("kv"), controller("far_transpose").param("kv")->default_value);
  ASSERT_EQ(cases.size(), 2u * 52u * 2u);
  for (size_t i = 0; i < cases.size(); ++i) {
    const SweepCase& c = cases[i];
    EXPECT_EQ(c.id, static_cast<long>(i));
    EXPECT_EQ(c.law, static_cast<int>(i % 2));
    EXPECT_EQ(c.region, classifyTarget(s, c.target_A));
  }
  EXPECT_LT((cases[0].theta0 - Eigen::Vector3d(-90, 0, 45) * kDeg).norm(), 1e-15);
  EXPECT_LT((cases[104].theta0 - Eigen::Vector3d(90, 0, 45) * kDeg).norm(), 1e-15);
  EXPECT_EQ(cases[2].target_A, Eigen::Vector2d(0.5, 0));  // second grid target
  for (size_t i = 4; i < 104; ++i) {  // the outside shell [F, 1.2 F) of the first start
    const double r = cases[i].target_A.norm();
    EXPECT_GE(r, s.reach);
    EXPECT_LT(r, kOutsideShell * s.reach);
    EXPECT_EQ(cases[i].region, Region::OutsideReach);
  }
  const std::vector<SweepCase> b = allCases(loadSweepString(text, RNSIM_MODELS_DIR "/sweeps/inline.yaml"));
  for (size_t i = 0; i < cases.size(); ++i) EXPECT_EQ(cases[i].target_A, b[i].target_A);
}

TEST(SweepSummary, CountsPerLawAndRegionAndMedian) {
  std::vector<SweepRecord> recs;
  auto add = [&](const char* law, Region g, Outcome o, double t, double att) {
    SweepRecord r;
    r.id = static_cast<long>(recs.size());
    r.law = law;
    r.region = g;
    r.outcome = o;
    r.time_to_tol = t;
    r.max_attitude_deg = att;
    recs.push_back(r);
  };
  add("far_transpose", Region::Inside, Outcome::Reached, 3.0, 1e-9);
  add("split_ptp", Region::Inside, Outcome::Reached, 1.0, 2e-9);
  add("split_ptp", Region::Inside, Outcome::Reached, 5.0, 1e-12);
  add("split_ptp", Region::Inside, Outcome::Stalled, -1, 7e-9);
  add("split_ptp", Region::Between, Outcome::TimedOut, -1, 0);
  add("split_ptp", Region::Inside, Outcome::Reached, 2.0, 0);
  const std::vector<SweepSummaryRow> rows = summarize({"split_ptp", "far_transpose"}, recs);
  auto row = [&](const std::string& law, Region g) -> const SweepSummaryRow& {
    for (const auto& r : rows)
      if (r.law == law && r.region == g) return r;
    throw std::runtime_error("no row");
  };
  const SweepSummaryRow& si = row("split_ptp", Region::Inside);
  EXPECT_EQ(si.cases, 4);
  EXPECT_EQ(si.reached, 3);
  EXPECT_EQ(si.stalled, 1);
  EXPECT_EQ(si.median_time, 2.0);
  EXPECT_EQ(si.worst_attitude_deg, 7e-9);
  EXPECT_EQ(row("split_ptp", Region::Between).timed_out, 1);
  EXPECT_EQ(row("far_transpose", Region::Inside).median_time, 3.0);
  EXPECT_EQ(rows.front().law, "split_ptp");  // in the order of law_names
}
