/// @file
/// The floating-base terms: everything a reactionless law reads, in one struct, filled
/// by a dynamics backend in one call. This is the boundary between the multibody
/// algorithms (planar today, spatial next) and the controllers of control/: a law is a
/// pure function (terms, phase state, parameters, t) -> joint rates.
#pragma once

#include <Eigen/Core>

#include "rnsim/check.hpp"

namespace rnsim {

/// Frame in which a task (end-effector) point and its Jacobian are expressed.
///  - Inertial: the inertial frame; the Jacobian eliminates the base translation
///    through zero linear momentum (J_v of eqs. 4-8).
///  - A: frame {A} of CONVENTIONS.md (origin at joint 1, axes parallel to the base
///    frame; in 3D the base frame's axes at joint 1's origin). It moves with the base, so the Jacobian is that of ^A x_e itself: the
///    arm's own Jacobian with the base attitude held and no base-translation term.
enum class TaskFrame { Inertial, A };

/// Human-readable name of a task frame ("inertial", "A").
inline const char* taskFrameName(TaskFrame f) { return f == TaskFrame::A ? "A" : "inertial"; }

/// The floating-base terms every reactionless law needs, at one state.
/// @tparam RotDim rotational dimension of the base: 1 (planar), 3 (spatial).
/// @tparam TaskDim dimension of the task: 2 (planar point), 3 (spatial position), 6
/// (spatial pose: x = [position; rotation vector of R], J = [J_v; J_w], the angular rows
/// giving the end-effector's angular velocity in @c frame with the base attitude held).
/// Sizes are fixed at construction (n joints); filling them does not allocate.
template <typename Scalar, int RotDim, int TaskDim = (RotDim == 1 ? 2 : 3)>
struct FloatingBaseTermsTpl {
  static constexpr int kRotDim = RotDim;
  static constexpr int kTaskDim = TaskDim;
  using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using RotMatrix = Eigen::Matrix<Scalar, RotDim, RotDim>;
  using Coupling = Eigen::Matrix<Scalar, RotDim, Eigen::Dynamic>;
  using TaskVector = Eigen::Matrix<Scalar, TaskDim, 1>;
  using TaskJacobian = Eigen::Matrix<Scalar, TaskDim, Eigen::Dynamic>;

  VectorX theta;         ///< joint positions (dim n) [rad or m]
  RotMatrix Hw;          ///< H~_w: inertia of the whole system about the base CoM (m~w of eq. 1)
  Coupling Hwm;          ///< H~_wm: base-manipulator coupling inertia (RotDim x n, m~wm of eq. 1)
  TaskFrame frame = TaskFrame::Inertial;  ///< frame of x and J
  TaskVector x;          ///< task point (end-effector) in @c frame [m]
  TaskJacobian J;        ///< dx/dtheta in @c frame with the base attitude held (TaskDim x n)
  Eigen::Matrix<Scalar, 3, 3> R;  ///< pose tasks (TaskDim 6): the end-effector's orientation in @c frame

  /// Allocates the terms for @p n joints (all zero).
  explicit FloatingBaseTermsTpl(int n = 0)
      : theta(VectorX::Zero(n)), Hw(RotMatrix::Zero()), Hwm(Coupling::Zero(RotDim, n)),
        x(TaskVector::Zero()), J(TaskJacobian::Zero(TaskDim, n)), R(Eigen::Matrix<Scalar, 3, 3>::Identity()) {}
  /// Number of joints n.
  int nj() const { return static_cast<int>(theta.size()); }
};

/// Rotational dimension of the base for a task of dimension @p TaskDim (the laws are
/// templated on the task dimension): 1 for planar (2), 3 for spatial position (3) and
/// pose (6) tasks.
template <int TaskDim>
constexpr int rotDimOfTask() {
  static_assert(TaskDim == 2 || TaskDim == 3 || TaskDim == 6,
                "task dimension 2 (planar), 3 (spatial position) or 6 (spatial pose)");
  return TaskDim == 2 ? 1 : 3;
}

/// The terms of a law with task dimension @p TaskDim.
template <typename Scalar, int TaskDim>
using TaskTermsTpl = FloatingBaseTermsTpl<Scalar, rotDimOfTask<TaskDim>(), TaskDim>;

/// Planar terms (rotational dimension 1, task dimension 2).
template <typename Scalar>
using PlanarTermsTpl = FloatingBaseTermsTpl<Scalar, 1, 2>;
using PlanarTerms = PlanarTermsTpl<double>;

/// Spatial terms (rotational dimension 3, the end-effector position: task dimension 3).
template <typename Scalar>
using SpatialTermsTpl = FloatingBaseTermsTpl<Scalar, 3, 3>;
using SpatialTerms = SpatialTermsTpl<double>;

/// Spatial pose terms (rotational dimension 3, task dimension 6: position and orientation).
template <typename Scalar>
using PoseTermsTpl = FloatingBaseTermsTpl<Scalar, 3, 6>;
using PoseTerms = PoseTermsTpl<double>;

}  // namespace rnsim
