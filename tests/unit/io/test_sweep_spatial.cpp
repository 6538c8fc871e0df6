// Sweeps of spatial robots: the 3-D targets, the reach, the cases run by the spatial
// simulator with the 3-D PTP laws, the shared engine's determinism.
#include <gtest/gtest.h>

#include <random>

#include "rnsim/errors.hpp"
#include "rnsim/io/sweep.hpp"
#include "rnsim/io/urdf.hpp"
#include "rnsim/spatial.hpp"

using namespace rnsim;

namespace {

// sat7: 2 starts x (6 random targets + a 2 x 2 x 2 grid) x 2 laws.
const char* kSweep3d =
    "model: {urdf: ../sat7.urdf}\ntime_limit: 5\n"
    "laws: [{controller: split_ptp, kp: 10, attitude_joints: [1, 2, 3]}, {controller: far_transpose, kv: 10}]\n"
    "starts: {random: {count: 2, seed: 3}, ranges_deg: [[-20, 20], [10, 50], [-20, 20], [-80, -40], [-20, 20], [20, 60], "
    "[-20, 20]]}\n"
    "targets: [{random: {count: 3, seed: 4, region: inside}}, {random: {count: 3, seed: 5, region: outside}},\n"
    "          {grid: {x: [-0.5, 0.5, 2], y: [0, 0.4, 2], z: [1.2, 1.6, 2]}}]\n";

SweepPlan plan3d(const std::string& yaml = kSweep3d) {
  return loadSweepString(yaml, RNSIM_MODELS_DIR "/sweeps/inline.yaml");
}

// The end effector in frame {A} at posture theta.
Eigen::Vector3d eeInA(const spatial::Model& m, const Eigen::VectorXd& theta) {
  spatial::Data d(m);
  spatial::SpatialTerms t(m.nj());
  Eigen::VectorXd s(4 + m.nj());
  s << 0, 0, 0, 1, theta;
  spatial::computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), TaskFrame::A, t);
  return t.x;
}

}  // namespace

TEST(SpatialSweep, TargetsAreThreeDimensionalAndClassifiedByTheReach) {
  const SweepPlan p = plan3d();
  ASSERT_EQ(p.backend, Backend::Spatial);
  ASSERT_TRUE(p.spatial);
  EXPECT_EQ(p.targets.count, 6 + 8);
  const std::vector<SweepCase> all = allCases(p);
  ASSERT_EQ(static_cast<long>(all.size()), 2 * 14 * 2);
  const double F = p.spatial->reach;
  for (size_t i = 0; i < all.size(); ++i) {
    const SweepCase& c = all[i];
    ASSERT_EQ(c.target_A.size(), 3);
    ASSERT_EQ(c.theta0.size(), 7);
    const double r = c.target_A.norm();
    EXPECT_EQ(c.region, r < F ? Region::Inside : Region::OutsideReach);
    const size_t target = (i / 2) % 14;
    if (target < 3) EXPECT_LT(r, F);                                    // region inside
    if (target >= 3 && target < 6) EXPECT_TRUE(r >= F && r < kOutsideShell * F) << r;  // the shell
  }
  EXPECT_EQ(all[12].target_A, Eigen::Vector3d(-0.5, 0, 1.2));  // the grid's first point (z fastest)
  EXPECT_EQ(all[14].target_A, Eigen::Vector3d(-0.5, 0, 1.6));
  // the header names the third coordinate and no accessible disc
  const std::string h = sweepCsvHeader(p);
  EXPECT_NE(h.find("target_A_x_m,target_A_y_m,target_A_z_m,region"), std::string::npos) << h;
  EXPECT_EQ(h.find("r_ex_m"), std::string::npos) << h;
}

TEST(SpatialSweep, ChainReachBoundsTheEndEffectorDistanceFromJointOne) {
  const spatial::Model m = spatial::loadUrdf(RNSIM_MODELS_DIR "/sat7.urdf");
  const double F = spatial::chainReach(m);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    Eigen::VectorXd th(m.nj());
    for (int k = 0; k < m.nj(); ++k) th(k) = u(rng);
    const double r = eeInA(m, th).norm();
    EXPECT_LE(r, F * (1 + 1e-12));
    worst = std::max(worst, r);
  }
  // the bound is nearly attained (the arm stretched): random postures come close to it
  EXPECT_GT(worst, 0.9 * F);
}

