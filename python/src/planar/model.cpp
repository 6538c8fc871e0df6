// Model, Data, load_urdf and ModelBuilder.
#include "bindings.hpp"

namespace rnsim_py {

namespace {

py::dict jointLimits(const rnsim::Model& m) {
  py::dict d;
  for (int k = 0; k < m.nj(); ++k) {
    const rnsim::JointLimits& l = m.jointLimits(k);
    d[py::str(m.jointName(k))] = py::dict(py::arg("lower") = l.lower, py::arg("upper") = l.upper,
                                          py::arg("velocity") = l.velocity, py::arg("effort") = l.effort);
  }
  return d;
}

// f(k) for k in [0, n) as a list
template <class F>
std::vector<std::string> listOf(int n, F f) {
  std::vector<std::string> v;
  for (int k = 0; k < n; ++k) v.push_back(f(k));
  return v;
}

void bindModelClass(py::module_& m) {
  py::class_<rnsim::Model>(m, "Model",
                           "A planar free-floating robot: base (x_b, y_b, phi_b) and a tree of revolute, prismatic "
                           "and fixed joints. q = [x_b, y_b, phi_b, theta_1..n] (nq = 3 + n), SI units and radians.")
      .def_property_readonly("name", [](const rnsim::Model& s) { return s.name; }, "robot name")
      .def_property_readonly("nq", &rnsim::Model::nq, "generalized coordinates: 3 + nj")
      .def_property_readonly("nv", &rnsim::Model::nq, "generalized velocities (= nq in the plane)")
      .def_property_readonly("nj", &rnsim::Model::nj, "moving joints (revolute and prismatic)")
      .def_property_readonly("nb", &rnsim::Model::nb, "bodies, the base included")
      .def_property_readonly(
          "joint_names", [](const rnsim::Model& s) { return listOf(s.nj(), [&](int k) { return s.jointName(k); }); },
          "moving joints in the order of theta")
      .def_property_readonly(
          "joint_types",
          [](const rnsim::Model& s) {
            return listOf(s.nj(), [&](int k) { return std::string(rnsim::jointTypeName(s.bodies[s.dof_body[k]].joint)); });
          },
          "'revolute' or 'prismatic' per moving joint")
      .def_property_readonly(
          "body_names", [](const rnsim::Model& s) { return listOf(s.nb(), [&](int i) { return s.bodies[i].name; }); },
          "bodies in depth-first order, the base first")
      .def_property_readonly(
          "masses", [](const rnsim::Model& s) {
            Eigen::VectorXd v(s.nb());
            for (int i = 0; i < s.nb(); ++i) v(i) = s.bodies[i].mass;
            return v;
          },
          "body masses [kg] (body_names order)")
      .def_property_readonly("total_mass", &rnsim::Model::totalMass, "[kg]")
      .def_property_readonly(
          "frame_names",
          [](const rnsim::Model& s) {
            return listOf(static_cast<int>(s.frames.size()), [&](int i) { return s.frames[i].name; });
          },
          "named frames (tool points), the end-effector among them")
      .def_property_readonly("end_effector", [](const rnsim::Model& s) { return s.endEffector().name; },
                             "name of the end-effector frame")
      .def_property_readonly("joint_limits", &jointLimits,
                             "{joint: {lower, upper, velocity, effort}} in SI units (inf: none)")
      .def("frame_index", &rnsim::Model::frameIndex, py::arg("name"), "index of a named frame (ModelError if none)")
      .def("joint_index", &rnsim::Model::jointIndex, py::arg("name"), "index of a moving joint in theta")
      .def("create_data", [](const rnsim::Model& s) { return rnsim::Data(s); }, "a Data (work buffers) for this model")
      .def("__repr__", [](const rnsim::Model& s) {
        return "<rnsim.Model '" + s.name + "': " + std::to_string(s.nj()) + " joints, " + std::to_string(s.nb()) +
               " bodies, end-effector '" + s.endEffector().name + "'>";
      });
}

void bindDataClass(py::module_& m) {
  using D = rnsim::Data;
  py::class_<D>(m, "Data",
                "Work buffers of the algorithms for one Model (Model.create_data()); the algorithms leave their "
                "results here too. Arrays are read-only views, valid while the Data lives.")
      .def(py::init<const rnsim::Model&>(), py::arg("model"))
      .def_readonly("q", &D::q, "full coordinates recovered by the reduced algorithms (nq)")
      .def_readonly("qd", &D::qd, "full velocities recovered by the reduced algorithms (nq)")
      .def_readonly("H", &D::H, "mass matrix (nq x nq)")
      .def_readonly("c", &D::c, "velocity terms (nq)")
      .def_readonly("qdd", &D::qdd, "forward dynamics result (nq)")
      .def_readonly("Ht", &D::Ht, "reduced inertia H~ of eq. (1) (1+nj square)")
      .def_readonly("ct", &D::ct, "reduced velocity terms c~ of eq. (1) (1+nj)")
      .def_readonly("rdd", &D::rdd, "reduced forward dynamics result (1+nj)")
      .def_readonly("origin", &D::origin, "body frame origins (2 x nb) [m]")
      .def_readonly("com", &D::com, "body CoMs (2 x nb) [m]")
      .def_readonly("angle", &D::angle, "absolute body angles (nb) [rad]")
      .def_readonly("ee", &D::ee, "end-effector position [m]");
}

void bindBuilder(py::module_& m) {
  py::class_<rnsim::ModelBuilder>(m, "ModelBuilder",
                                  "Builds a Model in code: ModelBuilder(name, base, mass, com, izz).add_revolute(...)"
                                  "...set_end_effector(...).build()")
      .def(py::init<std::string, std::string, double, const Eigen::Vector2d&, double>(), py::arg("name"),
           py::arg("base"), py::arg("mass"), py::arg("com") = Eigen::Vector2d::Zero(), py::arg("izz"))
      .def(
          "add_body",
          [](rnsim::ModelBuilder& b, const std::string& name, const std::string& parent, const std::string& joint,
             const std::string& type, const Eigen::Vector2d& xy, double angle, double mass, const Eigen::Vector2d& com,
             double izz, double axis_sign, const Eigen::Vector2d& axis) -> rnsim::ModelBuilder& {
            rnsim::BodySpec s;
            s.name = name;
            s.parent = parent;
            s.joint_name = joint;
            if (type == "revolute") s.joint = rnsim::JointType::Revolute;
            else if (type == "prismatic") s.joint = rnsim::JointType::Prismatic;
            else if (type == "fixed") s.joint = rnsim::JointType::Fixed;
            else throw py::value_error("ModelBuilder.add_body: type must be 'revolute', 'prismatic' or 'fixed', got '" + type + "'");
            s.joint_xy = xy;
            s.joint_angle = angle;
            s.mass = mass;
            s.com = com;
            s.izz = izz;
            s.axis_sign = axis_sign;
            s.axis = axis;
            return b.addBody(s);
          },
          py::arg("name"), py::arg("parent"), py::arg("joint"), py::arg("type") = "revolute",
          py::arg("xy") = Eigen::Vector2d::Zero(), py::arg("angle") = 0.0, py::arg("mass"),
          py::arg("com") = Eigen::Vector2d::Zero(), py::arg("izz") = 0.0, py::arg("axis_sign") = 1.0,
          py::arg("axis") = Eigen::Vector2d::UnitX(), py::return_value_policy::reference_internal,
          "Adds body NAME under PARENT by joint JOINT ('revolute' about +-z, 'prismatic' along AXIS, 'fixed') at XY "
          "[m] and ANGLE [rad] in the parent frame; MASS [kg], COM [m] in the body frame, IZZ [kg m^2] about the CoM")
      .def("add_frame", &rnsim::ModelBuilder::addFrame, py::arg("name"), py::arg("body"), py::arg("offset"),
           py::return_value_policy::reference_internal, "a named point OFFSET [m] in the frame of BODY")
      .def("set_end_effector", &rnsim::ModelBuilder::setEndEffector, py::arg("body"), py::arg("offset"),
           py::arg("name") = "end_effector", py::return_value_policy::reference_internal,
           "adds a frame on BODY and makes it the end-effector")
      .def("build", &rnsim::ModelBuilder::build, "validates and returns the Model (ModelError naming the body)");
}

}  // namespace

void bindModel(py::module_& m) {
  bindModelClass(m);
  bindDataClass(m);
  bindBuilder(m);
  m.def(
      "load_urdf",
      [](const std::string& path, const std::string& end_effector_link, const Eigen::Vector2d& offset) {
        rnsim::UrdfOptions o;
        o.end_effector_link = end_effector_link;
        o.end_effector_offset = offset;
        return rnsim::loadUrdf(path, o);
      },
      py::arg("path"), py::arg("end_effector_link") = "", py::arg("end_effector_offset") = Eigen::Vector2d::Zero(),
      "Loads a planar robot from a URDF file (the root link is the free-floating base). ModelError naming the file, "
      "line and element for anything rnsim cannot use.");
  m.def("planar_chain", &rnsim::planarChain, py::arg("n"), py::arg("link_length") = 1.0, py::arg("link_mass") = 20.0,
        py::arg("base_mass") = 1000.0, py::arg("base_izz") = 60.0,
        "A chain of N identical revolute links on a square base (tests, benchmarks)");
}

}  // namespace rnsim_py
