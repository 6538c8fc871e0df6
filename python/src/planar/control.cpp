// The controllers: the registry's list, floating-base terms, laws (from the registry or
// written in Python) and the building blocks of the reactionless laws.
#include "bindings.hpp"
#include "py_law.hpp"

namespace rnsim_py {

namespace {

py::list backendList(rnsim::BackendSet b) {
  py::list l;
  for (rnsim::Backend k : {rnsim::Backend::Planar, rnsim::Backend::Spatial})
    if (rnsim::takes(b, k)) l.append(rnsim::backendName(k));
  return l;
}

py::list controllerList() {
  py::list out;
  for (const rnsim::ControllerSpec& c : rnsim::controllers()) {
    py::list keys;
    for (const rnsim::ParamSpec& p : c.params)
      keys.append(py::dict(py::arg("key") = p.key, py::arg("type") = rnsim::paramTypeName(p.type),
                           py::arg("default") = p.default_value, py::arg("unit") = p.unit, py::arg("doc") = p.doc,
                           py::arg("backends") = backendList(p.backends),
                           py::arg("deprecated_alias") = p.deprecated_alias));
    const char* goal = c.goal == rnsim::GoalKind::Joints ? "joints" : c.goal == rnsim::GoalKind::EndEffector ? "ee" : "none";
    out.append(py::dict(py::arg("name") = c.name, py::arg("summary") = c.summary, py::arg("keys") = keys,
                        py::arg("goal") = goal, py::arg("uses_wheel") = c.uses_wheel,
                        py::arg("needs_dynamic") = c.needsDynamic(), py::arg("backends") = backendList(c.backends())));
  }
  return out;
}

rnsim::PlanarTerms terms(const rnsim::Model& m, rnsim::Data& d, const Eigen::VectorXd& r, const Eigen::Vector2d& com,
                         rnsim::TaskFrame f) {
  checkSize("floating_base_terms", "r", r.size(), m.nj() + 1);
  rnsim::PlanarTerms t(m.nj());
  rnsim::computeFloatingBaseTerms(m, d, r(0), r.tail(m.nj()), com, f, t);
  return t;
}

void bindTerms(py::module_& m) {
  py::class_<rnsim::PlanarTerms>(m, "FloatingBaseTerms",
                                 "What every reactionless law reads at one state: H~_w (Hw, 1 x 1), H~_wm (Hwm, 1 x "
                                 "nj), the task point x and its Jacobian J (2 x nj, base attitude held) in `frame`.")
      .def_readonly("theta", &rnsim::PlanarTerms::theta, "joint positions [rad, m]")
      .def_property_readonly(
          "Hw", [](const rnsim::PlanarTerms& t) { return Eigen::MatrixXd(t.Hw); }, "m~w of eq. (1), (1, 1) [kg m^2]")
      .def_property_readonly(
          "Hwm", [](const rnsim::PlanarTerms& t) { return Eigen::MatrixXd(t.Hwm); }, "m~wm of eq. (1), (1, nj)")
      .def_readonly("x", &rnsim::PlanarTerms::x, "task point [m]")
      .def_readonly("J", &rnsim::PlanarTerms::J, "task Jacobian (2 x nj)")
      .def_property_readonly(
          "frame", [](const rnsim::PlanarTerms& t) { return rnsim::taskFrameName(t.frame); }, "'inertial' or 'A'");
  m.def(
      "floating_base_terms",
      [](const rnsim::Model& mo, rnsim::Data& d, const Eigen::VectorXd& r, const Eigen::Vector2d& com,
         const std::string& frame) { return terms(mo, d, r, com, frameFrom(frame)); },
      py::arg("model"), py::arg("data"), py::arg("r"), py::arg("com") = Eigen::Vector2d::Zero(),
      py::arg("frame") = "inertial",
      "The floating-base terms at the reduced state r = [phi_b, theta] with the system CoM at com, the task point "
      "in frame 'inertial' or 'A' (CONVENTIONS.md).");
}

void bindLaw(py::module_& m) {
  py::class_<LawHandle>(m, "Law",
                                  "A joint-rate law: a registry controller (make_controller) or a Python callable "
                                  "(python_controller). Pure: the phase's memory is the PhaseState of begin().")
      .def_property_readonly("kind", [](const LawHandle& h) { return h.law->kind(); }, "controller name")
      .def_property_readonly(
          "task_frame", [](const LawHandle& h) { return rnsim::taskFrameName(h.law->taskFrame()); },
          "frame of the terms the law reads: 'inertial' or 'A'")
      .def(
          "begin", [](const LawHandle& h, const rnsim::PlanarTerms& t) { return h.law->begin(t); }, py::arg("terms"),
          "the phase state (a NumPy array) the law records at a phase start")
      .def(
          "rates_from_terms",
          [](const LawHandle& h, const rnsim::PlanarTerms& t, const rnsim::PhaseState& s, double time) {
            const rnsim::RateLaw& l = *h.law;
            rnsim::LawWorkspace ws(t.nj());
            Eigen::VectorXd out(t.nj());
            l.rates(t, s, time, ws, out);
            return out;
          },
          py::arg("terms"), py::arg("phase_state"), py::arg("t"), "joint rates [rad/s, m/s] at phase time t [s]")
      .def(
          "rates",
          [](const LawHandle& h, const rnsim::Model& mo, rnsim::Data& d, const Eigen::VectorXd& r, double time,
             std::optional<rnsim::PhaseState> s, const Eigen::Vector2d& com) {
            const rnsim::RateLaw& l = *h.law;
            const rnsim::PlanarTerms t = terms(mo, d, r, com, l.taskFrame());
            const rnsim::PhaseState st = s ? *s : l.begin(t);
            rnsim::LawWorkspace ws(mo.nj());
            Eigen::VectorXd out(mo.nj());
            l.rates(t, st, time, ws, out);
            return out;
          },
          py::arg("model"), py::arg("data"), py::arg("r"), py::arg("t"), py::arg("phase_state") = py::none(),
          py::arg("com") = Eigen::Vector2d::Zero(),
          "Joint rates at the reduced state r = [phi_b, theta] and phase time t; without phase_state the phase "
          "starts at r.")
      .def("__repr__", [](const LawHandle& h) { return "<rnsim.Law '" + h.law->kind() + "'>"; })
      .def(
          "task_jacobian",
          [](const LawHandle& h, const rnsim::PlanarTerms& t) {
            rnsim::LawWorkspace ws(t.nj());
            return Eigen::Matrix2Xd(h.law->taskJacobian(t, ws));
          },
          py::arg("terms"), "the law's task Jacobian (J^ for split_ptp, J_FAR otherwise)");
  m.def(
      "_phase_from_text",
      [](const std::string& yaml, const std::string& source, const rnsim::Model& mo) {
        return rnsim::loadPhaseString(yaml, source, mo);
      },
      py::arg("yaml"), py::arg("source"), py::arg("model"));
  m.def("python_controller", &makePythonLaw, py::arg("function"), py::arg("frame") = "inertial",
        py::arg("name") = "python", py::arg("fd_step") = kPythonLawFdStep,
        "A Law from a Python callable f(t, theta, terms) -> theta_dot (nj) (see docs/python.md); frame: the "
        "frame of terms.x and terms.J. In dynamic mode its time derivative is a central finite difference "
        "along the motion with step fd_step [s].");
}

void bindBlocks(py::module_& m) {
  m.def(
      "rns_projector",
      [](const Eigen::RowVectorXd& mwm) {
        Eigen::MatrixXd P(mwm.size(), mwm.size());
        rnsim::rnsProjector(mwm, P);
        return P;
      },
      py::arg("Hwm"), "Reaction null-space projector P = I - m^T m / |m|^2 (nj x nj) for m = H~_wm (eq. 3).");
  m.def(
      "far_jacobian",
      [](const Eigen::Matrix2Xd& J, const Eigen::MatrixXd& P) {
        if (P.rows() != J.cols() || P.cols() != J.cols())
          throw py::value_error("far_jacobian: P must have shape (" + std::to_string(J.cols()) + ", " +
                                std::to_string(J.cols()) + ")");
        Eigen::Matrix2Xd out(2, J.cols());
        rnsim::farJacobian(J, P, out);
        return out;
      },
      py::arg("J"), py::arg("P"), "J_FAR = J P (eq. 4).");
  m.def(
      "split_joint_map",
      [](double mw, const Eigen::RowVectorXd& mwm, int attitude_joint) {
        const long n = mwm.size();
        if (attitude_joint < 1 || attitude_joint > n)
          throw py::value_error("split_joint_map: attitude_joint must be in 1.." + std::to_string(n));
        Eigen::MatrixXd G(n, n - 1);
        Eigen::VectorXd gw(n);
        rnsim::splitJointMap(mw, mwm, attitude_joint - 1, G, gw);
        return py::make_tuple(G, gw);
      },
      py::arg("Hw"), py::arg("Hwm"), py::arg("attitude_joint"),
      "The split-joint map of eq. (7): (G (nj x nj-1), g_w (nj)) so that theta_dot = G theta_free_dot + g_w w_b; "
      "attitude_joint is 1-based as in plans.");
  m.def(
      "split_jacobian",
      [](const Eigen::Matrix2Xd& J, const Eigen::MatrixXd& G) {
        if (G.rows() != J.cols()) throw py::value_error("split_jacobian: G must have " + std::to_string(J.cols()) + " rows");
        Eigen::Matrix2Xd out(2, G.cols());
        rnsim::splitJacobian(J, G, out);
        return out;
      },
      py::arg("J"), py::arg("G"), "J^ = J G (eq. 8).");
  m.def(
      "smallest_singular_value", [](const Eigen::MatrixXd& J) { return rnsim::smallestSingularValue(J); },
      py::arg("J"), "Smallest singular value of a 2 x n Jacobian.");
  m.def(
      "is_stalled",
      [](const Eigen::MatrixXd& J, const Eigen::VectorXd& dx, double err_tol, double rel_tol) {
        if (dx.size() != J.rows()) throw py::value_error("is_stalled: dx must have shape (" + std::to_string(J.rows()) + ",)");
        return rnsim::isStalled(J, dx, err_tol, rel_tol);
      },
      py::arg("J"), py::arg("dx"), py::arg("err_tol"), py::arg("rel_tol") = 1e-6,
      "The stall test of a transposed-Jacobian law: |dx| > err_tol and |J^T dx| <= rel_tol sigma_max(J) |dx|.");
  m.def(
      "accessible_area",
      [](const rnsim::Model& mo) {
        const rnsim::AccessibleArea a = rnsim::accessibleArea(mo);
        return py::dict(py::arg("radius") = a.radius, py::arg("attitude_link") = a.attitude_link,
                        py::arg("free_reach") = a.free_reach, py::arg("valid") = a.valid);
      },
      py::arg("model"), "R_ex of eq. (10) around joint 1: {radius, attitude_link, free_reach, valid} [m].");
}

}  // namespace

void bindControl(py::module_& m) {
  m.def("controllers", &controllerList,
        "The registered controllers of both backends: [{name, summary, keys: [{key, type, default, unit, doc, "
        "backends, deprecated_alias}], goal, uses_wheel, needs_dynamic, backends}] (as `rnsim controllers`).");
  bindTerms(m);
  bindLaw(m);
  bindBlocks(m);
}

}  // namespace rnsim_py

