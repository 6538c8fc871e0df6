// Ending stalled sweep cases early (StallWatch, SimOptions::stall_stop_window; both
// backends) and the lean samples of sweeps (SimOptions::lean_samples).
#include <gtest/gtest.h>

#include <cmath>

#include "rnsim/io/plan.hpp"
#include "rnsim/io/spatial_plan.hpp"
#include "rnsim/io/sweep.hpp"
#include "rnsim/sim/simulator.hpp"
#include "rnsim/sim/spatial_simulator.hpp"
#include "rnsim/sim/stall_watch.hpp"

using namespace rnsim;

namespace {
const double kNaN = std::nan("");

// Feeds StallWatch(window 1 s, after 2 s, limit 60 s, tol 1e-3, rel_tol 1e-3, dt 0.1) the
// samples (t, e(t), rho(t)) for t = 0, 0.1, ... up to t_end; the first stop time, or -1.
template <class E, class R>
double firstStop(E e, R rho, double t_end = 60) {
  StallWatch w(1.0, 2.0, 60, 1e-3, 1e-3, 0.1);
  for (int k = 0; k * 0.1 <= t_end + 1e-9; ++k) {
    const double t = k * 0.1;
    if (w.update(t, e(t), rho(t))) return t;
  }
  return -1;
}
}  // namespace

TEST(StallWatch, StopsAStalledCaseOneWindowAfterTheRamp) {
  // stalled from the start, error settling to 0.3 m (what is left to gain, 0.01 e^-3t, is
  // far below 10 % of the gap by t = 3 s): stops at after + window = 3 s
  const double t =
      firstStop([](double t) { return 0.3 + 0.01 * std::exp(-3 * t); }, [](double t) { return 1e-4 * std::exp(-t); });
  EXPECT_NEAR(t, 3.0, 1e-9);
}

TEST(StallWatch, WaitsForAWholeWindowOfStalledSamples) {
  // the drive ratio falls below 1e-3 after t = 10.05 s: the stop comes a window later,
  // at the 11th stalled sample
  const double t = firstStop([](double) { return 0.3; }, [](double t) { return 1e-3 * std::exp(-(t - 10.05)); });
  EXPECT_NEAR(t, 11.1, 1e-9);
}

TEST(StallWatch, NeverStopsWhileTheDriveGrowsOrTheCaseProgresses) {
  // rho small but growing: the posture leaves the stall set
  EXPECT_LT(firstStop([](double) { return 0.3; }, [](double t) { return 1e-5 * (1 + t); }), 0);
  // rho small, but the error falls 4 mm/s: extrapolated to 60 s that closes more than 10 %
  // of the gap at every t before 58.4 s
  EXPECT_LT(firstStop([](double t) { return 0.3 - 0.004 * t; }, [](double) { return 1e-4; }, 58), 0);
  // no drive ratio (no rate law with a target), or within tolerance (reached)
  EXPECT_LT(firstStop([](double) { return 0.3; }, [](double) { return kNaN; }), 0);
  EXPECT_LT(firstStop([](double) { return 5e-4; }, [](double) { return 1e-6; }), 0);
  // off
  StallWatch off(0, 0, 60, 1e-3, 1e-3, 0.1);
  for (int k = 0; k < 600; ++k) EXPECT_FALSE(off.update(k * 0.1, 0.3, 1e-9));
}

TEST(StallWatch, SlowProgressBelowTenPercentOfTheGapStillStops) {
  // 1e-5 m/s over the remaining ~57 s closes 0.6 mm of a 0.3 m gap: stalled
  const double t = firstStop([](double t) { return 0.3 - 1e-5 * t; }, [](double) { return 1e-4; });
  EXPECT_NEAR(t, 3.0, 1e-9);
}

namespace {
Plan stallPlan() { return loadPlan(RNSIM_MODELS_DIR "/plans/stall.yaml"); }
SimResult runPlan(const Plan& p, const SimOptions& o) {
  Simulator sim(p.model, o);
  return sim.run(p.theta0, p.dtheta0, p.phases, [](const Sample&) {});
}
}  // namespace

// models/plans/stall.yaml stalls short of its target (the end-of-phase test says so after
// 60 s); with the watch the phase ends as stalled long before, with the same verdict.
TEST(StallWatch, TheShippedStallPlanEndsEarlyWithTheSameVerdict) {
  const Plan p = stallPlan();
  SimOptions o = p.options;
  const SimResult full = runPlan(p, o);
  ASSERT_TRUE(full.phases[0].stalled);
  EXPECT_FALSE(full.phases[0].stopped_stalled);
  EXPECT_DOUBLE_EQ(full.phases[0].t_end, 60);
  o.stall_stop_window = 1.0;
  o.stall_stop_after = 2.0;
  const SimResult early = runPlan(p, o);
  const PhaseReport& r = early.phases[0];
  EXPECT_TRUE(r.stalled);
  EXPECT_TRUE(r.stopped_stalled);
  EXPECT_FALSE(r.goal_met);
  EXPECT_LT(r.t_end, 30) << "stopped at " << r.t_end << " s";
  EXPECT_LT(r.steps, full.phases[0].steps);
  // the error it stopped at is the final one to within 10 % of the gap to the tolerance
  EXPECT_LT(r.final_error - full.phases[0].final_error, 0.1 * (r.final_error - 1e-3));
}

