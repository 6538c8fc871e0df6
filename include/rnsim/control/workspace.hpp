/// @file
/// Scratch of the controllers, so that evaluating a law does not allocate. One per
/// evaluation context (the simulator keeps one in double and one in Dual<double>).
#pragma once

#include <Eigen/Core>

namespace rnsim {

/// Buffers the laws of control/laws.hpp write, sized for n joints; @p RotDim attitude
/// joints (1 planar, 3 spatial).
template <typename Scalar, int TaskDim = 2, int RotDim = (TaskDim == 2 ? 1 : 3)>
struct LawWorkspaceTpl {
  using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using TaskJacobian = Eigen::Matrix<Scalar, TaskDim, Eigen::Dynamic>;
  using RotColumns = Eigen::Matrix<Scalar, Eigen::Dynamic, RotDim>;

  MatrixX P;             ///< RNS projector of eq. (3) (n x n)
  RotColumns U;          ///< the projector's scratch (n x RotDim)
  MatrixX G;             ///< split map of eq. (7) (n x (n-RotDim))
  RotColumns gw;         ///< g_w of eq. (7) (n x RotDim)
  TaskJacobian J_far;    ///< FAR Jacobian of eq. (5) (TaskDim x n)
  TaskJacobian J_split;  ///< split Jacobian J^ of eq. (8) (TaskDim x (n-RotDim))
  VectorX p, v, a, free; ///< scratch (dim n each)

  /// Allocates the buffers for @p n joints.
  explicit LawWorkspaceTpl(int n = 0) {
    const int nf = n > RotDim ? n - RotDim : 0;
    P = MatrixX::Zero(n, n);
    U = RotColumns::Zero(n, RotDim);
    G = MatrixX::Zero(n, nf);
    gw = RotColumns::Zero(n, RotDim);
    p = v = a = free = VectorX::Zero(n);
    J_far = TaskJacobian::Zero(TaskDim, n);
    J_split = TaskJacobian::Zero(TaskDim, nf);
  }
  /// Number of joints the buffers are sized for.
  int nj() const { return static_cast<int>(p.size()); }
};

using LawWorkspace = LawWorkspaceTpl<double>;

}  // namespace rnsim
