// The equations of motion of one phase (kinematic and dynamic modes) and its samples.
#include "planar/equations.hpp"

#include "rnsim/planar/terms.hpp"
#include "rnsim/control/servo.hpp"

namespace rnsim::sim {

void PhaseEquations::setModel(Model m) {
  model_ = std::move(m);
  dmodel_ = model_.cast<DualD>();
  data_ = std::make_unique<Data>(model_);
  ddata_ = std::make_unique<DataTpl<DualD>>(dmodel_);
  n_ = model_.nj();
  a_body_ = model_.frameABody();
  layout.n = n_;
  terms_ = PlanarTerms(n_);
  dterms_ = PlanarTermsTpl<DualD>(n_);
  ws_ = LawWorkspace(n_);
  dws_ = LawWorkspaceTpl<DualD>(n_);
  theta_dual_.resize(n_);
  dcmd_.resize(n_);
  cmd_ = dd_ = accel_ = tau_ = mwm_ = Eigen::VectorXd::Zero(n_);
  r_ = rd_ = Eigen::VectorXd::Zero(n_ + 1);
}

void PhaseEquations::begin(const Phase& ph, double t0, const Eigen::Ref<const Eigen::VectorXd>& y) {
  phase_ = &ph;
  t0_ = t0;
  law_state_.resize(0);
  if (ph.law) {
    computeFloatingBaseTerms(model_, *data_, y(0), y.segment(1, n_), com, ph.law->taskFrame(), terms_);
    law_state_ = ph.law->begin(terms_);
  }
}

// Joint-rate command and (if wanted) its time derivative along the motion with base rate
// wb and joint rates thd. With dual_only, the double terms are not recomputed and, unless
// this evaluation already has them, the command comes from the value part of the Dual
// evaluation.
void PhaseEquations::command(double tp, double phi, const Eigen::Ref<const Eigen::VectorXd>& theta, bool derivative,
                             double wb, const Eigen::Ref<const Eigen::VectorXd>& thd, bool dual_only) {
  const TaskFrame frame = phase_->law->taskFrame();
  if (!dual_only) {
    computeFloatingBaseTerms(model_, *data_, phi, theta, com, frame, terms_);
    phase_->law->rates(terms_, law_state_, tp, ws_, cmd_);
    terms_fresh_ = true;
  }
  if (!derivative) return;
  for (int i = 0; i < n_; ++i) theta_dual_(i) = DualD(theta(i), thd(i));
  const Eigen::Matrix<DualD, 2, 1> dcom(DualD(com.x()), DualD(com.y()));
  computeFloatingBaseTerms(dmodel_, *ddata_, DualD(phi, wb), theta_dual_, dcom, frame, dterms_);
  phase_->law->rates(dterms_, law_state_, DualD(tp, 1.0), dws_, dcmd_);
  for (int i = 0; i < n_; ++i) dd_(i) = dcmd_(i).d;
  // dual_only after a double pass of the same evaluation (kinematic mode): the double
  // command and terms stand (their value parts agree to round-off only: in double a serial
  // chain runs the fixed-size kernel, planar/terms.hpp), so full and lean samples agree
  if (dual_only && !terms_fresh_) {
    for (int i = 0; i < n_; ++i) cmd_(i) = dcmd_(i).v;
    if (want_terms_) {  // a sample: the double terms are the value part of the Dual ones
      valueOf(dterms_, terms_);
      terms_fresh_ = true;
    }
  }
}

void PhaseEquations::valueOf(const PlanarTermsTpl<DualD>& d, PlanarTerms& t) {
  for (int i = 0; i < n_; ++i) {
    t.theta(i) = d.theta(i).v;
    t.Hwm(0, i) = d.Hwm(0, i).v;
    t.J(0, i) = d.J(0, i).v;
    t.J(1, i) = d.J(1, i).v;
  }
  t.Hw(0, 0) = d.Hw(0, 0).v;
  t.x = Eigen::Vector2d(d.x(0).v, d.x(1).v);
  t.frame = d.frame;
}

void PhaseEquations::wheel(double ff, double phi, double wb, Outputs& o) const {
  const WheelCommand<double> c = wheelTorque(mw_, ff, phi, wb, phase_->wheel_params);
  o.tau_rw = c.tau;
  o.saturated = c.saturated;
}

void PhaseEquations::kinematicRhs(double tp, const Eigen::Ref<const Eigen::VectorXd>& y, double* yd, bool sample,
                                  Outputs& o) {
  const double phi = y(0);
  const auto theta = y.segment(1, n_);
  o.h = y(layout.wheelMomentum());
  command(tp, phi, theta, false, 0, cmd_, false);
  mw_ = terms_.Hw(0, 0);
  o.wb = (L0 - o.h - terms_.Hwm.dot(cmd_)) / mw_;
  rd_(0) = o.wb;
  rd_.tail(n_) = cmd_;
  const bool full_sample = sample && !opt_.lean_samples;  // a lean sample has no torques, no L_total
  if (phase_->wheel || full_sample)  // cmd is known: only the Dual pass for its derivative
    command(tp, phi, theta, true, o.wb, cmd_, true);
  if (full_sample) reducedDynamics(model_, *data_, r_, rd_, com);
  if (phase_->wheel) {
    const double cw = angularRowFromDual(ddata_->Ht, rd_, mw_, mwm_);
    wheel(wheelFeedForward(mwm_, cw, dd_), phi, o.wb, o);
  }
  if (yd) {
    Eigen::Map<Eigen::VectorXd> ydot(yd, layout.size());
    ydot(0) = o.wb;
    ydot.segment(1, n_) = cmd_;
    ydot(layout.wheelMomentum()) = -o.tau_rw;
  }
  if (full_sample) computedTorque(data_->Ht, data_->ct, o.tau_rw, dd_, tau_);
}

void PhaseEquations::dynamicRhs(double tp, const Eigen::Ref<const Eigen::VectorXd>& y, double* yd, bool sample,
                                Outputs& o) {
  const double phi = y(0);
  const auto theta = y.segment(1, n_);
  o.wb = y(layout.baseRate());
  const auto thd = y.segment(layout.jointRates(), n_);
  o.h = y(layout.wheelMomentum());
  rd_(0) = o.wb;
  rd_.tail(n_) = thd;
  double dwb = 0;
  if (phase_->law) {
    // The servo needs row 1 of eq. (1) only (m~w, m~wm, c~w), and the Dual pass of the
    // command has it; the joint torques (row 2) are for samples.
    command(tp, phi, theta, true, o.wb, thd, true);
    const double cw = angularRowFromDual(ddata_->Ht, rd_, mw_, mwm_);
    servoAcceleration(cmd_, dd_, thd, opt_.servo_time_constant, accel_);
    if (phase_->wheel) wheel(wheelFeedForward(mwm_, cw, accel_), phi, o.wb, o);
    dwb = (o.tau_rw - cw - mwm_.dot(accel_)) / mw_;
    if (sample && !opt_.lean_samples) {
      reducedDynamics(model_, *data_, r_, rd_, com);
      computedTorque(data_->Ht, data_->ct, o.tau_rw, accel_, tau_);
    }
  } else {
    reducedDynamics(model_, *data_, r_, rd_, com);
    mw_ = data_->Ht(0, 0);
    if (phase_->wheel) wheel(data_->ct(0), phi, o.wb, o);
    tau_ = phase_->torque;
    reducedForwardDynamicsAba(model_, *data_, r_, rd_, com, o.tau_rw, tau_);  // O(n); data's H~, c~ stay
    dwb = data_->rdd(0);
    accel_ = data_->rdd.tail(n_);
  }
  if (yd) {
    Eigen::Map<Eigen::VectorXd> ydot(yd, layout.size());
    ydot(0) = o.wb;
    ydot.segment(1, n_) = thd;
    ydot(layout.baseRate()) = dwb;
    ydot.segment(layout.jointRates(), n_) = accel_;
    ydot(layout.wheelMomentum()) = -o.tau_rw;
  }
}

void PhaseEquations::evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& y, double* yd, Sample* s) {
  const double tp = t - t0_;
  r_(0) = y(0);
  r_.tail(n_) = y.segment(1, n_);
  Outputs o;
  terms_fresh_ = false;
  want_terms_ = s != nullptr;
  if (layout.kinematic)
    kinematicRhs(tp, y, yd, s != nullptr, o);
  else
    dynamicRhs(tp, y, yd, s != nullptr, o);
  if (s) fillSample(t, y, o, *s);
}

