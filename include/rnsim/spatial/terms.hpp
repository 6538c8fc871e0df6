/// @file
/// The spatial backend's fill of control/terms.hpp: the floating-base terms the
/// reactionless laws read (H~_w, H~_wm, the end-effector position and its Jacobian), at a
/// reduced state s = [quaternion, theta] with the system CoM fixed, in O(n). The planar
/// backend's function of the same name is rnsim::computeFloatingBaseTerms (planar/terms.hpp).
#pragma once

#include "rnsim/control/terms.hpp"
#include "rnsim/instances.hpp"
#include "rnsim/spatial/reduced.hpp"

namespace rnsim::spatial {

using rnsim::SpatialTerms;     // FloatingBaseTermsTpl<double, 3, 3>
using rnsim::SpatialTermsTpl;
using rnsim::PoseTerms;        // FloatingBaseTermsTpl<double, 3, 6>
using rnsim::PoseTermsTpl;

/// The body whose joint origin is frame {A}'s origin for frame @p frame: the first moving
/// joint on the path from the base to the frame's body (CONVENTIONS.md's joint 1). Throws
/// ModelError if no moving joint carries the frame.
template <typename Scalar>
int frameABody(const ModelTpl<Scalar>& model, int frame) {
  RNSIM_CHECK_INDEX("spatial::frameABody", "frame", frame, model.frames.size());
  int first = -1;
  for (int i = model.frames[static_cast<size_t>(frame)].body; i > 0; i = model.bodies[static_cast<size_t>(i)].parent)
    if (model.bodies[static_cast<size_t>(i)].dof >= 0) first = i;
  if (first < 0)
    throw ModelError("model '" + model.name + "': frame '" + model.frames[static_cast<size_t>(frame)].name +
                     "' is not moved by any joint, so it has no frame {A}");
  return first;
}

/// The full reach of @p model's end effector from the origin of its joint 1 (frame {A}'s
/// origin) [m]: the sum of the distances between successive joint origins on the path from
/// joint 1 to the end-effector frame, and from the last to the frame. No posture puts the
/// end effector farther from joint 1. Throws ModelError if no joint moves the end effector.
/// (Planar robots: accessibleArea in planar/geometry.hpp.)
template <typename Scalar>
Scalar chainReach(const ModelTpl<Scalar>& m) {
  const FrameTpl<Scalar>& ee = m.endEffector();
  const int first = frameABody(m, m.ee_frame);
  Scalar reach = ee.origin.norm();
  for (int b = ee.body; b != first; b = m.bodies[static_cast<size_t>(b)].parent)
    reach += m.bodies[static_cast<size_t>(b)].joint_origin.norm();
  return reach;
}

/// Frame {A}'s origin for the end-effector frame @p frame: joint 1's origin on its parent
/// (fixed to the base), relative to the base origin, inertial axes [m]; so a point ^A x of
/// frame {A} is data.base_position + frameAOrigin + R_b ^A x. Requires forwardKinematics.
template <typename Scalar>
Vector3Tpl<Scalar> frameAOrigin(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int frame) {
  const BodyTpl<Scalar>& b = model.bodies[static_cast<size_t>(frameABody(model, frame))];
  // a prismatic joint 1 moves its body's origin, not the joint's origin on the parent
  return data.p[b.parent] + data.R[b.parent] * b.joint_origin;
}

namespace detail {
template <typename Scalar, int TaskDim>
void floatingBaseTerms(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                       const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>>& s,
                       const Vector3Tpl<Scalar>& g, TaskFrame frame, FloatingBaseTermsTpl<Scalar, 3, TaskDim>& terms);
}  // namespace detail

/// Fills @p terms at positions @p s = [quaternion (x, y, z, w), theta] (dim 4 + n) with the
/// system CoM at @p g [m] (inertial frame) and zero linear momentum:
///  - H~_w (3 x 3) and H~_wm (3 x n): the angular rows of the reduced inertia, so that the
///    angular momentum about the CoM in base axes is H~_w w_b + H~_wm theta_dot (wheels
///    aside); a joint motion is reactionless exactly when H~_wm theta_dot = 0;
///  - x and J for the end-effector frame (model.ee_frame) in @p frame:
///    TaskFrame::Inertial: x = its origin [m], J = d x / d theta with the base attitude
///    held and the base translation eliminated (the joint columns of the position rows of
///    reducedFrameJacobian: the J_v of the laws);
///    TaskFrame::A: x = ^A x_e = R_b^T (x_e - o_1) (o_1: the origin of frameABody's joint on
///    its parent, fixed to the base), J =
///    R_b^T times the joint columns of the frame Jacobian: the arm's own Jacobian (frame
///    {A} moves with the base, so neither base translation nor attitude enter).
///  - pose terms (PoseTermsTpl, TaskDim 6) also: R, the frame's orientation (inertial, or
///    R_b^T R_e in {A}), x.tail(3) its rotation vector, and the angular rows of J: the
///    joint columns of the frame Jacobian's angular rows (times R_b^T in {A}); the base
///    translation does not turn the end-effector, so nothing is eliminated there.
/// Leaves in @p data what reducedAngularTerms computes and data.J (the frame Jacobian).
/// Allocation-free for a contiguous @p s (a vector or a segment of one; any other expression
/// is first copied into a vector).
template <typename Scalar, int TaskDim, typename DS, typename DG>
void computeFloatingBaseTerms(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const Eigen::MatrixBase<DS>& s,
                              const Eigen::MatrixBase<DG>& g, TaskFrame frame,
                              FloatingBaseTermsTpl<Scalar, 3, TaskDim>& terms) {
  static_assert(TaskDim == 3 || TaskDim == 6, "spatial terms: position (3) or pose (6) tasks");
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::computeFloatingBaseTerms", "terms (joints)", terms.nj(), model.nj());
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::placeBaseAtCom", "s", s.size(), 4 + model.nj());  // as reducedAngularTerms does
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::placeBaseAtCom", "g", g.size(), 3);
  detail::floatingBaseTerms<Scalar, TaskDim>(model, data, s.derived(), g.derived(), frame, terms);
}

namespace detail {

/// computeFloatingBaseTerms on concrete argument types (one instantiation per scalar and
/// task dimension, compiled once for double and Dual in rnsim::instances; s contiguous, so
/// a vector or a segment of one binds without a copy). Sizes checked by the caller.
template <typename Scalar, int TaskDim>
void floatingBaseTerms(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                       const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>>& s,
                       const Vector3Tpl<Scalar>& g, TaskFrame frame, FloatingBaseTermsTpl<Scalar, 3, TaskDim>& terms) {
  const int n = model.nj();
  reducedAngularTerms(model, data, s, g);
  terms.theta = s.tail(n);
  terms.Hw = data.Ht.template topLeftCorner<3, 3>();
  terms.Hwm = data.Ht.block(0, 3, 3, n);
  terms.frame = frame;
  const int ee = model.ee_frame;
  frameJacobian(model, data, ee, data.J);
  auto x = terms.x.template head<3>();
  auto J = terms.J.template topRows<3>();
  const Matrix3Tpl<Scalar>& R0 = data.R[0];
  if (frame == TaskFrame::Inertial) {
    x = framePosition(model, data, ee);
    const Matrix3Tpl<Scalar> Jb = data.J.template block<3, 3>(0, 0) / data.mass;  // base translation columns / M
    J = data.J.block(0, 6, 3, n);
    J.noalias() -= Jb * data.H.block(0, 6, 3, n);  // P = 0: v_b = -H_v,theta theta_dot / M
  } else {
    const Vector3Tpl<Scalar> o1 = frameAOrigin(model, data, ee);
    x.noalias() = R0.transpose() * (framePosition(model, data, ee) - data.base_position - o1);
    J.noalias() = R0.transpose() * data.J.block(0, 6, 3, n);
  }
  if constexpr (TaskDim == 6) {
    const FrameTpl<Scalar>& f = model.frames[static_cast<size_t>(ee)];
    const Matrix3Tpl<Scalar> Re = data.R[f.body] * f.rotation;
    auto Jw = terms.J.template bottomRows<3>();
    if (frame == TaskFrame::Inertial) {
      terms.R = Re;
      Jw = data.J.block(3, 6, 3, n);
    } else {
      terms.R.noalias() = R0.transpose() * Re;
      Jw.noalias() = R0.transpose() * data.J.block(3, 6, 3, n);
    }
    terms.x.template tail<3>() = matrixToRotationVector<Scalar>(terms.R);
  }
}

}  // namespace detail

/// The floating-base terms src/instances/terms.cpp compiles (rnsim::instances).
#define RNSIM_SPATIAL_TERMS_INSTANCES(PREFIX, X) \
  X(PREFIX, double, 3) X(PREFIX, double, 6) X(PREFIX, Dual<double>, 3) X(PREFIX, Dual<double>, 6)
#define RNSIM_SPATIAL_TERMS_INSTANCE(PREFIX, S, D)                                                            \
  PREFIX void detail::floatingBaseTerms<S, D>(const ModelTpl<S>&, DataTpl<S>&,                               \
                                              const Eigen::Ref<const Eigen::Matrix<S, Eigen::Dynamic, 1>>&, \
                                              const Vector3Tpl<S>&, TaskFrame, FloatingBaseTermsTpl<S, 3, D>&);
#ifdef RNSIM_EXTERN_TEMPLATES
RNSIM_INSTANCES(extern template, RNSIM_SPATIAL_TERMS_INSTANCES, RNSIM_SPATIAL_TERMS_INSTANCE)
#endif

}  // namespace rnsim::spatial
