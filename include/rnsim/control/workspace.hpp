/// @file
/// Scratch of the controllers, so that evaluating a law does not allocate. One per
/// evaluation context (the simulator keeps one in double and one in Dual<double>).
#pragma once

#include <Eigen/Core>

namespace rnsim {

/// Buffers the laws of control/laws.hpp write, sized for n joints.
template <typename Scalar, int TaskDim = 2>
struct LawWorkspaceTpl {
  using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using TaskJacobian = Eigen::Matrix<Scalar, TaskDim, Eigen::Dynamic>;

  MatrixX P;             ///< RNS projector of eq. (3) (n x n)
  MatrixX G;             ///< split map of eq. (7) (n x (n-1))
  VectorX gw;            ///< g_w of eq. (7) (dim n)
  TaskJacobian J_far;    ///< FAR Jacobian of eq. (5) (TaskDim x n)
  TaskJacobian J_split;  ///< split Jacobian J^ of eq. (8) (TaskDim x (n-1))
  VectorX p, v, a, free; ///< scratch (dim n each)

  /// Allocates the buffers for @p n joints.
  explicit LawWorkspaceTpl(int n = 0) {
    const int nf = n > 0 ? n - 1 : 0;
    P = MatrixX::Zero(n, n);
    G = MatrixX::Zero(n, nf);
    gw = p = v = a = free = VectorX::Zero(n);
    J_far = TaskJacobian::Zero(TaskDim, n);
    J_split = TaskJacobian::Zero(TaskDim, nf);
  }
  /// Number of joints the buffers are sized for.
  int nj() const { return static_cast<int>(gw.size()); }
};

using LawWorkspace = LawWorkspaceTpl<double>;

}  // namespace rnsim
