/// @file
/// Equations of motion as first-order systems y' = f(t, y) for the Integrator, with a
/// torque callback evaluated inside the right-hand side. double only.
#pragma once

#include <functional>

#include "rnsim/planar/reduced.hpp"

namespace rnsim {

/// Torque callback: given time and the system state y, write the joint torques
/// tau_m (dim n) [N m or N] and the reaction-wheel torque on the base tau_rw [N m].
using TorqueFn = std::function<void(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                                    Eigen::Ref<Eigen::VectorXd> tau_m, double& tau_rw)>;

/// Full free-floating model with a reaction wheel.
/// State y = [q (nq), qdot (nq), h_w] (dim 2 nq + 1): h_w is the wheel's stored angular
/// momentum, dh_w/dt = -tau_rw, so bodies + wheel angular momentum is conserved.
class FullSystem {
 public:
  /// @p torque may be empty (zero torques).
  explicit FullSystem(Model model, TorqueFn torque = {})
      : model_(std::move(model)), data_(model_), torque_(std::move(torque)),
        tau_(Eigen::VectorXd::Zero(model_.nj())) {}
  /// Dimension of y.
  int size() const { return 2 * model_.nq() + 1; }
  /// y' = f(t, y). Allocation-free.
  void rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> yd) {
    const int nq = model_.nq();
    double trw = 0;
    tau_.setZero();
    if (torque_) torque_(t, y, tau_, trw);
    forwardDynamics(model_, data_, y.head(nq), y.segment(nq, nq), trw, tau_);
    yd.head(nq) = y.segment(nq, nq);
    yd.segment(nq, nq) = data_.qdd;
    yd(2 * nq) = -trw;
  }
  const Model& model() const { return model_; }
  Data& data() { return data_; }

 private:
  Model model_;
  Data data_;
  TorqueFn torque_;
  Eigen::VectorXd tau_;
};

/// Reduced model of eq. (1) (zero linear momentum, system CoM fixed at com) with a
/// reaction wheel. State y = [r (nr), rdot (nr), h_w], r = [phi_b, theta], nr = 1 + n.
class ReducedSystem {
 public:
  /// @p com: the fixed system CoM [m] (inertial frame).
  ReducedSystem(Model model, const Eigen::Vector2d& com, TorqueFn torque = {})
      : model_(std::move(model)), data_(model_), com_(com), torque_(std::move(torque)),
        tau_(Eigen::VectorXd::Zero(model_.nj())) {}
  int size() const { return 2 * (model_.nj() + 1) + 1; }
  void rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> yd) {
    const int nr = model_.nj() + 1;
    double trw = 0;
    tau_.setZero();
    if (torque_) torque_(t, y, tau_, trw);
    reducedForwardDynamics(model_, data_, y.head(nr), y.segment(nr, nr), com_, trw, tau_);
    yd.head(nr) = y.segment(nr, nr);
    yd.segment(nr, nr) = data_.rdd;
    yd(2 * nr) = -trw;
  }
  const Model& model() const { return model_; }
  Data& data() { return data_; }
  const Eigen::Vector2d& com() const { return com_; }

 private:
  Model model_;
  Data data_;
  Eigen::Vector2d com_;
  TorqueFn torque_;
  Eigen::VectorXd tau_;
};

}  // namespace rnsim
