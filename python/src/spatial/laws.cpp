// rnsim.spatial: the reactionless laws for spatial robots (end-effector position or pose
// tasks, three attitude joints) and their building blocks, under the planar module's names.
#include <limits>
#include <optional>

#include "bindings.hpp"
#include "rnsim/control/laws.hpp"
#include "rnsim/control/rate_law.hpp"
#include "rnsim/control/registry.hpp"
#include "rnsim/io/spatial_plan.hpp"
#include "rnsim/spatial/terms.hpp"

namespace rnsim_py {

namespace {

namespace sp = rnsim::spatial;
using V3 = Eigen::Vector3d;

// A key's default as the controller registry declares it (one place for plans and Python).
double registryDefault(const std::string& controller, const std::string& key) {
  const rnsim::ParamSpec* p = rnsim::controller(controller).param(key);
  if (!p) throw std::logic_error("registry: controller '" + controller + "' has no key '" + key + "'");
  return p->default_value;
}

// The position (D = 3) or pose (D = 6) terms at s.
template <int D = 3>
rnsim::TaskTermsTpl<double, D> terms(const sp::Model& m, sp::Data& d, const Eigen::VectorXd& s, const V3& com,
                                     rnsim::TaskFrame f) {
  checkSize("floating_base_terms", "s", s.size(), 4 + m.nj());
  rnsim::TaskTermsTpl<double, D> t(m.nj());
  sp::computeFloatingBaseTerms(m, d, s, com, f, t);
  return t;
}

// 1-based joints (as in plans) -> the 0-based array of the laws
std::array<int, 3> attitudeFrom(const std::array<int, 3>& joints, int n) {
  std::array<int, 3> a{};
  for (int k = 0; k < 3; ++k) {
    if (joints[k] < 1 || joints[k] > n)
      throw py::value_error("attitude_joints must be 3 joints numbered 1..nj, got " + std::to_string(joints[k]));
    a[k] = joints[k] - 1;
  }
  return a;
}

// A law of task dimension D (3: position, 6: pose) for Python.
template <int D>
struct LawHandleTpl {
  std::shared_ptr<const rnsim::RateLawTpl<D>> law;
};
using SpatialLawHandle = LawHandleTpl<3>;
using PoseLawHandle = LawHandleTpl<6>;

// FloatingBaseTerms (D = 3) and PoseTerms (D = 6).
template <int D>
void bindTermsClass(py::module_& m, const char* name, const char* doc) {
  using T = rnsim::TaskTermsTpl<double, D>;
  auto c = py::class_<T>(m, name, doc)
               .def_readonly("theta", &T::theta, "joint positions [rad, m]")
               .def_readonly("Hw", &T::Hw, "H~_w (3 x 3) [kg m^2], base axes")
               .def_property_readonly(
                   "Hwm", [](const T& t) { return Eigen::MatrixXd(t.Hwm); }, "H~_wm (3 x nj), base axes")
               .def_readonly("x", &T::x,
                             D == 6 ? "[end-effector position [m]; rotation vector of R [rad]] in `frame`"
                                    : "end-effector position [m] in `frame`")
               .def_property_readonly(
                   "J", [](const T& t) { return Eigen::MatrixXd(t.J); },
                   D == 6 ? "[J_v; J_w] (6 x nj): the end-effector's velocity and angular velocity per joint rate"
                          : "d x / d theta (3 x nj)")
               .def_property_readonly(
                   "frame", [](const T& t) { return rnsim::taskFrameName(t.frame); }, "'inertial' or 'A'");
  if constexpr (D == 6) c.def_readonly("R", &T::R, "the end-effector's orientation in `frame`");
}

void bindTermsAndBlocks(py::module_& m) {
  bindTermsClass<3>(m, "FloatingBaseTerms",
                    "What every reactionless law reads at one state of a spatial robot: H~_w (Hw, 3 x 3), H~_wm (Hwm, "
                    "3 x nj), the end-effector position x and its Jacobian J (3 x nj, base attitude held) in `frame`.");
  bindTermsClass<6>(m, "PoseTerms",
                    "FloatingBaseTerms of a pose task: x = [position; rotation vector], J (6 x nj) with the angular "
                    "rows, R the end-effector's orientation, in `frame`.");
  m.def(
      "floating_base_terms",
      [](const sp::Model& mo, sp::Data& d, const Eigen::VectorXd& s, const V3& com, const std::string& frame,
         bool pose) -> py::object {
        if (pose) return py::cast(terms<6>(mo, d, s, com, frameFrom(frame)));
        return py::cast(terms<3>(mo, d, s, com, frameFrom(frame)));
      },
      py::arg("model"), py::arg("data"), py::arg("s"), py::arg("com") = V3::Zero(), py::arg("frame") = "inertial",
      py::arg("pose") = false,
      "The floating-base terms at s = [quaternion (x, y, z, w), theta] with the system CoM at com and zero linear "
      "momentum; the end-effector point in frame 'inertial' or 'A' (joint 1's origin, base axes); pose=True: "
      "PoseTerms (position and orientation, the 6 x nj Jacobian).");
  m.def(
      "rns_projector",
      [](const Eigen::MatrixXd& Hwm) {
        Eigen::MatrixXd P(Hwm.cols(), Hwm.cols());
        const int rank = rnsim::rnsProjector(Hwm, P);
        return py::make_tuple(P, rank);
      },
      py::arg("Hwm"),
      "(P, rank): the reaction null-space projector P = I - pinv(H~_wm) H~_wm (nj x nj, symmetric, idempotent) and "
      "the rank r of H~_wm (the RNS has dimension nj - r).");
  m.def(
      "best_attitude_joints",
      [](const Eigen::MatrixXd& Hwm) {
        if (Hwm.rows() != 3) throw py::value_error("best_attitude_joints: Hwm must have 3 rows");
        double c = 0;
        const auto a = rnsim::bestAttitudeJoints<3>(Hwm, &c);
        return py::make_tuple(py::make_tuple(a[0] + 1, a[1] + 1, a[2] + 1), c);
      },
      py::arg("Hwm"),
      "((j1, j2, j3), condition): the three attitude joints (1-based) whose block of H~_wm is best conditioned, "
      "condition = (|det M_a| / prod of the row norms of H~_wm)^(1/3) in [0, 1].");
  m.def(
      "split_joint_map",
      [](const Eigen::Matrix3d& Hw, const Eigen::MatrixXd& Hwm, const std::array<int, 3>& joints) {
        if (Hwm.rows() != 3) throw py::value_error("split_joint_map: Hwm must have 3 rows");
        const int n = static_cast<int>(Hwm.cols());
        if (n < 4) throw py::value_error("split_joint_map: needs at least 4 joints");
        Eigen::MatrixXd G(n, n - 3), gw(n, 3);
        rnsim::splitJointMap<3>(Hw, Hwm, attitudeFrom(joints, n), G, gw);
        return py::make_tuple(G, gw);
      },
      py::arg("Hw"), py::arg("Hwm"), py::arg("attitude_joints"),
      "Eq. (7) with three attitude joints (1-based): (G (nj x nj-3), g_w (nj x 3)) so that theta_dot = G "
      "theta_free_dot + g_w w_b keeps H~_w w_b + H~_wm theta_dot = 0.");
}

template <int D>
LawHandleTpl<D> handle(std::shared_ptr<const rnsim::RateLawTpl<D>> l) {
  return {std::move(l)};
}

// Law (D = 3) and PoseLaw (D = 6): the same methods.
template <int D>
void bindLawClass(py::module_& m, const char* name, const char* doc) {
  using H = LawHandleTpl<D>;
  using T = rnsim::TaskTermsTpl<double, D>;
  using WS = rnsim::TaskWorkspaceTpl<double, D>;
  const std::string repr = std::string("<rnsim.spatial.") + name + " '";
  py::class_<H>(m, name, doc)
      .def_property_readonly("kind", [](const H& h) { return h.law->kind(); }, "controller name")
      .def_property_readonly(
          "task_frame", [](const H& h) { return rnsim::taskFrameName(h.law->taskFrame()); },
          "frame of the terms the law reads: 'inertial' or 'A'")
      .def(
          "begin", [](const H& h, const T& t) { return h.law->begin(t); }, py::arg("terms"),
          "the phase state the law records at a phase start")
      .def(
          "rates_from_terms",
          [](const H& h, const T& t, const rnsim::PhaseState& st, double time) {
            WS ws(t.nj());
            Eigen::VectorXd out(t.nj());
            h.law->rates(t, st, time, ws, out);
            return out;
          },
          py::arg("terms"), py::arg("phase_state"), py::arg("t"), "joint rates [rad/s, m/s] at phase time t [s]")
      .def(
          "rates",
          [](const H& h, const sp::Model& mo, sp::Data& d, const Eigen::VectorXd& s, double time,
             std::optional<rnsim::PhaseState> st, const V3& com) {
            const T t = terms<D>(mo, d, s, com, h.law->taskFrame());
            const rnsim::PhaseState state = st ? *st : h.law->begin(t);
            WS ws(mo.nj());
            Eigen::VectorXd out(mo.nj());
            h.law->rates(t, state, time, ws, out);
            return out;
          },
          py::arg("model"), py::arg("data"), py::arg("s"), py::arg("t"), py::arg("phase_state") = py::none(),
          py::arg("com") = V3::Zero(),
          "Joint rates at s = [quaternion, theta] and phase time t; without phase_state the phase starts at s.")
      .def(
          "task_jacobian",
          [](const H& h, const T& t) {
            WS ws(t.nj());
            return Eigen::MatrixXd(h.law->taskJacobian(t, ws));
          },
          py::arg("terms"), "the law's task Jacobian (J^ for split_ptp, J_FAR otherwise)")
      .def("__repr__", [repr](const H& h) { return repr + h.law->kind() + "'>"; });
}

// A position law, or with an orientation (3 x 3, in the target's frame) its pose version.
template <typename PoseLaw, typename Law, typename Copy>
py::object lawOrPose(const Law& l, const std::optional<Eigen::Matrix3d>& orientation, Copy copy) {
  if (!orientation) return py::cast(handle(rnsim::makeLaw(l)));
  const Eigen::Matrix3d& R = *orientation;
  if (!((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-9 && R.determinant() > 0))
    throw py::value_error("orientation must be a rotation matrix (orthonormal, det +1)");
  PoseLaw p;
  copy(p);
  p.target.frame = l.target.frame;
  p.target.position << l.target.position, sp::matrixToRotationVector<double>(R);
  return py::cast(handle(rnsim::makeLaw(p)));
}

void bindLaws(py::module_& m) {
  bindLawClass<3>(m, "Law", "A reactionless joint-rate law for a spatial robot (a position task). Pure: the phase's "
                            "memory is the phase state of begin().");
  bindLawClass<6>(m, "PoseLaw", "A reactionless joint-rate law with a pose task (position and orientation, 6 x nj "
                                "J_FAR; it reads PoseTerms). Pure, as Law.");
}

// The law constructors (defaults from the registry).
void bindLawConstructors(py::module_& m) {
  m.def(
      "far_transpose_law",
      [](const V3& target, const std::string& frame, const V3& K_v, double ramp_time,
         std::optional<Eigen::Matrix3d> orientation, std::optional<V3> K_w) {
        sp::FarTransposeLaw l;
        l.target = {frameFrom(frame), target};
        l.K_v = K_v.asDiagonal();
        l.ramp_time = ramp_time;
        return lawOrPose<sp::PoseFarTransposeLaw>(l, orientation, [&](sp::PoseFarTransposeLaw& p) {
          p.K_v.setZero();
          p.K_v.diagonal() << K_v, (K_w ? *K_w : V3::Constant(K_v.mean()));
          p.ramp_time = ramp_time;
        });
      },
      py::arg("target"), py::arg("frame") = "inertial",
      py::arg("K_v") = V3::Constant(registryDefault("far_transpose", "kv")),
      py::arg("ramp_time") = registryDefault("far_transpose", "ramp_time"), py::arg("orientation") = py::none(),
      py::arg("K_w") = py::none(),
      "Eq. (6): theta_dot = alpha(t) J_FAR^T K_v (x_des - x_e), K_v diagonal [m^-2 s^-1]. With orientation (3 x 3, "
      "in the target's frame) a PoseLaw on [position error; rotation vector of R_des R^T], K_w its diagonal "
      "orientation gain (None: the mean of K_v, as a plan's kw). Defaults: the registry's (rnsim.controllers()).");
  m.def(
      "rns_pinv_law",
      [](const V3& target, double path_time, double gain, double damping, std::optional<Eigen::VectorXd> posture,
         double posture_gain, std::optional<Eigen::Matrix3d> orientation) {
        sp::RnsPinvLaw l;
        l.target = {rnsim::TaskFrame::Inertial, target};
        l.path_time = path_time;
        l.gain = gain;
        l.damping = damping;
        if (posture) l.posture = *posture;
        l.posture_gain = posture_gain;
        return lawOrPose<sp::PoseRnsPinvLaw>(l, orientation, [&](sp::PoseRnsPinvLaw& p) {
          p.path_time = l.path_time;
          p.gain = l.gain;
          p.damping = l.damping;
          p.posture = l.posture;
          p.posture_gain = l.posture_gain;
        });
      },
      py::arg("target"), py::arg("path_time") = 1.0, py::arg("gain") = registryDefault("rns_pinv", "gain"),
      py::arg("damping") = registryDefault("rns_pinv", "damping"), py::arg("posture") = py::none(),
      py::arg("posture_gain") = registryDefault("rns_pinv", "posture_gain"), py::arg("orientation") = py::none(),
      "Eq. (4): damped least-squares resolved rates of J_FAR along a straight line (quintic timing) to an inertial "
      "target; with posture_gain > 0 [1/s] a secondary task drives the joints towards posture [rad, m] (None: the "
      "phase-start posture) in the part of the reaction null space the path leaves free. With orientation (3 x 3, "
      "inertial) a PoseLaw: the orientation follows a slerp with the same timing.");
  m.def(
      "split_ptp_law",
      [](const V3& target, const std::string& frame, const std::array<int, 3>& joints, double K_p, double ramp_time,
         std::optional<Eigen::Matrix3d> orientation) {
        sp::SplitPtpLaw l;
        l.target = {frameFrom(frame), target};
        // nj is not known here: the law checks the joints against the terms when it runs
        l.attitude_joints = attitudeFrom(joints, std::numeric_limits<int>::max());
        l.K_p = K_p;
        l.ramp_time = ramp_time;
        return lawOrPose<sp::PoseSplitPtpLaw>(l, orientation, [&](sp::PoseSplitPtpLaw& p) {
          p.attitude_joints = l.attitude_joints;
          p.K_p = K_p;
          p.ramp_time = ramp_time;
        });
      },
      py::arg("target"), py::arg("frame") = "inertial", py::arg("attitude_joints") = std::array<int, 3>{1, 2, 3},
      py::arg("K_p") = registryDefault("split_ptp", "kp"), py::arg("ramp_time") = registryDefault("split_ptp", "ramp_time"),
      py::arg("orientation") = py::none(),
      "Eq. (8): the free joints follow alpha(t) K_p J^^T dx_e, the three attitude joints (1-based) keep the base "
      "still by eq. (7). With orientation (3 x 3, in the target's frame) a PoseLaw.");
  m.def(
      "rns_joint_ptp_law",
      [](const Eigen::VectorXd& goal, double gain) {
        sp::RnsJointPtpLaw l;
        l.goal = goal;
        l.gain = gain;
        return handle(rnsim::makeLaw(l));
      },
      py::arg("goal"), py::arg("gain") = registryDefault("rns_joint_ptp", "gain"),
      "Reactionless joint-space PTP: theta_dot = P_RNS K (goal - theta); NaN entries of goal leave a joint free.");
}

// The law of one phase mapping (JSON/YAML text) through the registry (make_controller).
py::object lawFromPhaseText(const std::string& yaml, const std::string& source, const sp::Model& mo,
                            std::optional<Eigen::VectorXd> theta) {
  const sp::TorquePhase ph = sp::loadPhaseString(yaml, source, mo, theta ? *theta : Eigen::VectorXd());
  if (ph.pose_law) return py::cast(handle(ph.pose_law));
  if (ph.rate_law) return py::cast(handle(ph.rate_law));
  throw py::value_error("controller '" + ph.controllerName() +
                        "' is torque-driven: it has no joint-rate law (use it in a plan's phases)");
}

}  // namespace

void bindSpatialLaws(py::module_& m) {
  bindTermsAndBlocks(m);
  bindLaws(m);
  bindLawConstructors(m);
  m.def("_law_from_phase_text", &lawFromPhaseText, py::arg("yaml"), py::arg("source"), py::arg("model"),
        py::arg("theta") = py::none());
}

}  // namespace rnsim_py
