// The paper's Table 2 task built programmatically, in both simulation modes, against
// the figures of CONVENTIONS.md.
#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "rnsim/sim/simulator.hpp"

using namespace rnsim;

namespace {
constexpr double kDeg = M_PI / 180;

std::vector<Phase> capturePhases() {
  std::vector<Phase> ph(4);
  JointQuinticLaw l1;
  l1.joints = {1, 2};
  l1.goal = Eigen::Vector2d(170 * kDeg, 0);
  l1.duration = 5;
  l1.attitude_joints = {0};
  ph[0].name = "I";
  ph[0].duration = 5;
  ph[0].law = makeLaw(l1);
  JointQuinticLaw l2;
  l2.joints = {0, 1, 2};
  l2.goal = Eigen::Vector3d(29 * kDeg, 170 * kDeg, 10 * kDeg);
  l2.duration = 15;
  ph[1].name = "II";
  ph[1].duration = 15;
  ph[1].law = makeLaw(RwAttitudeLaw{l2});
  ph[1].wheel = true;
  ph[1].goal.kind = PhaseGoal::Kind::Joints;
  ph[1].goal.joints = l2.goal;
  SplitPtpLaw l3;
  l3.target.position = Eigen::Vector2d(-0.174, 2.69);
  ph[2].name = "III";
  ph[2].duration = 10;
  ph[2].law = makeLaw(l3);
  SplitPtpLaw l4;
  l4.target = {EndEffectorTarget::Frame::A, Eigen::Vector2d(-0.2, -0.2)};
  ph[3].name = "IV";
  ph[3].duration = 15;
  ph[3].law = makeLaw(l4);
  ph[3].payload_mass = 10;
  return ph;
}

struct Figures {
  SimResult res;
  double theta1_end_I = 0;
};

Figures runCapture(SimMode mode) {
  SimOptions o;
  o.mode = mode;
  o.integrator.rtol = 1e-12;
  o.integrator.atol = 1e-14;
  Simulator sim(rnsim_test::paperModel(), o);
  std::vector<Phase> ph = capturePhases();
  Figures f;
  f.res = sim.run(Eigen::Vector3d(0, 30 * kDeg, 30 * kDeg), Eigen::Vector3d::Zero(), ph, [&](const Sample& s) {
    if (s.phase == 0) f.theta1_end_I = s.theta(0);
  });
  return f;
}
}  // namespace

class Capture : public ::testing::TestWithParam<SimMode> {};

TEST_P(Capture, MeetsConventionsFigures) {
  const bool kin = GetParam() == SimMode::Kinematic;
  const Figures f = runCapture(GetParam());
  const auto& p = f.res.phases;
  ASSERT_EQ(p.size(), 4u);
  EXPECT_NEAR(f.theta1_end_I / kDeg, -50.7, 0.05);
  EXPECT_LT(p[0].max_attitude_deg, kin ? 1e-12 : 1e-9);
  EXPECT_NEAR(p[1].peak_wheel_torque, 0.78, 0.01);
  EXPECT_EQ(p[1].time_saturated, 0.0);
  EXPECT_LT(p[1].max_attitude_deg, 1e-9);
  EXPECT_TRUE(p[1].goal_met);
  EXPECT_LT(p[2].max_attitude_deg, kin ? 1e-9 : 1e-6);
  EXPECT_LT(p[3].max_attitude_deg, kin ? 1e-9 : 1e-6);
  EXPECT_LT(p[2].final_error, 1e-6);
  EXPECT_LT(p[3].final_error, 1e-6);
  EXPECT_TRUE(p[2].goal_met && p[3].goal_met);
  EXPECT_FALSE(p[2].stalled || p[3].stalled);
}

TEST(Capture, WheelSaturatesWhenTheLimitIsLowAndNeverExceedsIt) {
  SimOptions o;
  o.mode = SimMode::Kinematic;
  Simulator sim(rnsim_test::paperModel(), o);
  std::vector<Phase> ph = capturePhases();
  ph.resize(2);
  ph[1].wheel_params.tau_max = 0.5;
  double peak = 0;
  const SimResult res = sim.run(Eigen::Vector3d(0, 30 * kDeg, 30 * kDeg), Eigen::Vector3d::Zero(), ph,
                                [&](const Sample& s) { peak = std::max(peak, std::abs(s.tau_rw)); });
  EXPECT_LE(peak, 0.5);
  EXPECT_GT(res.phases[1].time_saturated, 0.1);
  EXPECT_GT(res.phases[1].max_attitude_deg, 1e-3);  // the base now rotates
}

INSTANTIATE_TEST_SUITE_P(Modes, Capture, ::testing::Values(SimMode::Kinematic, SimMode::Dynamic),
                         [](const auto& info) { return std::string(simModeName(info.param)); });

TEST(Capture, SimulatorRunsTwiceFromTheSameModel) {
  // a capture adds the payload to the simulator's model; a second run must start from
  // the model it was given, and give the same figures
  SimOptions o;
  o.mode = SimMode::Kinematic;
  Simulator sim(rnsim_test::paperModel(), o);
  std::vector<Phase> a = capturePhases(), b = capturePhases();
  const Eigen::Vector3d th0(0, 30 * kDeg, 30 * kDeg);
  const SimResult r1 = sim.run(th0, Eigen::Vector3d::Zero(), a);
  const SimResult r2 = sim.run(th0, Eigen::Vector3d::Zero(), b);
  for (size_t i = 0; i < r1.phases.size(); ++i) {
    const double e1 = r1.phases[i].final_error, e2 = r2.phases[i].final_error;
    EXPECT_TRUE(e1 == e2 || (std::isnan(e1) && std::isnan(e2))) << i << ": " << e1 << " vs " << e2;
    EXPECT_EQ(r1.phases[i].max_attitude_deg, r2.phases[i].max_attitude_deg) << i;
  }
}
