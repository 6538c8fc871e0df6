// A user's program against the installed rnsim, through the umbrella header alone: load
// the paper's robot, evaluate eq. (1), integrate one second with CVODE, and run a plan
// with a registry controller through the simulator.
#include <iostream>
#include <rnsim/rnsim.hpp>

int main() {
  const rnsim::Model model = rnsim::loadUrdf(RNSIM_MODELS_DIR "/paper_3r.urdf");
  rnsim::Data data(model);
  Eigen::Vector4d r(0, 0, M_PI / 6, M_PI / 6);
  rnsim::reducedDynamics(model, data, r, Eigen::Vector4d::Zero(), Eigen::Vector2d::Zero());
  std::cout << "rnsim " << RNSIM_VERSION_STRING << ": m~w = " << data.Ht(0, 0) << " kg m^2\n";
  rnsim::ReducedSystem sys(model, Eigen::Vector2d::Zero());
  rnsim::Integrator integ(sys.size(), [&](double t, const auto& y, auto yd) { sys.rhs(t, y, yd); });
  Eigen::VectorXd y = Eigen::VectorXd::Zero(sys.size());
  y(5) = 0.1;
  integ.reset(0, y);
  integ.advance(1.0, y);
  std::cout << "steps: " << integ.stats().steps << "\n";
  const rnsim::Plan plan = rnsim::loadPlan(RNSIM_MODELS_DIR "/plans/rns_joint_ptp.yaml");
  rnsim::Simulator sim(plan.model, plan.options);
  const rnsim::SimResult res = sim.run(plan.theta0, plan.dtheta0, plan.phases);
  std::cout << "plan '" << plan.name << "' with " << rnsim::controllers().size() << " registered controllers: goal "
            << (res.phases.at(0).goal_met ? "met" : "missed") << "\n";
  return res.phases.at(0).goal_met ? 0 : 1;
}