TEST(SpatialSweep, NearbyTargetsAreReachedReactionlesslyAndFarOnesAreNot) {
  std::string yaml = kSweep3d;
  yaml.replace(yaml.find("time_limit: 5"), 13, "time_limit: 40");
  const SweepPlan p = plan3d(yaml);
  const std::vector<SweepCase> all = allCases(p);
  SweepCase c = all[0];
  const Eigen::Vector3d x0 = eeInA(p.spatial->model, c.theta0);
  for (int law = 0; law < 2; ++law) {
    c.law = law;
    c.target_A = x0 + Eigen::Vector3d(0.05, -0.03, 0.04);
    const CaseResult r = p.runner()(c);
    EXPECT_EQ(r.outcome, Outcome::Reached) << law << " " << r.message << " error " << r.final_error;
    EXPECT_LT(r.final_error, 1e-3);
    EXPECT_GT(r.time_to_tol, 0);
    EXPECT_LT(r.max_attitude_deg, 1e-8);  // kinematic mode: reactionless to the integration error
    EXPECT_GT(r.min_sigma, 0);
    // the case ended where it reached the tolerance: the final posture is there
    ASSERT_EQ(r.theta_final.size(), 7);
    EXPECT_LT((eeInA(p.spatial->model, r.theta_final) - c.target_A).norm(), 1e-3);
    // a target beyond the reach is never reached; the base stays still all the same
    c.target_A = x0.normalized() * 1.1 * p.spatial->reach;
    const CaseResult far = p.runner()(c);
    EXPECT_NE(far.outcome, Outcome::Reached) << law;
    EXPECT_GT(far.final_error, 0.05 * p.spatial->reach);
    EXPECT_LT(far.max_attitude_deg, 1e-8);
  }
}

TEST(SpatialSweep, ResultsDoNotDependOnTheThreadCount) {
  const SweepPlan p = plan3d();
  std::vector<SweepCase> cases = allCases(p);
  cases.resize(12);
  const std::vector<CaseResult> a = runSweep(p.runner(), cases, 1), b = runSweep(p.runner(), cases, 2);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(sweepCsvRow(p, cases[i], a[i]), sweepCsvRow(p, cases[i], b[i]));
}

TEST(SpatialSweep, BadSpatialSweepFilesNameTheKey) {
  auto fails = [](const std::string& yaml, const std::string& what) {
    try {
      plan3d(yaml);
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const PlanError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  const std::string head = "model: {urdf: ../sat7.urdf}\nstarts: {random: {count: 1}}\n";
  fails(head + "laws: [{controller: far_transpose}]\ntargets: {grid: {x: [0, 1, 2], y: [0, 1, 2]}}\n",
        "targets.grid: missing key 'z': a spatial robot's target grid is x, y, z");  // a planar grid
  fails(head + "laws: [{controller: split_ptp, attitude_joint: 1}]\ntargets: {random: {count: 1}}\n",
        "laws[0].attitude_joint: expected 3 joints (numbers or names), got '1'");  // the old planar spelling
  fails(head + "laws: [{controller: rns_pinv}]\ntargets: {random: {count: 1}}\n", "unknown value 'rns_pinv'");
  fails(head + "laws: [{controller: far_transpose}]\ntargets: {random: {count: 1, region: between}}\n",
        "unknown value 'between'");  // no accessible disc in 3-D
  fails(head + "laws: [{controller: split_ptp, attitude_joints: [1, 1, 2]}]\ntargets: {random: {count: 1}}\n",
        "joint listed twice");
}

TEST(SpatialSweep, AutoAttitudeJointsAreEachCasesBestConditionedBlock) {
  const std::string head = "model: {urdf: ../sat7.urdf}\ntime_limit: 3\n";
  const std::string rest =
      "starts: {random: {count: 3, seed: 5}, ranges_deg: [[15, 25], [-3, 3], [25, 35], [-3, 3], [-45, -35], "
      "[-3, 3], [5, 15]]}\ntargets: {grid: {x: [0.2, 0.2, 1], y: [0.1, 0.1, 1], z: [1.6, 1.6, 1]}}\n";
  // a row without its last two fields (the sweep's fingerprint, which differs, and the shard)
  auto body = [](const std::string& row) { return row.substr(0, row.rfind(',', row.rfind(',') - 1)); };
  int not_first = 0;
  const SweepPlan autop = plan3d(head + "laws: [{controller: split_ptp, kp: 10, attitude_joints: auto}]\n" + rest);
  const std::vector<SweepCase> cases = allCases(autop);
  ASSERT_EQ(cases.size(), 3u);
  const spatial::Model& m = autop.spatial->model;
  for (const SweepCase& c : cases) {
    spatial::Data d(m);
    spatial::SpatialTerms t(m.nj());
    Eigen::VectorXd s(4 + m.nj());
    s << 0, 0, 0, 1, c.theta0;
    spatial::computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), TaskFrame::Inertial, t);
    const auto best = bestAttitudeJoints<3>(t.Hwm);
    not_first += best != AttitudeJoints<3>{0, 1, 2};
    const std::string joints = "[" + std::to_string(best[0] + 1) + ", " + std::to_string(best[1] + 1) + ", " +
                               std::to_string(best[2] + 1) + "]";
    const SweepPlan fixed = plan3d(head + "laws: [{controller: split_ptp, kp: 10, attitude_joints: " + joints + "}]\n" + rest);
    const CaseResult a = autop.runner()(c), b = fixed.runner()(c);
    EXPECT_EQ(a.outcome, b.outcome) << joints;
    EXPECT_EQ(a.message, b.message) << joints;  // a case that fails fails alike
    EXPECT_EQ(body(sweepCsvRow(autop, c, a)), body(sweepCsvRow(fixed, c, b))) << joints;
    EXPECT_EQ(a.final_error, b.final_error) << joints;
    EXPECT_EQ(a.steps, b.steps);
  }
  EXPECT_GT(not_first, 0);  // near joints 2, 4, 6 at 0 the first three joints are not the best
}
