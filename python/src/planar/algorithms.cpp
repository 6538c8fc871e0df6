// The planar algorithms as free functions on (model, data, q[, v[, tau]]), Pinocchio's
// style: each checks shapes (ValueError), runs the C++ algorithm, leaves its results in
// data and returns them as NumPy arrays.
#include "bindings.hpp"

namespace rnsim_py {

namespace {

using Vec = Eigen::VectorXd;
using RefV = const Eigen::Ref<const Eigen::VectorXd>&;

void fk(const rnsim::Model& m, rnsim::Data& d, RefV q, const char* fn) {
  checkSize(fn, "q", q.size(), m.nq());
  rnsim::forwardKinematics(m, d, q);
}

// forward kinematics and velocities at (q, v), shapes checked
void fkv(const rnsim::Model& m, rnsim::Data& d, RefV q, RefV v, const char* fn) {
  fk(m, d, q, fn);
  checkSize(fn, "v", v.size(), m.nq());
  rnsim::forwardVelocities(m, d, v);
}

int frameOf(const rnsim::Model& m, const py::object& frame) {
  if (py::isinstance<py::str>(frame)) return m.frameIndex(frame.cast<std::string>());
  const int f = frame.cast<int>();
  if (f < 0 || f >= static_cast<int>(m.frames.size()))
    throw py::index_error("frame index " + std::to_string(f) + " is not in [0, " + std::to_string(m.frames.size()) + ")");
  return f;
}

void bindRigidBody(py::module_& m) {
  m.def(
      "forward_kinematics",
      [](const rnsim::Model& mo, rnsim::Data& d, RefV q) {
        fk(mo, d, q, "forward_kinematics");
        return Eigen::Matrix2Xd(d.origin);
      },
      py::arg("model"), py::arg("data"), py::arg("q"),
      "Body angles, origins, CoMs and the end-effector at q (nq); returns the body origins (2 x nb) [m]. "
      "data.com, data.angle, data.ee are filled too.");
  m.def(
      "mass_matrix",
      [](const rnsim::Model& mo, rnsim::Data& d, RefV q) {
        fk(mo, d, q, "mass_matrix");
        return Eigen::MatrixXd(rnsim::massMatrix(mo, d));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), "The mass matrix H(q) (nq x nq), also in data.H.");
  m.def(
      "nonlinear_effects",
      [](const rnsim::Model& mo, rnsim::Data& d, RefV q, RefV v) {
        fkv(mo, d, q, v, "nonlinear_effects");
        return Vec(rnsim::nonlinearEffects(mo, d));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"),
      "Velocity-dependent generalized forces c(q, v) (nq; no gravity in orbit), also in data.c.");
  auto fd = [](bool aba) {
    return [aba](const rnsim::Model& mo, rnsim::Data& d, RefV q, RefV v, RefV tau, double tau_rw) {
      const char* fn = aba ? "forward_dynamics_aba" : "forward_dynamics";
      checkSize(fn, "q", q.size(), mo.nq());
      checkSize(fn, "v", v.size(), mo.nq());
      checkSize(fn, "tau", tau.size(), mo.nj());
      return Vec(aba ? rnsim::forwardDynamicsAba(mo, d, q, v, tau_rw, tau) : rnsim::forwardDynamics(mo, d, q, v, tau_rw, tau));
    };
  };
  m.def("forward_dynamics", fd(false), py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("tau"),
        py::arg("tau_rw") = 0.0,
        "Accelerations qdd (nq) of the free-floating robot under joint torques tau (nj) [N m or N] and a "
        "reaction-wheel torque tau_rw [N m] on the base: H qdd + c = [0, 0, tau_rw, tau]; dense Cholesky. "
        "Also in data.qdd.");
  m.def("forward_dynamics_aba", fd(true), py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"),
        py::arg("tau"), py::arg("tau_rw") = 0.0,
        "As forward_dynamics, by the O(n) articulated-body algorithm (the same result to rounding).");
  m.def(
      "com",
      [](const rnsim::Model& mo, rnsim::Data& d, RefV q) {
        fk(mo, d, q, "com");
        return Eigen::Vector2d(rnsim::centerOfMass(mo, d));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), "System centre of mass [m] at q.");
  m.def(
      "centroidal_momentum",
      [](const rnsim::Model& mo, rnsim::Data& d, RefV q, RefV v) {
        fkv(mo, d, q, v, "centroidal_momentum");
        return py::make_tuple(Eigen::Vector2d(rnsim::linearMomentum(mo, d)), rnsim::angularMomentumAboutCom(mo, d));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"),
      "(linear momentum [kg m/s] (2,), angular momentum about the system CoM [N m s]) of the bodies in the inertial "
      "frame (add a wheel's stored momentum for the total).");
  m.def(
      "kinetic_energy",
      [](const rnsim::Model& mo, rnsim::Data& d, RefV q, RefV v) {
        fkv(mo, d, q, v, "kinetic_energy");
        return rnsim::kineticEnergy(mo, d);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), "Kinetic energy of the bodies [J].");
}

void bindFrames(py::module_& m) {
  m.def(
      "frame_position",
      [](const rnsim::Model& mo, rnsim::Data& d, RefV q, const py::object& frame) {
        fk(mo, d, q, "frame_position");
        return Eigen::Vector2d(rnsim::framePosition(mo, d, frameOf(mo, frame)));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("frame"),
      "Inertial position [m] of a named frame (name or index) at q.");
  m.def(
      "frame_jacobian",
      [](const rnsim::Model& mo, rnsim::Data& d, RefV q, const py::object& frame) {
        fk(mo, d, q, "frame_jacobian");
        Eigen::Matrix2Xd J(2, mo.nq());
        rnsim::frameJacobian(mo, d, frameOf(mo, frame), J);
        return J;
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("frame"),
      "Jacobian (2 x nq) of a frame's inertial position with respect to q (base translation not eliminated; see "
      "generalized_jacobian for the momentum-conserving one).");
}

void bindPlanarReduced(py::module_& m) {
  m.def(
      "reduced_dynamics",
      [](const rnsim::Model& mo, rnsim::Data& d, RefV r, RefV rd, const Eigen::Vector2d& com) {
        checkSize("reduced_dynamics", "r", r.size(), mo.nj() + 1);
        checkSize("reduced_dynamics", "rd", rd.size(), mo.nj() + 1);
        rnsim::reducedDynamics(mo, d, r, rd, com);
        return py::make_tuple(Eigen::MatrixXd(d.Ht), Vec(d.ct));
      },
      py::arg("model"), py::arg("data"), py::arg("r"), py::arg("rd"), py::arg("com") = Eigen::Vector2d::Zero(),
      "The terms of eq. (1) with the base translation eliminated (zero linear momentum, system CoM fixed at com "
      "[m]): returns (H~ (1+nj square), c~ (1+nj)) at the reduced state r = [phi_b, theta], rd = its rates. "
      "data.q, data.qd hold the full state.");
  auto rfd = [](bool aba) {
    return [aba](const rnsim::Model& mo, rnsim::Data& d, RefV r, RefV rd, RefV tau, double tau_rw,
                 const Eigen::Vector2d& com) {
      const char* fn = aba ? "reduced_forward_dynamics_aba" : "reduced_forward_dynamics";
      checkSize(fn, "r", r.size(), mo.nj() + 1);
      checkSize(fn, "rd", rd.size(), mo.nj() + 1);
      checkSize(fn, "tau", tau.size(), mo.nj());
      return Vec(aba ? rnsim::reducedForwardDynamicsAba(mo, d, r, rd, com, tau_rw, tau)
                     : rnsim::reducedForwardDynamics(mo, d, r, rd, com, tau_rw, tau));
    };
  };
  m.def("reduced_forward_dynamics", rfd(false), py::arg("model"), py::arg("data"), py::arg("r"), py::arg("rd"),
        py::arg("tau"), py::arg("tau_rw") = 0.0, py::arg("com") = Eigen::Vector2d::Zero(),
        "Reduced accelerations [dw_b, theta_dd] of eq. (1) under joint torques tau and wheel torque tau_rw.");
  m.def("reduced_forward_dynamics_aba", rfd(true), py::arg("model"), py::arg("data"), py::arg("r"), py::arg("rd"),
        py::arg("tau"), py::arg("tau_rw") = 0.0, py::arg("com") = Eigen::Vector2d::Zero(),
        "As reduced_forward_dynamics, by the articulated-body algorithm.");
  m.def(
      "generalized_jacobian",
      [](const rnsim::Model& mo, rnsim::Data& d, RefV r, const Eigen::Vector2d& com) {
        checkSize("generalized_jacobian", "r", r.size(), mo.nj() + 1);
        rnsim::reducedKinematics(mo, d, r, com);
        return Eigen::Matrix2Xd(rnsim::generalizedJacobian(mo, d));
      },
      py::arg("model"), py::arg("data"), py::arg("r"), py::arg("com") = Eigen::Vector2d::Zero(),
      "Generalized Jacobian (2 x nj) of Umetani & Yoshida: v_e = J dtheta with zero total linear and angular "
      "momentum, at r = [phi_b, theta].");
}

}  // namespace

void bindAlgorithms(py::module_& m) {
  bindRigidBody(m);
  bindFrames(m);
  bindPlanarReduced(m);
}

}  // namespace rnsim_py
