// rnsim.spatial: the reactionless laws for spatial robots (end-effector position tasks,
// three attitude joints) and their building blocks, under the planar module's names.
#include <limits>
#include <optional>

#include "bindings.hpp"
#include "rnsim/control/laws.hpp"
#include "rnsim/control/rate_law.hpp"
#include "rnsim/spatial/terms.hpp"

namespace rnsim_py {

namespace {

namespace sp = rnsim::spatial;
using V3 = Eigen::Vector3d;

rnsim::TaskFrame frameFrom(const std::string& f) {
  if (f == "inertial") return rnsim::TaskFrame::Inertial;
  if (f == "A") return rnsim::TaskFrame::A;
  throw py::value_error("frame must be 'inertial' or 'A', got '" + f + "'");
}

sp::SpatialTerms terms(const sp::Model& m, sp::Data& d, const Eigen::VectorXd& s, const V3& com, rnsim::TaskFrame f) {
  checkSize("floating_base_terms", "s", s.size(), 4 + m.nj());
  sp::SpatialTerms t(m.nj());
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

struct SpatialLawHandle {
  std::shared_ptr<const sp::RateLaw> law;
};

void bindTermsAndBlocks(py::module_& m) {
  py::class_<sp::SpatialTerms>(m, "FloatingBaseTerms",
                               "What every reactionless law reads at one state of a spatial robot: H~_w (Hw, 3 x 3), "
                               "H~_wm (Hwm, 3 x nj), the end-effector position x and its Jacobian J (3 x nj, base "
                               "attitude held) in `frame`.")
      .def_readonly("theta", &sp::SpatialTerms::theta, "joint positions [rad, m]")
      .def_readonly("Hw", &sp::SpatialTerms::Hw, "H~_w (3 x 3) [kg m^2], base axes")
      .def_property_readonly(
          "Hwm", [](const sp::SpatialTerms& t) { return Eigen::MatrixXd(t.Hwm); }, "H~_wm (3 x nj), base axes")
      .def_readonly("x", &sp::SpatialTerms::x, "end-effector position [m] in `frame`")
      .def_property_readonly(
          "J", [](const sp::SpatialTerms& t) { return Eigen::MatrixXd(t.J); }, "d x / d theta (3 x nj)")
      .def_property_readonly(
          "frame", [](const sp::SpatialTerms& t) { return rnsim::taskFrameName(t.frame); }, "'inertial' or 'A'");
  m.def(
      "floating_base_terms",
      [](const sp::Model& mo, sp::Data& d, const Eigen::VectorXd& s, const V3& com, const std::string& frame) {
        return terms(mo, d, s, com, frameFrom(frame));
      },
      py::arg("model"), py::arg("data"), py::arg("s"), py::arg("com") = V3::Zero(), py::arg("frame") = "inertial",
      "The floating-base terms at s = [quaternion (x, y, z, w), theta] with the system CoM at com and zero linear "
      "momentum; the end-effector point in frame 'inertial' or 'A' (joint 1's origin, base axes).");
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

SpatialLawHandle handle(std::shared_ptr<const sp::RateLaw> l) { return {std::move(l)}; }

void bindLaws(py::module_& m) {
  py::class_<SpatialLawHandle>(m, "Law", "A reactionless joint-rate law for a spatial robot. Pure: the phase's memory "
                                         "is the phase state of begin().")
      .def_property_readonly("kind", [](const SpatialLawHandle& h) { return h.law->kind(); }, "controller name")
      .def_property_readonly(
          "task_frame", [](const SpatialLawHandle& h) { return rnsim::taskFrameName(h.law->taskFrame()); },
          "frame of the terms the law reads: 'inertial' or 'A'")
      .def(
          "begin", [](const SpatialLawHandle& h, const sp::SpatialTerms& t) { return h.law->begin(t); },
          py::arg("terms"), "the phase state the law records at a phase start")
      .def(
          "rates_from_terms",
          [](const SpatialLawHandle& h, const sp::SpatialTerms& t, const rnsim::PhaseState& st, double time) {
            sp::LawWorkspace ws(t.nj());
            Eigen::VectorXd out(t.nj());
            h.law->rates(t, st, time, ws, out);
            return out;
          },
          py::arg("terms"), py::arg("phase_state"), py::arg("t"), "joint rates [rad/s, m/s] at phase time t [s]")
      .def(
          "rates",
          [](const SpatialLawHandle& h, const sp::Model& mo, sp::Data& d, const Eigen::VectorXd& s, double time,
             std::optional<rnsim::PhaseState> st, const V3& com) {
            const sp::SpatialTerms t = terms(mo, d, s, com, h.law->taskFrame());
            const rnsim::PhaseState state = st ? *st : h.law->begin(t);
            sp::LawWorkspace ws(mo.nj());
            Eigen::VectorXd out(mo.nj());
            h.law->rates(t, state, time, ws, out);
            return out;
          },
          py::arg("model"), py::arg("data"), py::arg("s"), py::arg("t"), py::arg("phase_state") = py::none(),
          py::arg("com") = V3::Zero(),
          "Joint rates at s = [quaternion, theta] and phase time t; without phase_state the phase starts at s.")
      .def(
          "task_jacobian",
          [](const SpatialLawHandle& h, const sp::SpatialTerms& t) {
            sp::LawWorkspace ws(t.nj());
            return Eigen::MatrixXd(h.law->taskJacobian(t, ws));
          },
          py::arg("terms"), "the law's task Jacobian (J^ for split_ptp, J_FAR otherwise)")
      .def("__repr__", [](const SpatialLawHandle& h) { return "<rnsim.spatial.Law '" + h.law->kind() + "'>"; });
  m.def(
      "far_transpose_law",
      [](const V3& target, const std::string& frame, const V3& K_v, double ramp_time) {
        sp::FarTransposeLaw l;
        l.target = {frameFrom(frame), target};
        l.K_v = K_v.asDiagonal();
        l.ramp_time = ramp_time;
        return handle(rnsim::makeLaw(l));
      },
      py::arg("target"), py::arg("frame") = "inertial", py::arg("K_v") = V3::Constant(10.0), py::arg("ramp_time") = 0.0,
      "Eq. (6): theta_dot = alpha(t) J_FAR^T K_v (x_des - x_e), K_v diagonal [m^-2 s^-1].");
  m.def(
      "rns_pinv_law",
      [](const V3& target, double path_time, double gain, double damping, std::optional<Eigen::VectorXd> posture,
         double posture_gain) {
        sp::RnsPinvLaw l;
        l.target = {rnsim::TaskFrame::Inertial, target};
        l.path_time = path_time;
        l.gain = gain;
        l.damping = damping;
        if (posture) l.posture = *posture;
        l.posture_gain = posture_gain;
        return handle(rnsim::makeLaw(l));
      },
      py::arg("target"), py::arg("path_time") = 1.0, py::arg("gain") = 5.0, py::arg("damping") = 0.0,
      py::arg("posture") = py::none(), py::arg("posture_gain") = 0.0,
      "Eq. (4): damped least-squares resolved rates of J_FAR along a straight line (quintic timing) to an inertial "
      "target; with posture_gain > 0 [1/s] a secondary task drives the joints towards posture [rad, m] (None: the "
      "phase-start posture) in the part of the reaction null space the path leaves free.");
  m.def(
      "split_ptp_law",
      [](const V3& target, const std::string& frame, const std::array<int, 3>& joints, double K_p, double ramp_time) {
        sp::SplitPtpLaw l;
        l.target = {frameFrom(frame), target};
        // nj is not known here: the law checks the joints against the terms when it runs
        l.attitude_joints = attitudeFrom(joints, std::numeric_limits<int>::max());
        l.K_p = K_p;
        l.ramp_time = ramp_time;
        return handle(rnsim::makeLaw(l));
      },
      py::arg("target"), py::arg("frame") = "inertial", py::arg("attitude_joints") = std::array<int, 3>{1, 2, 3},
      py::arg("K_p") = 10.0, py::arg("ramp_time") = 2.0,
      "Eq. (8): the free joints follow alpha(t) K_p J^^T dx_e, the three attitude joints (1-based) keep the base "
      "still by eq. (7).");
  m.def(
      "rns_joint_ptp_law",
      [](const Eigen::VectorXd& goal, double gain) {
        sp::RnsJointPtpLaw l;
        l.goal = goal;
        l.gain = gain;
        return handle(rnsim::makeLaw(l));
      },
      py::arg("goal"), py::arg("gain") = 1.0,
      "Reactionless joint-space PTP: theta_dot = P_RNS K (goal - theta); NaN entries of goal leave a joint free.");
}

}  // namespace

void bindSpatialLaws(py::module_& m) {
  bindTermsAndBlocks(m);
  bindLaws(m);
}

}  // namespace rnsim_py
