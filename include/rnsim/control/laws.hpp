/// @file
/// Phase laws: the joint-rate command dtheta_ref(t, phi_b, theta) of each controller of a
/// phase plan, built from the pure functions of rns.hpp, split.hpp and quintic.hpp.
///
/// Each law is a small struct with a Scalar-templated evaluate(model, data, in, out), so
/// the simulator can run it with double for the command and with Dual<double> for its
/// exact time derivative along the motion (the servo feed-forward of CONVENTIONS.md).
/// evaluate() first computes the position-level reduced terms (reducedKinematics, H~,
/// J_red) into @p data, then the command. No I/O, no integrator.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rnsim/algorithm/reduced.hpp"
#include "rnsim/control/diagnostics.hpp"
#include "rnsim/control/quintic.hpp"
#include "rnsim/control/rns.hpp"
#include "rnsim/control/split.hpp"

namespace rnsim {

/// Inputs of a law: phase time t [s] (0 at the phase start), base attitude phi_b [rad],
/// joint positions theta (n), the fixed system CoM [m].
template <typename Scalar>
struct LawInput {
  Scalar t = Scalar(0);
  Scalar phi_b = Scalar(0);
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> theta;
  Eigen::Matrix<Scalar, 2, 1> com = Eigen::Matrix<Scalar, 2, 1>::Zero();
};

/// Position-level terms every law needs, in O(n): reduced kinematics at r = [phi_b,
/// theta], the angular row of H~ (m~w, m~wm: data.Ht row and column 0) and the
/// end-effector Jacobian with translation eliminated (data.J_red). Only the base rows of
/// data.H and row 0 of data.Ht are updated: call reducedKinematics / reducedDynamics for
/// the full matrices.
template <typename Scalar>
void prepareLaw(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const LawInput<Scalar>& in) {
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& r = data.rrhs;  // scratch of dim nr
  r(0) = in.phi_b;
  r.tail(model.nj()) = in.theta;
  reducedKinematics(model, data, r, in.com, /*full_mass_matrix=*/false);
  reducedInertiaAngularRow(model, data);
  reducedEndEffectorJacobian(model, data);
}

/// Body whose joint is the origin of frame {A}: the first moving joint on the path from
/// the base to the end-effector (joint 1 for the paper's robot).
template <typename Scalar>
int frameABody(const ModelTpl<Scalar>& model) {
  if (model.first_ee_joint_body < 0)
    throw ModelError("model '" + model.name + "' has no moving joint before the end-effector");
  return model.first_ee_joint_body;
}

/// An end-effector target, in the inertial frame or in frame {A} (which moves with the
/// base: its origin is joint 1, its axes the base axes).
struct EndEffectorTarget {
  enum class Frame { Inertial, A };
  Frame frame = Frame::Inertial;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< [m]

  /// Error x_des - x_e in the inertial frame. Requires prepareLaw (or reducedKinematics).
  template <typename Scalar>
  Eigen::Matrix<Scalar, 2, 1> error(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data) const {
    const Eigen::Matrix<Scalar, 2, 1> x = position.template cast<Scalar>();
    if (frame == Frame::Inertial) return x - data.ee;
    const int a = frameABody(model);
    return aToInertial(x, data.origin.col(a), data.angle(0)) - data.ee;
  }
};

/// Zero joint rates (the arm holds its posture).
struct HoldLaw {
  /// Phase-start hook (nothing to record).
  void begin(const Model&, const Data&, const Eigen::VectorXd&) {}
  template <typename Scalar>
  void evaluate(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const LawInput<Scalar>& in,
                Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    prepareLaw(model, data, in);
    dtheta.setZero(model.nj());
  }
};

/// Joint PD with quintic interpolation, eq. (11): for the joints in @p joints,
/// dtheta_ref = dtheta_des(t) + K (theta_des(t) - theta); joints not listed hold still,
/// except @p split_joint (if >= 0), which takes the reactionless rate of eq. (7) with
/// w_b = 0 (Phase I of the paper).
struct JointQuinticLaw {
  std::vector<int> joints;   ///< controlled joint indices
  Quintic trajectory;        ///< over the controlled joints, phase time
  double gain = 3.0;         ///< K_ptheta [1/s]
  int split_joint = -1;      ///< attitude joint for eq. (7), -1 for none

  /// Phase start: the trajectory starts from the current posture.
  void begin(const Model&, const Data&, const Eigen::VectorXd& theta) {
    trajectory.x0.resize(static_cast<Eigen::Index>(joints.size()));
    for (size_t i = 0; i < joints.size(); ++i) trajectory.x0(i) = theta(joints[i]);
  }

