// rnsim._rnsim.spatial: the spatial backend's model, data, rotations and algorithms, the
// planar bindings' names and style: free functions on (model, data, q[, v[, tau]]),
// shapes checked (ValueError), results left in data and returned as NumPy arrays.
#include "bindings.hpp"

namespace rnsim_py {

namespace {

namespace sp = rnsim::spatial;
using Vec = Eigen::VectorXd;
using RefV = const Eigen::Ref<const Eigen::VectorXd>&;
using RefM = const Eigen::Ref<const Eigen::MatrixXd>&;

void fk(const sp::Model& m, sp::Data& d, RefV q, const char* fn) {
  checkSize(fn, "q", q.size(), m.nq());
  sp::forwardKinematics(m, d, q);
}

void fkv(const sp::Model& m, sp::Data& d, RefV q, RefV v, const char* fn) {
  fk(m, d, q, fn);
  checkSize(fn, "v", v.size(), m.nv());
  sp::forwardVelocities(m, d, v);
}

int frameOf(const sp::Model& m, const py::object& frame) {
  if (py::isinstance<py::str>(frame)) return m.frameIndex(frame.cast<std::string>());
  const int f = frame.cast<int>();
  if (f < 0 || f >= static_cast<int>(m.frames.size()))
    throw py::index_error("frame index " + std::to_string(f) + " is not in [0, " + std::to_string(m.frames.size()) + ")");
  return f;
}

Vec wheelsOr(const sp::Model& m, const std::optional<Vec>& h, const char* fn) {
  if (!h) return Vec::Zero(m.nw());
  checkSize(fn, "h", h->size(), m.nw());
  return *h;
}

std::vector<std::string> names(int n, const std::function<std::string(int)>& f) {
  std::vector<std::string> v;
  for (int k = 0; k < n; ++k) v.push_back(f(k));
  return v;
}

void bindSpatialModel(py::module_& m) {
  py::class_<sp::Wheel>(m, "Wheel", "A reaction wheel in the base: spin axis (base frame), axial inertia, limits")
      .def(py::init([](std::string name, Eigen::Vector3d axis, double inertia, double max_torque, double max_momentum) {
             return sp::Wheel{std::move(name), axis, inertia, max_torque, max_momentum};
           }),
           py::arg("name"), py::arg("axis"), py::arg("inertia"), py::arg("max_torque") = INFINITY,
           py::arg("max_momentum") = INFINITY)
      .def_readonly("name", &sp::Wheel::name)
      .def_readonly("axis", &sp::Wheel::axis, "unit spin axis in the base frame")
      .def_readonly("inertia", &sp::Wheel::inertia, "axial inertia [kg m^2]")
      .def_readonly("max_torque", &sp::Wheel::max_torque, "[N m]")
      .def_readonly("max_momentum", &sp::Wheel::max_momentum, "[N m s]");
  py::class_<sp::Model>(m, "Model",
                        "A spatial free-floating robot: a 6-DOF base and a tree of revolute, prismatic and fixed joints. "
                        "q = [p_b (3), quaternion (x, y, z, w), theta] (nq = 7 + n), v = [v_b, w_b (base frame), "
                        "theta_dot] (nv = 6 + n): Pinocchio's free-flyer convention.")
      .def_property_readonly("name", [](const sp::Model& s) { return s.name; })
      .def("create_data", [](const sp::Model& s) { return sp::Data(s); },
           "a Data (work buffers) for this model, as Data(model) (the planar Model's name)")
      .def_property_readonly("nq", &sp::Model::nq, "7 + nj")
      .def_property_readonly("nv", &sp::Model::nv, "6 + nj")
      .def_property_readonly("nr", &sp::Model::nr, "reduced velocities [w_b, theta_dot]: 3 + nj")
      .def_property_readonly("nj", &sp::Model::nj, "moving joints")
      .def_property_readonly("nb", &sp::Model::nb, "bodies, the base and fixed-joint bodies included")
      .def_property_readonly("nw", &sp::Model::nw, "reaction wheels")
      .def_property_readonly("total_mass", &sp::Model::totalMass, "[kg]")
      .def_property_readonly("joint_names", [](const sp::Model& s) { return names(s.nj(), [&](int k) { return s.jointName(k); }); })
      .def_property_readonly("body_names", [](const sp::Model& s) { return names(s.nb(), [&](int i) { return s.bodies[i].name; }); })
      .def_property_readonly("frame_names",
                             [](const sp::Model& s) { return names(int(s.frames.size()), [&](int i) { return s.frames[i].name; }); })
      .def_property_readonly("end_effector", [](const sp::Model& s) { return s.endEffector().name; }, "end-effector frame name")
      .def_property_readonly("wheels", [](const sp::Model& s) { return s.wheels; }, "the reaction wheels")
      .def("frame_index", &sp::Model::frameIndex, py::arg("name"))
      .def("joint_index", &sp::Model::jointIndex, py::arg("name"))
      .def("__repr__", [](const sp::Model& s) {
        return "<rnsim.spatial.Model '" + s.name + "': " + std::to_string(s.nj()) + " joints, " + std::to_string(s.nw()) +
               " wheels, " + rnsim::formatNumber(s.totalMass(), 6) + " kg>";
      });
  py::class_<sp::Data>(m, "Data", "Buffers of the spatial algorithms for one Model (Data(model))")
      .def(py::init<const sp::Model&>(), py::arg("model"))
      .def_property_readonly("H", [](const sp::Data& d) { return Eigen::MatrixXd(d.H); }, "mass matrix of the last mass_matrix")
      .def_property_readonly("Ht", [](const sp::Data& d) { return Eigen::MatrixXd(d.Ht); }, "H~ of the last reduced_dynamics")
      .def_property_readonly("ct", [](const sp::Data& d) { return Vec(d.ct); }, "c~ of the last reduced_dynamics")
      .def_property_readonly("q", [](const sp::Data& d) { return Vec(d.q); }, "full q of the last reduced call")
      .def_property_readonly("v", [](const sp::Data& d) { return Vec(d.vfull); }, "full v of the last reduced call");
  m.def("load_urdf",
        [](const std::string& path, const std::string& ee_link, const std::optional<Eigen::Vector3d>& ee_offset) {
          sp::UrdfOptions o;
          o.end_effector_link = ee_link;
          if (ee_offset) o.end_effector_offset = *ee_offset;
          return sp::loadUrdf(path, o);
        },
        py::arg("path"), py::arg("end_effector_link") = "", py::arg("end_effector_offset") = py::none(),
        "A spatial robot from URDF (docs/spatial.md): ModelError 'FILE:LINE: link|joint NAME: ...' if not valid.");
  m.def("with_wheels", &sp::withWheels, py::arg("model"), py::arg("wheels"), "A copy of model with these reaction wheels.");
  m.def("spatial_chain", &sp::spatialChain, py::arg("n"), py::arg("base_mass") = 1000.0,
        "A test robot: a 2 m cube base and n 1 m revolute links with axes cycling z, y, x.");
}

void bindRotations(py::module_& m) {
  using V3 = Eigen::Vector3d;
  using M3 = Eigen::Matrix3d;
  m.def("quaternion_to_matrix", [](const Eigen::Vector4d& q) { return M3(sp::quaternionToMatrix<double>(q)); }, py::arg("q"),
        "Rotation matrix of the quaternion (x, y, z, w) (normalised first).");
  m.def("matrix_to_quaternion", [](const M3& R) { return Eigen::Vector4d(sp::matrixToQuaternion<double>(R)); }, py::arg("R"),
        "Unit quaternion (x, y, z, w), w >= 0.");
  m.def("rpy_to_matrix", [](const V3& r) { return M3(sp::rpyToMatrix<double>(r(0), r(1), r(2))); }, py::arg("rpy"),
        "Rz(yaw) Ry(pitch) Rx(roll) of (roll, pitch, yaw) [rad], URDF's convention.");
  m.def("matrix_to_rpy", [](const M3& R) { return V3(sp::matrixToRpy<double>(R)); }, py::arg("R"), "(roll, pitch, yaw) [rad].");
  m.def("rotation_vector_to_matrix", [](const V3& r) { return M3(sp::rotationVectorToMatrix<double>(r)); }, py::arg("r"),
        "Rotation of the rotation vector (axis times angle [rad]).");
  m.def("matrix_to_rotation_vector", [](const M3& R) { return V3(sp::matrixToRotationVector<double>(R)); }, py::arg("R"),
        "Rotation vector, angle in [0, pi].");
  m.def("integrate_quaternion",
        [](const Eigen::Vector4d& q, const V3& w, double dt) { return Eigen::Vector4d(sp::integrateQuaternion<double>(q, w, dt)); },
        py::arg("q"), py::arg("w_b"), py::arg("dt"), "q * exp(dt w_b / 2), on the unit sphere (w_b in the rotated frame).");
}

void bindDynamics(py::module_& m) {
  m.def("forward_kinematics",
        [](const sp::Model& mo, sp::Data& d, RefV q) {
          fk(mo, d, q, "forward_kinematics");
          Eigen::Matrix3Xd o(3, mo.nb());
          for (int i = 0; i < mo.nb(); ++i) o.col(i) = d.base_position + d.p[i];
          return o;
        },
        py::arg("model"), py::arg("data"), py::arg("q"), "Body frame origins (3 x nb) [m], inertial frame.");
  m.def("mass_matrix", [](const sp::Model& mo, sp::Data& d, RefV q) {
          checkSize("mass_matrix", "q", q.size(), mo.nq());
          return Eigen::MatrixXd(sp::massMatrix(mo, d, q));
        },
        py::arg("model"), py::arg("data"), py::arg("q"), "H(q) (nv x nv) by the composite-rigid-body algorithm (Pinocchio's crba).");
  m.def("nonlinear_effects", [](const sp::Model& mo, sp::Data& d, RefV q, RefV v) {
          checkSize("nonlinear_effects", "q", q.size(), mo.nq());
          checkSize("nonlinear_effects", "v", v.size(), mo.nv());
          return Vec(sp::nonlinearEffects(mo, d, q, v));
        },
        py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), "c(q, v) (nv) by RNEA at zero acceleration.");
  m.def("inverse_dynamics", [](const sp::Model& mo, sp::Data& d, RefV q, RefV v, RefV a) {
          checkSize("inverse_dynamics", "q", q.size(), mo.nq());
          checkSize("inverse_dynamics", "v", v.size(), mo.nv());
          checkSize("inverse_dynamics", "a", a.size(), mo.nv());
          return Vec(sp::inverseDynamics(mo, d, q, v, a));
        },
        py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("a"), "tau = H a + c by RNEA (Pinocchio's rnea).");
  auto fd = [](bool aba) {
    return [aba](const sp::Model& mo, sp::Data& d, RefV q, RefV v, RefV tau) {
      const char* fn = aba ? "forward_dynamics_aba" : "forward_dynamics";
      checkSize(fn, "q", q.size(), mo.nq());
      checkSize(fn, "v", v.size(), mo.nv());
      checkSize(fn, "tau", tau.size(), mo.nv());
      return Vec(aba ? sp::forwardDynamicsAba(mo, d, q, v, tau) : sp::forwardDynamics(mo, d, q, v, tau));
    };
  };
  m.def("forward_dynamics", fd(false), py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("tau"),
        "vdot (nv) for generalized forces tau (nv: base force and moment in the base frame, then the joints); H + Cholesky.");
  m.def("forward_dynamics_aba", fd(true), py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("tau"),
        "As forward_dynamics, by the O(n) articulated-body algorithm (Pinocchio's aba).");
  m.def("wheel_base_moment",
        [](const sp::Model& mo, const Eigen::Vector3d& w_b, RefV h, RefV tau_w) { return Eigen::Vector3d(sp::wheelBaseMoment(mo, w_b, h, tau_w)); },
        py::arg("model"), py::arg("w_b"), py::arg("h"), py::arg("tau_w"),
        "The wheels' couple on the base (base frame) [N m]: -(sum tau_k a_k + w_b x sum h_k a_k).");
}

void bindMomentum(py::module_& m) {
  m.def("com", [](const sp::Model& mo, sp::Data& d, RefV q) {
          fk(mo, d, q, "com");
          return Eigen::Vector3d(sp::centerOfMass(mo, d));
        },
        py::arg("model"), py::arg("data"), py::arg("q"), "System CoM [m], inertial frame.");
  m.def("com_jacobian", [](const sp::Model& mo, sp::Data& d, RefV q) {
          fk(mo, d, q, "com_jacobian");
          return Eigen::MatrixXd(sp::comJacobian(mo, d));
        },
        py::arg("model"), py::arg("data"), py::arg("q"), "d CoM / d v (3 x nv).");
  m.def("centroidal_momentum",
        [](const sp::Model& mo, sp::Data& d, RefV q, RefV v, const std::optional<Vec>& h) {
          checkSize("centroidal_momentum", "q", q.size(), mo.nq());
          checkSize("centroidal_momentum", "v", v.size(), mo.nv());
          return Vec(sp::centroidalMomentum(mo, d, q, v, wheelsOr(mo, h, "centroidal_momentum")));
        },
        py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("h") = py::none(),
        "[P; L] (6): linear momentum and angular momentum about the CoM, inertial axes, wheel momenta h (nw) included.");
  m.def("kinetic_energy", [](const sp::Model& mo, sp::Data& d, RefV q, RefV v) {
          fkv(mo, d, q, v, "kinetic_energy");
          return sp::kineticEnergy(mo, d);
        },
        py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), "Kinetic energy of the bodies [J], body by body.");
  m.def("frame_placement", [](const sp::Model& mo, sp::Data& d, RefV q, const py::object& frame) {
          fk(mo, d, q, "frame_placement");
          Eigen::Matrix3d R;
          Eigen::Vector3d x;
          sp::framePlacement(mo, d, frameOf(mo, frame), R, x);
          return py::make_tuple(R, x);
        },
        py::arg("model"), py::arg("data"), py::arg("q"), py::arg("frame"), "(R, x): a frame's rotation and origin [m], inertial.");
  m.def("frame_jacobian", [](const sp::Model& mo, sp::Data& d, RefV q, const py::object& frame) {
          fk(mo, d, q, "frame_jacobian");
          Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, mo.nv());
          sp::frameJacobian(mo, d, frameOf(mo, frame), J);
          return Eigen::MatrixXd(J);
        },
        py::arg("model"), py::arg("data"), py::arg("q"), py::arg("frame"),
        "6 x nv, rows [linear; angular] in inertial axes (Pinocchio's LOCAL_WORLD_ALIGNED).");
}

