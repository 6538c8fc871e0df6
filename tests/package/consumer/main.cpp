// A user's program against the installed rnsim: load the paper's robot, evaluate eq. (1)
// and integrate one second with CVODE.
#include <iostream>
#include <rnsim/io/urdf.hpp>
#include <rnsim/rnsim.hpp>
#include <rnsim/sim/integrator.hpp>
#include <rnsim/sim/systems.hpp>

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
  return 0;
}