// Lean samples skip the torques and L_total; everything a sweep row reads is bit-identical.
TEST(LeanSamples, SweepFiguresAreBitIdentical) {
  Plan p = loadPlan(RNSIM_MODELS_DIR "/plans/capture.yaml");
  p.options.mode = SimMode::Kinematic;  // as sweeps run
  std::vector<Phase> ptp{p.phases[2]};
  ptp[0].payload_mass = 0;
  auto run = [&](bool lean) {
    SimOptions o = p.options;
    o.lean_samples = lean;
    Simulator sim(p.model, o);
    std::vector<Sample> samples;
    const SimResult r = sim.run(p.theta0, p.dtheta0, ptp, [&](const Sample& s) { samples.push_back(s); });
    return std::make_pair(r, samples);
  };
  const auto full = run(false), lean = run(true);
  ASSERT_EQ(full.second.size(), lean.second.size());
  for (size_t i = 0; i < full.second.size(); ++i) {
    const Sample &a = full.second[i], &b = lean.second[i];
    ASSERT_EQ(a.t, b.t);
    ASSERT_EQ(a.phi_b, b.phi_b);
    ASSERT_TRUE((a.theta.array() == b.theta.array()).all());
    ASSERT_EQ(a.ee_error, b.ee_error);
    ASSERT_EQ(a.sigma_min, b.sigma_min);
    ASSERT_EQ(a.drive_ratio, b.drive_ratio);
    EXPECT_TRUE(std::isnan(b.L_total));
    EXPECT_TRUE(b.tau.array().isNaN().all());
    EXPECT_TRUE(std::isfinite(a.L_total));
  }
  EXPECT_EQ(full.first.phases[0].final_error, lean.first.phases[0].final_error);
  EXPECT_EQ(full.first.phases[0].steps, lean.first.phases[0].steps);
  EXPECT_EQ(full.first.phases[0].max_attitude_deg, lean.first.phases[0].max_attitude_deg);
}

TEST(StallWatch, SweepFilesTakeTheWindowAndRefuseBadValues) {
  const std::string base =
      "model: {urdf: ../paper_3r.urdf}\nlaws: [{controller: split_ptp}]\n"
      "starts: {random: {count: 2}}\ntargets: {random: {count: 2}}\n";
  const std::string path = RNSIM_MODELS_DIR "/sweeps/inline.yaml";
  EXPECT_EQ(loadSweepString(base, path).spec.stall_stop_window, 0);
  EXPECT_EQ(loadSweepString(base + "stall_stop_window: 1.5\n", path).spec.stall_stop_window, 1.5);
  try {
    loadSweepString(base + "stall_stop_window: -1\n", path);
    FAIL() << "accepted a negative window";
  } catch (const PlanError& e) {
    EXPECT_NE(std::string(e.what()).find("inline.yaml:5:20: stall_stop_window: must be >= 0"), std::string::npos)
        << e.what();
  }
  const std::string spatial =
      "model: {urdf: ../sat7.urdf}\nstall_stop_window: 1\nlaws: [{controller: far_transpose}]\n"
      "starts: {random: {count: 2}}\ntargets: {random: {count: 2}}\n";
  const SweepPlan sp = loadSweepString(spatial, path);  // spatial sweeps take it too
  ASSERT_TRUE(sp.spatial);
  EXPECT_EQ(sp.spatial->stall_stop_window, 1);
  EXPECT_EQ(sp.spec.stall_stop_window, 1);  // what the CSV's fingerprint and the summary read
}

namespace {
// The stall plan's task (far_transpose, a target outside R_ex) on the planar robot read by
// the spatial backend.
spatial::Plan spatialStallPlan() {
  return spatial::loadPlanString(
      "model: {urdf: ../paper_3r.urdf, backend: spatial}\ninitial: {joints_deg: [61.794, 33.501, 61.393]}\n"
      "simulation: {mode: kinematic, output_dt: 0.05}\nintegrator: {method: bdf, rtol: 1.0e-10, atol: 1.0e-12}\n"
      "phases:\n  - {name: ptp, duration: 60, controller: far_transpose, kv: 10, ramp_time: 2,\n"
      "     goal: {ee: [1.2387, -0.7667, 0], frame: A, tolerance: 0.001}}\n",
      RNSIM_MODELS_DIR "/plans/inline.yaml");
}
}  // namespace