  template <typename Scalar>
  void evaluate(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const LawInput<Scalar>& in,
                Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    prepareLaw(model, data, in);
    const int n = model.nj();
    const int k = static_cast<int>(joints.size());
    auto p = data.work_p.head(k), v = data.work_v.head(k), a = data.work_a.head(k);
    trajectory.evaluate(in.t, p, v, a);
    dtheta.setZero(n);
    for (int i = 0; i < k; ++i) dtheta(joints[i]) = v(i) + Scalar(gain) * (p(i) - in.theta(joints[i]));
    if (split_joint >= 0) {
      auto free = data.work_free.head(n - 1);
      for (int j = 0, c = 0; j < n; ++j)
        if (j != split_joint) free(c++) = dtheta(j);
      splitJointRates(data.Ht(0, 0), data.Ht.row(0).tail(n), split_joint, free, Scalar(0), dtheta);
    }
  }
};

/// Transposed-FAR PTP law, eq. (6): dtheta_ref = alpha(t) J_FAR^T K_v dx_e.
struct FarTransposeLaw {
  EndEffectorTarget target;
  Eigen::Matrix2d K_v = Eigen::Matrix2d::Identity() * 10.0;  ///< [m^-2 s^-1]
  double ramp_time = 0;                                       ///< alpha ramp [s], 0 = none

  void begin(const Model&, const Data&, const Eigen::VectorXd&) {}

  /// J_FAR (2 x n) at the prepared state, into data.J_far (P_RNS into data.P); returns it.
  template <typename Scalar>
  const typename DataTpl<Scalar>::Matrix2X& jacobian(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data) const {
    const int n = model.nj();
    rnsProjector(data.Ht.row(0).tail(n), data.P);
    farJacobian(data.J_red.rightCols(n), data.P, data.J_far);
    return data.J_far;
  }
  template <typename Scalar>
  void evaluate(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const LawInput<Scalar>& in,
                Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    prepareLaw(model, data, in);
    const auto& J = jacobian(model, data);
    const Eigen::Matrix<Scalar, 2, 1> dx = target.error(model, data) * quinticRamp(in.t, ramp_time);
    dtheta.resize(model.nj());
    farTransposeRates(J, K_v.cast<Scalar>(), dx, dtheta);
  }
};

/// Reactionless resolved-rate path law, eq. (4): the end-effector follows a straight
/// line from its position at the phase start to the target with quintic timing over
/// @p path_time, dtheta = pinv_lambda(J_FAR) (v_path + K (x_path - x_e)).
struct RnsPinvLaw {
  EndEffectorTarget target;   ///< end of the path (inertial frame only)
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< set at the phase start
  double path_time = 1.0;     ///< [s]
  double gain = 5.0;          ///< position feedback [1/s]
  double damping = 0.0;       ///< damped least-squares lambda [m]

  Quintic path;               ///< start -> target, set at the phase start

  /// Phase start: the path starts at the current end-effector position (needs data
  /// after prepareLaw at the start state).
  void begin(const Model&, const Data& data, const Eigen::VectorXd&) {
    start = data.ee;
    path = Quintic(start, target.position, path_time);
  }

  template <typename Scalar>
  void evaluate(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const LawInput<Scalar>& in,
                Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    if (path.x0.size() != 2) throw ControlError("rns_pinv law evaluated before begin() set its path");
    prepareLaw(model, data, in);
    const auto& J = FarTransposeLaw{}.jacobian(model, data);
    Eigen::Matrix<Scalar, 2, 1> p, v, a;
    path.evaluate(in.t, p, v, a);
    const Eigen::Matrix<Scalar, 2, 1> ve = v + Scalar(gain) * (p - data.ee);
    dtheta.resize(model.nj());
    rnsPinvRates(J, ve, Scalar(damping), dtheta);
  }
};

/// Split-joint PTP law, eq. (8): dtheta_free = alpha(t) K_p J^^T dx_e, the attitude joint
/// from eq. (7) with w_b = 0.
struct SplitPtpLaw {
  EndEffectorTarget target;
  int attitude_joint = 0;   ///< joint index that absorbs the reaction
  double K_p = 10.0;        ///< [m^-2 s^-1]
  double ramp_time = 2.0;   ///< alpha ramp [s], 0 = none

  void begin(const Model&, const Data&, const Eigen::VectorXd&) {}

  /// G of eq. (7) and J^ (2 x (n-1)) at the prepared state (g_w into data.gw). @p G and
  /// @p Js may be data.G and data.J_split (no allocation then).
  template <typename Scalar>
  void maps(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
            Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& G,
            Eigen::Matrix<Scalar, 2, Eigen::Dynamic>& Js) const {
    const int n = model.nj();
    G.resize(n, n - 1);
    splitJointMap(data.Ht(0, 0), data.Ht.row(0).tail(n), attitude_joint, G, data.gw);
    Js.resize(2, n - 1);
    splitJacobian(data.J_red.rightCols(n), G, Js);
  }
  template <typename Scalar>
  void evaluate(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const LawInput<Scalar>& in,
                Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    prepareLaw(model, data, in);
    maps(model, data, data.G, data.J_split);
    dtheta.resize(model.nj());
    splitPtpRates(data.J_split, data.G, Scalar(K_p), quinticRamp(in.t, ramp_time), target.error(model, data), dtheta);
  }
};

}  // namespace rnsim
