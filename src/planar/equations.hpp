// Internal (src/sim): the equations of motion of one phase, as CVODE integrates them,
// and the full sample at a state. Kinematic mode: joint rates = the law's command, base
// rate from angular momentum (eq. 2). Dynamic mode: eq. (1) with the computed-torque
// servo (CONVENTIONS.md) or open-loop torques.
#pragma once

#include <memory>

#include "rnsim/sim/simulator.hpp"

namespace rnsim::sim {

/// Layout of the state y (documented at Simulator::startPhase).
struct StateLayout {
  int n = 0;               ///< joints
  bool kinematic = true;   ///< mode
  int size() const { return kinematic ? n + 2 : 2 * n + 3; }
  int baseRate() const { return n + 1; }                          ///< w_b (dynamic mode)
  int jointRates() const { return n + 2; }                        ///< dtheta (dynamic mode)
  int wheelMomentum() const { return kinematic ? n + 1 : 2 * n + 2; }  ///< h_w
};

/// The right-hand side and the samples of the current phase. Owns the model (which a
/// capture replaces), the Data and the law's terms and workspaces (double and Dual).
class PhaseEquations {
 public:
  explicit PhaseEquations(const SimOptions& options) : opt_(options) {}
  /// Uses @p m from now on (at a run's start and at a capture); reallocates the buffers.
  void setModel(Model m);
  /// Phase @p ph starts at run time @p t0 and state @p y: the law records its state.
  void begin(const Phase& ph, double t0, const Eigen::Ref<const Eigen::VectorXd>& y);
  /// y' = f(t, y) into @p ydot (may be null) and, if @p s is given, the full sample.
  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& y, double* ydot, Sample* s);

  const Model& model() const { return model_; }
  Data& data() { return *data_; }
  /// The terms in the law's (or the goal's) frame after the last sample.
  const PlanarTerms& terms() const { return terms_; }
  LawWorkspace& workspace() { return ws_; }

  StateLayout layout;
  Eigen::Vector2d com = Eigen::Vector2d::Zero();  ///< fixed system CoM [m]
  double L0 = 0;                                  ///< total angular momentum [N m s]

 private:
  // What one evaluation found besides y' (for the sample).
  struct Outputs {
    double wb = 0, tau_rw = 0, h = 0;
    bool saturated = false;
  };
  void command(double tp, double phi, const Eigen::Ref<const Eigen::VectorXd>& theta, bool derivative, double wb,
               const Eigen::Ref<const Eigen::VectorXd>& thd, bool dual_only);
  void kinematicRhs(double tp, const Eigen::Ref<const Eigen::VectorXd>& y, double* yd, bool sample, Outputs& o);
  void dynamicRhs(double tp, const Eigen::Ref<const Eigen::VectorXd>& y, double* yd, bool sample, Outputs& o);
  void wheel(double ff, double phi, double wb, Outputs& o) const;
  void fillSample(double t, const Eigen::Ref<const Eigen::VectorXd>& y, const Outputs& o, Sample& s);
  const EndEffectorTarget* target() const;
  void valueOf(const PlanarTermsTpl<DualD>& d, PlanarTerms& t);

  const SimOptions& opt_;
  Model model_;
  ModelTpl<DualD> dmodel_;
  std::unique_ptr<Data> data_;
  std::unique_ptr<DataTpl<DualD>> ddata_;
  int n_ = 0, a_body_ = 0;
  const Phase* phase_ = nullptr;
  PhaseState law_state_;
  double t0_ = 0;
  PlanarTerms terms_;
  PlanarTermsTpl<DualD> dterms_;
  LawWorkspace ws_;
  LawWorkspaceTpl<DualD> dws_;
  VectorXdual theta_dual_, dcmd_;
  Eigen::VectorXd cmd_, dd_, accel_, tau_, r_, rd_, mwm_;
  double mw_ = 0;
  bool terms_fresh_ = false;  // terms_ hold this evaluation's state (in the law's frame)
  bool want_terms_ = false;   // this evaluation fills a sample
};

}  // namespace rnsim::sim