// A spatial sweep's stall_stop_window reaches its cases (spatial::runCase, with the law's
// ramp_time as the wait): the stall case ends early, stalled as in the full run.
TEST(StallWatch, SpatialSweepCasesEndEarlyWithTheSameOutcome) {
  const std::string base =
      "model: {urdf: ../paper_3r.urdf, backend: spatial}\ntime_limit: 60\n"
      "laws: [{controller: far_transpose, kv: 10, ramp_time: 2}]\n"
      "starts: {random: {count: 1, seed: 1}}\ntargets: [{random: {count: 1, seed: 2, region: inside}}]\n";
  const std::string path = RNSIM_MODELS_DIR "/sweeps/inline.yaml";
  const SweepPlan full_plan = loadSweepString(base, path), early_plan = loadSweepString(base + "stall_stop_window: 1\n", path);
  SweepCase c;  // the stall plan's case
  c.theta0 = Eigen::Vector3d(61.794, 33.501, 61.393) * M_PI / 180;
  c.target_A = Eigen::Vector3d(1.2387, -0.7667, 0);
  const CaseResult full = full_plan.runner()(c), early = early_plan.runner()(c);
  ASSERT_EQ(full.outcome, Outcome::Stalled) << full.message;
  EXPECT_EQ(early.outcome, Outcome::Stalled) << early.message;
  EXPECT_LT(early.steps, full.steps);
  EXPECT_LT(early.final_error - full.final_error, 0.1 * (early.final_error - 1e-3));
}

// Spatial lean samples skip the frames, momenta and energy; what a sweep row reads is
// bit-identical.
TEST(LeanSamples, SpatialSweepFiguresAreBitIdentical) {
  const spatial::Plan p = spatialStallPlan();
  std::vector<spatial::TorquePhase> ph = p.phases;
  ph[0].duration = 10;
  auto run = [&](bool lean) {
    spatial::SimOptions o = p.options;
    o.lean_samples = lean;
    spatial::Simulator sim(p.model, o);
    std::vector<spatial::Sample> samples;
    const spatial::SimResult r = sim.run(p.initial, ph, [&](const spatial::Sample& s) { samples.push_back(s); });
    return std::make_pair(r, samples);
  };
  const auto full = run(false), lean = run(true);
  ASSERT_EQ(full.second.size(), lean.second.size());
  for (size_t i = 0; i < full.second.size(); ++i) {
    const spatial::Sample &a = full.second[i], &b = lean.second[i];
    ASSERT_EQ(a.t, b.t);
    ASSERT_TRUE((a.quaternion.array() == b.quaternion.array()).all());
    ASSERT_TRUE((a.theta.array() == b.theta.array()).all());
    ASSERT_EQ(a.ee_error, b.ee_error);
    ASSERT_EQ(a.sigma_min, b.sigma_min);
    ASSERT_EQ(a.drive_ratio, b.drive_ratio);
    EXPECT_TRUE(std::isnan(b.energy) && b.L.array().isNaN().all() && b.frames.size() == 0);
    EXPECT_TRUE(std::isfinite(a.energy));
  }
  const spatial::PhaseReport &a = full.first.phases[0], &b = lean.first.phases[0];
  EXPECT_EQ(a.final_ee_error, b.final_ee_error);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.max_attitude_change_deg, b.max_attitude_change_deg);
  EXPECT_EQ(a.min_sigma, b.min_sigma);
}

// The stall plan's task on the planar robot read by the spatial backend (its far_transpose
// stalls 0.261 m short, as the planar one does): the spatial phase runner's StallWatch ends
// it early as stalled, with the same verdict, as the planar runner does.
TEST(StallWatch, ASpatialPhaseEndsEarlyWithTheSameVerdict) {
  const spatial::Plan p = spatialStallPlan();
  auto run = [&](double window) {
    spatial::SimOptions o = p.options;
    o.stall_stop_window = window;
    o.stall_stop_after = 2.0;
    spatial::Simulator sim(p.model, o);
    return sim.run(p.initial, p.phases).phases[0];
  };
  const spatial::PhaseReport full = run(0), early = run(1.0);
  ASSERT_TRUE(full.stalled);
  EXPECT_FALSE(full.stopped_stalled);
  EXPECT_DOUBLE_EQ(full.t_end, 60);
  EXPECT_TRUE(early.stalled);
  EXPECT_TRUE(early.stopped_stalled);
  EXPECT_FALSE(early.goal_met);
  EXPECT_LT(early.t_end, 30) << "stopped at " << early.t_end << " s";
  EXPECT_LT(early.steps, full.steps);
  EXPECT_LT(early.final_ee_error - full.final_ee_error, 0.1 * (early.final_ee_error - 1e-3));
}
