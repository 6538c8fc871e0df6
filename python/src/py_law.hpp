// A phase law written in Python: f(t, theta, terms) -> theta_dot, behind rnsim::RateLaw.
#pragma once

#include "bindings.hpp"

namespace rnsim_py {

/// Default step [s] of the central finite difference that gives a Python law's time
/// derivative along the motion (dynamic mode's servo feed-forward).
constexpr double kPythonLawFdStep = 1e-6;

/// Calls a Python callable with the GIL held. Its exceptions propagate (with their
/// traceback) through the simulator to the caller of rnsim.run. Its task Jacobian (for the
/// sigma_min column) is the terms' J.
class PythonLaw final : public rnsim::RateLaw {
 public:
  PythonLaw(py::function f, rnsim::TaskFrame frame, std::string name, double fd_step)
      : f_(std::move(f)), frame_(frame), name_(std::move(name)), h_(fd_step) {}
  ~PythonLaw() override {
    py::gil_scoped_acquire gil;
    f_ = py::function();
  }
  const std::string& kind() const override { return name_; }
  rnsim::TaskFrame taskFrame() const override { return frame_; }
  rnsim::PhaseState begin(const rnsim::PlanarTerms&) const override { return {}; }
  void rates(const rnsim::PlanarTerms& terms, const rnsim::PhaseState&, double t, rnsim::LawWorkspace&,
             Eigen::VectorXd& dtheta) const override {
    dtheta = call(t, terms);
  }
  void rates(const rnsim::PlanarTermsTpl<rnsim::DualD>& terms, const rnsim::PhaseState&, const rnsim::DualD& t,
             rnsim::LawWorkspaceTpl<rnsim::DualD>&, rnsim::VectorXdual& dtheta) const override;
  const Eigen::Matrix2Xd& taskJacobian(const rnsim::PlanarTerms& terms, rnsim::LawWorkspace& ws) const override {
    ws.J_far = terms.J;
    return ws.J_far;
  }
  const rnsim::EndEffectorTarget* target() const override { return nullptr; }

 private:
  Eigen::VectorXd call(double t, const rnsim::PlanarTerms& terms) const;
  py::function f_;
  rnsim::TaskFrame frame_;
  std::string name_;
  double h_;
};

LawHandle makePythonLaw(py::function f, const std::string& frame, const std::string& name, double fd_step);

}  // namespace rnsim_py
