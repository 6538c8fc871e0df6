// Random search for start/target pairs where the transposed-Jacobian PTP laws (6) and
// (8) stall short of the target (J^T dx = 0 with dx != 0) on the paper's robot, in
// kinematic mode. Usage: rnsim_stall_search [seed] [trials]. Prints each stall found.
#include <cstdio>
#include <cstdlib>

#include "fixtures.hpp"
#include "rnsim/sim/sweep.hpp"

using namespace rnsim;

int main(int argc, char** argv) {
  const int seed = argc > 1 ? std::atoi(argv[1]) : 1;
  const int trials = argc > 2 ? std::atoi(argv[2]) : 200;
  const Model m = rnsim_test::paperModel();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), radius(1.2, 2.5);
  SimOptions o;
  o.mode = SimMode::Kinematic;
  o.integrator.rtol = 1e-10;
  o.integrator.atol = 1e-12;
  o.output_dt = 1.0;
  for (int trial = 0; trial < trials; ++trial) {
    // drawn last joint first: the order GCC evaluated Vector3d(angle(rng), angle(rng),
    // angle(rng)) in when this search found the stall pinned in test_diagnostics.cpp (a
    // call's arguments are evaluated in an unspecified order; clang goes left to right)
    const double th3 = angle(rng), th2 = angle(rng), th1 = angle(rng);
    const Eigen::Vector3d th(th1, th2, th3);
    if (std::abs(th(2)) < 10 * M_PI / 180 || std::abs(th(2)) > 170 * M_PI / 180) continue;
    const double a = angle(rng), r = radius(rng);
    const Eigen::Vector2d target(r * std::cos(a), r * std::sin(a));
    for (const char* kind : {"split_ptp", "far_transpose"}) {
      std::vector<Phase> ph(1);
      ph[0].name = "ptp";
      ph[0].duration = 60;
      EndEffectorTarget tg{EndEffectorTarget::Frame::A, target};
      SweepLaw sl;
      sl.kind = kind;  // K = 10, attitude joint 1; alpha ramp 2 s for (8), none for (6)
      sl.params.numbers["ramp_time"] = sl.kind == "split_ptp" ? 2.0 : 0.0;
      ph[0].law = makePtpLaw(sl, tg, m);
      Simulator sim(m, o);
      Eigen::Vector3d fin;
      const SimResult res = sim.run(th, Eigen::Vector3d::Zero(), ph, [&](const Sample& s) { fin = s.theta; });
      const PhaseReport& p = res.phases[0];
      if (p.stalled)
        std::printf("%-13s start [%.4f %.4f %.4f] rad  target {A} [%.4f %.4f] m  error %.4f m  |J^T dx| %.2g  "
                    "stall posture [%.2f %.2f %.2f] deg\n",
                    kind, th(0), th(1), th(2), target(0), target(1), p.final_error, p.final_drive,
                    fin(0) * 180 / M_PI, fin(1) * 180 / M_PI, fin(2) * 180 / M_PI);
    }
  }
  return 0;
}