// The end-effector target of the current phase: its law's, else its goal's, else null.
const EndEffectorTarget* PhaseEquations::target() const {
  const EndEffectorTarget* tg = phase_->law ? phase_->law->target() : nullptr;
  if (!tg && phase_->goal.kind == PhaseGoal::Kind::EndEffector) tg = &phase_->goal.target;
  return tg;
}

void PhaseEquations::fillSample(double t, const Eigen::Ref<const Eigen::VectorXd>& y, const Outputs& o, Sample& s) {
  const double phi = y(0);
  s.t = t;
  s.phi_b = phi;
  s.w_b = o.wb;
  s.theta = y.segment(1, n_);
  if (layout.kinematic)
    s.dtheta = cmd_;
  else
    s.dtheta = y.segment(layout.jointRates(), n_);
  s.tau_rw = o.tau_rw;
  s.saturated = o.saturated;
  s.h_w = o.h;
  const bool lean = opt_.lean_samples && phase_->law;  // torque phases compute both anyway
  s.tau = tau_;
  if (lean) s.tau.setConstant(std::numeric_limits<double>::quiet_NaN());
  // from the full H~ of reducedDynamics (an independent path from the laws' terms)
  s.L_total = lean ? std::numeric_limits<double>::quiet_NaN() : data_->Ht.row(0).dot(rd_) + o.h;  // rd = [w_b, dtheta]
  const EndEffectorTarget* tg = target();
  // the task terms in the target's frame (the command's terms are in the law's frame)
  const TaskFrame frame = phase_->law ? phase_->law->taskFrame() : tg ? tg->frame : TaskFrame::Inertial;
  if (!terms_fresh_ || terms_.frame != frame) computeFloatingBaseTerms(model_, *data_, phi, s.theta, com, frame, terms_);
  if (!y.allFinite() || !terms_.Hwm.allFinite() || !std::isfinite(terms_.Hw(0, 0)) || !tau_.allFinite())
    throw IntegrationError("the state diverged (non-finite " +
                           std::string(!y.allFinite() ? "state" : !tau_.allFinite() ? "joint torques" : "m~w or m~wm") +
                           "): check atol, rtol and the masses, inertias and gains");
  s.L_coupling = terms_.Hwm.dot(s.dtheta);
  s.L_scale = std::abs(terms_.Hw(0, 0) * o.wb) + terms_.Hwm.cwiseProduct(s.dtheta.transpose()).cwiseAbs().sum() +
              std::abs(o.h);
  s.base = data_->q.head<2>();
  s.ee = data_->ee;
  s.ee_A = inertialToA(data_->ee, data_->origin.col(a_body_), phi);
  const Eigen::Matrix2Xd& J = phase_->law ? phase_->law->taskJacobian(terms_, ws_) : farTaskJacobian(terms_, ws_);
  s.sigma_min = smallestSingularValue(J);
  s.drive_ratio = std::numeric_limits<double>::quiet_NaN();
  if (tg) {
    const Eigen::Vector2d dx = tg->error(terms_);
    s.ee_error = dx.norm();
    if (phase_->law && phase_->law->target()) s.drive_ratio = driveRatio(J, dx);  // isStalled's measure
    s.target = tg->frame == TaskFrame::Inertial ? tg->position
                                                : aToInertial(tg->position, data_->origin.col(a_body_), phi);
  } else {
    s.ee_error = std::numeric_limits<double>::quiet_NaN();
    s.target.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  s.joint_positions.resize(2, n_);
  for (int k = 0; k < n_; ++k) s.joint_positions.col(k) = data_->origin.col(model_.dof_body[k]);
}

}  // namespace rnsim::sim