void bindSpatialReduced(py::module_& m) {
  auto check = [](const sp::Model& mo, RefV s, RefV rd, const char* fn) {
    checkSize(fn, "s", s.size(), 4 + mo.nj());
    checkSize(fn, "rd", rd.size(), mo.nr());
  };
  m.def("reduced_dynamics",
        [check](const sp::Model& mo, sp::Data& d, RefV s, RefV rd, const Eigen::Vector3d& g) {
          check(mo, s, rd, "reduced_dynamics");
          sp::reducedDynamics(mo, d, s, rd, g);
          return py::make_tuple(Eigen::MatrixXd(d.Ht), Vec(d.ct));
        },
        py::arg("model"), py::arg("data"), py::arg("s"), py::arg("rd"), py::arg("com"),
        "(H~, c~) of the base translation eliminated by zero linear momentum: s = [quaternion, theta] (4 + n), "
        "rd = [w_b, theta_dot] (3 + n), the system CoM fixed at com. H~[:3, :3] is H~_w, H~[:3, 3:] is H~_wm.");
  m.def("reduced_angular_terms",
        [](const sp::Model& mo, sp::Data& d, RefV s, const Eigen::Vector3d& g) {
          checkSize("reduced_angular_terms", "s", s.size(), 4 + mo.nj());
          sp::reducedAngularTerms(mo, d, s, g);
          return py::make_tuple(Eigen::Matrix3d(d.Ht.topLeftCorner(3, 3)), Eigen::MatrixXd(d.Ht.topRightCorner(3, mo.nj())));
        },
        py::arg("model"), py::arg("data"), py::arg("s"), py::arg("com"),
        "(H~_w (3 x 3), H~_wm (3 x n)) at s = [quaternion, theta] in O(n): the angular rows of H~, what the "
        "reactionless laws read (L_b = H~_w w_b + H~_wm theta_dot).");
  auto rfd = [check](bool aba) {
    return [check, aba](const sp::Model& mo, sp::Data& d, RefV s, RefV rd, const Eigen::Vector3d& g, RefV tau_r) {
      const char* fn = aba ? "reduced_forward_dynamics_aba" : "reduced_forward_dynamics";
      check(mo, s, rd, fn);
      checkSize(fn, "tau_r", tau_r.size(), mo.nr());
      return Vec(aba ? sp::reducedForwardDynamicsAba(mo, d, s, rd, g, tau_r) : sp::reducedForwardDynamics(mo, d, s, rd, g, tau_r));
    };
  };
  m.def("reduced_forward_dynamics", rfd(false), py::arg("model"), py::arg("data"), py::arg("s"), py::arg("rd"),
        py::arg("com"), py::arg("tau_r"), "rdd (3 + n) for tau_r = [base moment (base frame); joint torques]; H~ + Cholesky.");
  m.def("reduced_forward_dynamics_aba", rfd(true), py::arg("model"), py::arg("data"), py::arg("s"), py::arg("rd"),
        py::arg("com"), py::arg("tau_r"), "As reduced_forward_dynamics, by the articulated-body algorithm.");
  m.def("generalized_jacobian",
        [](const sp::Model& mo, sp::Data& d, RefV q, const py::object& frame) {
          checkSize("generalized_jacobian", "q", q.size(), mo.nq());
          sp::massMatrix(mo, d, q);
          return Eigen::MatrixXd(sp::generalizedJacobian(mo, d, frameOf(mo, frame)));
        },
        py::arg("model"), py::arg("data"), py::arg("q"), py::arg("frame"),
        "Umetani-Yoshida generalized Jacobian (6 x n): the frame's velocity for joint rates at zero total momentum.");
}

}  // namespace

void bindSpatial(py::module_& parent) {
  py::module_ m = parent.def_submodule("spatial", "The spatial (3D) backend: 6-DOF base, Pinocchio's free-flyer convention");
  bindSpatialModel(m);
  bindRotations(m);
  bindDynamics(m);
  bindMomentum(m);
  bindSpatialReduced(m);
  bindSpatialSim(m);
  bindSpatialLaws(m);
}

}  // namespace rnsim_py
