// The paper's capture task from C++: the equivalent of examples/python/capture.py.
// Loads models/plans/capture.yaml, simulates it, prints each phase's figures and writes
// the trajectory CSV (the CLI's bytes) next to the working directory.
//
//   build/examples/cpp/rnsim_example_capture [PLAN.yaml] [OUT.csv]
#include <cstdio>
#include <string>

#include "rnsim/rnsim.hpp"

int main(int argc, char** argv) {
  const std::string plan_path = argc > 1 ? argv[1] : RNSIM_MODELS_DIR "/plans/capture.yaml";
  const std::string csv_path = argc > 2 ? argv[2] : "capture-cpp.csv";
  try {
    const rnsim::Plan plan = rnsim::loadPlan(plan_path);
    rnsim::AtomicFile file(csv_path);  // replaced only when the run completes
    rnsim::CsvWriter csv(file, plan.model, plan.phases);
    rnsim::Simulator sim(plan.model, plan.options);
    const rnsim::SimResult res = sim.run(plan.theta0, plan.dtheta0, plan.phases, [&](const rnsim::Sample& s) { csv.write(s); });
    file.commit();
    bool ok = res.constraints_ok();
    for (const rnsim::PhaseReport& p : res.phases) {
      std::printf("phase %3s (%s): max |phi_b| %.3g deg, peak |tau_RW| %.3g N m, goal %s\n", p.name.c_str(),
                  p.controller.c_str(), p.max_attitude_deg, p.peak_wheel_torque, p.goal_met ? "met" : "missed");
      ok = ok && (!p.has_goal || p.goal_met);
    }
    std::printf("csv: %s (%ld rows)\n", csv_path.c_str(), csv.rows());
    return ok ? 0 : 1;
  } catch (const rnsim::Error& e) {
    std::fprintf(stderr, "rnsim_example_capture: %s\n", e.what());
    return 2;
  }
}