namespace rnsim_py {

Eigen::VectorXd PythonLaw::call(double t, const rnsim::PlanarTerms& terms) const {
  py::gil_scoped_acquire gil;
  py::object r = f_(t, terms.theta, terms);
  Eigen::VectorXd v;
  try {
    v = r.cast<Eigen::VectorXd>();
  } catch (const py::cast_error&) {
    throw py::value_error("python controller '" + name_ + "': must return " + std::to_string(terms.nj()) +
                          " joint rates, got " + py::repr(r).cast<std::string>());
  }
  checkSize(("python controller '" + name_ + "'").c_str(), "the returned rates", v.size(), terms.nj());
  return v;
}

// Value and derivative along the motion: terms(t +- h) = value +- h derivative, then a
// central difference of f.
void PythonLaw::rates(const rnsim::PlanarTermsTpl<rnsim::DualD>& terms, const rnsim::PhaseState&,
                      const rnsim::DualD& t, rnsim::LawWorkspaceTpl<rnsim::DualD>&, rnsim::VectorXdual& dtheta) const {
  const int n = terms.nj();
  rnsim::PlanarTerms v(n), plus(n), minus(n);
  auto at = [&](double s, rnsim::PlanarTerms& o) {
    auto f = [s](const rnsim::DualD& x) { return x.v + s * x.d; };
    o.frame = terms.frame;
    o.theta = terms.theta.unaryExpr(f);
    o.Hw = terms.Hw.unaryExpr(f);
    o.Hwm = terms.Hwm.unaryExpr(f);
    o.x = terms.x.unaryExpr(f);
    o.J = terms.J.unaryExpr(f);
  };
  at(0, v);
  at(h_, plus);
  at(-h_, minus);
  const Eigen::VectorXd f0 = call(t.v, v);
  const Eigen::VectorXd fd = (call(t.v + h_ * t.d, plus) - call(t.v - h_ * t.d, minus)) / (2 * h_);
  dtheta.resize(n);
  for (int k = 0; k < n; ++k) dtheta(k) = rnsim::DualD(f0(k), fd(k));
}

LawHandle makePythonLaw(py::function f, const std::string& frame, const std::string& name, double fd_step) {
  if (frame != "inertial" && frame != "A") throw py::value_error("frame must be 'inertial' or 'A', got '" + frame + "'");
  if (!(fd_step > 0)) throw py::value_error("fd_step must be > 0");
  return {std::make_shared<const PythonLaw>(std::move(f), frame == "A" ? rnsim::TaskFrame::A : rnsim::TaskFrame::Inertial,
                                            name, fd_step)};
}

}  // namespace rnsim_py
