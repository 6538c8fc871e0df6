// The spatial torque-driven simulator (include/rnsim/sim/spatial_simulator.hpp).
#include "rnsim/sim/spatial_simulator.hpp"

#include <chrono>
#include <type_traits>

#include "sim/output_grid.hpp"
#include "sim/phase_checks.hpp"
#include "rnsim/control/quintic.hpp"
#include "rnsim/io/format.hpp"
#include "rnsim/control/diagnostics.hpp"
#include "rnsim/control/laws.hpp"
#include "rnsim/spatial.hpp"

namespace rnsim::spatial {

namespace {

// Offsets into y for n joints and nw wheels (file comment of the header).
struct Layout {
  int n = 0, nw = 0;
  bool full = false;
  int quat() const { return full ? 3 : 0; }
  int theta() const { return quat() + 4; }
  int vel() const { return theta() + n; }       // full: v (6 + n); reduced: r_dot (3 + n)
  int wb() const { return vel() + (full ? 3 : 0); }
  int thetaDot() const { return wb() + 3; }
  int wheels() const { return thetaDot() + n; }
  int size() const { return wheels() + nw; }
};

// A phase law of task dimension D (3: position, 6: pose) with its terms and scratch, in
// double (the kinematic command, the samples) and in Dual (the servo's feed-forward).
template <int D>
struct LawSlot {
  const RateLawTpl<D>* law = nullptr;  // the current phase's (which owns it)
  TaskTermsTpl<double, D> terms;
  TaskWorkspaceTpl<double, D> ws;
  TaskTermsTpl<DualD, D> dterms;
  TaskWorkspaceTpl<DualD, D> dws;
  void resize(int n) {
    terms = TaskTermsTpl<double, D>(n);
    ws = TaskWorkspaceTpl<double, D>(n);
    dterms = TaskTermsTpl<DualD, D>(n);
    dws = TaskWorkspaceTpl<DualD, D>(n);
  }
};

}  // namespace

struct Simulator::Impl {
  Model model;
  SimOptions opt;
  Layout L;
  std::unique_ptr<Data> data;
  Eigen::Vector3d g = Eigen::Vector3d::Zero();  // reduced: the fixed system CoM
  const TorquePhase* phase = nullptr;
  double t0 = 0;                                 // phase start
  Eigen::VectorXd theta_start;                   // PD reference start
  Eigen::VectorXd tau, tau_w, tau_full, tau_r, ref, ref_d, ref_dd;
  Eigen::Vector3d nb = Eigen::Vector3d::Zero();  // the wheels' moment on the base (base frame)
  // rate-law phases: the law's phase state, its command in Dual (value: the command; derivative:
  // its time derivative along the motion), the servo's joint accelerations and the base's
  std::unique_ptr<ModelTpl<DualD>> dmodel;
  std::unique_ptr<DataTpl<DualD>> ddata;
  LawSlot<3> pos;   // position laws (TorquePhase::rate_law)
  LawSlot<6> pose;  // pose laws (TorquePhase::pose_law)
  VectorXdual dcmd, sd;
  PhaseState law_state;
  Eigen::VectorXd cmd, ff, acc, rd;
  Eigen::Vector3d dwb = Eigen::Vector3d::Zero();
  // kinematic mode: the command in double, the base rate from the conserved momentum L0
  Eigen::Vector3d L0 = Eigen::Vector3d::Zero(), wb_kin = Eigen::Vector3d::Zero();
  // three-axis wheel attitude control: the attitude held, the wheel axes (3 x nw)
  Eigen::Matrix3d R_hold = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d R_run = Eigen::Matrix3d::Identity();  // the base attitude at t = 0 (the attitude constraint's reference)
  Eigen::Matrix3Xd A;
  bool wheel_saturated = false;
  Eigen::VectorXd h_null, h_kin;  // kinematic mode: the wheels' momentum outside A's row space, and h
  bool kinematic() const { return opt.mode == SimMode::Kinematic; }

  Impl(Model m, SimOptions o) : model(std::move(m)), opt(std::move(o)) { setModel(model); }

  void setModel(Model m) {
    model = std::move(m);
    data = std::make_unique<Data>(model);
    dmodel = std::make_unique<ModelTpl<DualD>>(model.cast<DualD>());
    ddata = std::make_unique<DataTpl<DualD>>(*dmodel);
    L.n = model.nj();
    L.nw = model.nw();
    L.full = opt.formulation == Formulation::Full;
    tau = ref = ref_d = ref_dd = cmd = ff = acc = Eigen::VectorXd::Zero(L.n);
    tau_w = Eigen::VectorXd::Zero(L.nw);
    tau_full = Eigen::VectorXd::Zero(model.nv());
    tau_r = rd = Eigen::VectorXd::Zero(model.nr());
    pos.resize(L.n);
    pose.resize(L.n);
    dcmd = VectorXdual::Zero(L.n);
    sd = VectorXdual::Zero(4 + L.n);
    h_null = h_kin = Eigen::VectorXd::Zero(L.nw);
    A.resize(3, L.nw);
    for (int k = 0; k < L.nw; ++k) A.col(k) = model.wheels[k].axis;
  }

  void checkPhase(const TorquePhase& ph) const;
  void begin(const TorquePhase& ph, double t, Eigen::VectorXd& y);
  void capture(const Payload& p, Eigen::VectorXd& y);
  void torques(double t, const Eigen::Ref<const Eigen::VectorXd>& y);
  void rateServo(double t, const Eigen::Ref<const Eigen::VectorXd>& y);
  void wheelAttitude(const Eigen::Ref<const Eigen::VectorXd>& y);
  void kinematicRates(double t, const Eigen::Ref<const Eigen::VectorXd>& y);
  void setKinematicVelocities(double t, Eigen::VectorXd& y);
  void idealWheelTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& y);
  void startLaw(const TorquePhase& ph, const Eigen::Ref<const Eigen::VectorXd>& y);
  /// Calls f(slot) with the phase law's slot (pose or position law).
  template <typename F>
  void withLaw(const TorquePhase& ph, F&& f) {
    if (ph.pose_law) {
      pose.law = ph.pose_law.get();
      f(pose);
    } else {
      pos.law = ph.rate_law.get();
      f(pos);
    }
  }
  /// The slot's double terms at state y (reduced formulation) in @p frame.
  template <int D>
  const TaskTermsTpl<double, D>& terms(LawSlot<D>& slot, const Eigen::Ref<const Eigen::VectorXd>& y, TaskFrame frame) {
    computeFloatingBaseTerms(model, *data, y.head(4 + L.n), g, frame, slot.terms);
    return slot.terms;
  }
  /// The slot's Dual terms at the positions sd (seeded), the law's command into dcmd.
  template <int D>
  void dualRates(LawSlot<D>& slot, double t) {
    const Eigen::Matrix<DualD, 3, 1> gd(DualD(g(0)), DualD(g(1)), DualD(g(2)));
    computeFloatingBaseTerms(*dmodel, *ddata, sd, gd, slot.law->taskFrame(), slot.dterms);
    slot.law->rates(slot.dterms, law_state, DualD(t - t0, 1.0), slot.dws, dcmd);
  }
  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> yd);
  void state(const Eigen::Ref<const Eigen::VectorXd>& y);  // data.q, data.vfull and the kinematics at y
  Sample sample(double t, const Eigen::Ref<const Eigen::VectorXd>& y);
  void taskFigures(const Eigen::Ref<const Eigen::VectorXd>& y, Sample& s);
  void fullSample(Sample& s);
  void finishTarget(const TorquePhase& ph, const Eigen::VectorXd& y, PhaseReport& r);
  void finishChecks(const TorquePhase& ph, PhaseReport& r, const sim::JointLimitWatch<Model>& limits) const;
  PhaseReport runPhase(const TorquePhase& ph, int index, Integrator& integ, double& t, long& k, Eigen::VectorXd& y,
                       const std::function<void(const Sample&)>& on_sample, const Sample& first);
};

void Simulator::Impl::checkPhase(const TorquePhase& ph) const {
  const std::string at = "phase '" + ph.name + "': ";
  if (!(ph.duration > 0) || !std::isfinite(ph.duration))
    throw ModelError(at + "duration must be > 0 s, got " + formatNumber(ph.duration, 10));
  if (ph.law == TorquePhase::Law::OpenLoop) {
    RNSIM_CHECK_ARGUMENT_SIZE("spatial::Simulator", "torque", ph.torque.size(), L.n);
  } else if (ph.law == TorquePhase::Law::JointPd) {
    RNSIM_CHECK_ARGUMENT_SIZE("spatial::Simulator", "goal", ph.goal.size(), L.n);
    RNSIM_CHECK_ARGUMENT_SIZE("spatial::Simulator", "kp", ph.kp.size(), L.n);
    RNSIM_CHECK_ARGUMENT_SIZE("spatial::Simulator", "kd", ph.kd.size(), L.n);
  } else {
    if (!ph.rate_law == !ph.pose_law) throw ModelError(at + "a rate-law phase needs one law (rate_law or pose_law)");
    if (L.full)
      throw ModelError(at + "the rate law '" + ph.controllerName() +
                       "' needs the reduced formulation (simulation.formulation: reduced)");
    if (!(opt.servo_time_constant > 0)) throw ModelError(at + "servo_time_constant must be > 0 s");
    if (ph.wheel_attitude) allocateWheelTorques(A, Eigen::Vector3d::Zero(), Eigen::VectorXd(L.nw));  // the axes span 3-D
  }
  if (kinematic() && ph.law != TorquePhase::Law::Rate)
    throw ModelError(at + "the controller '" + ph.controllerName() + "' is torque-driven: it needs simulation.mode: dynamic");
  if (kinematic() && L.full) throw ModelError(at + "the kinematic mode needs the reduced formulation");
  if (ph.wheel_torque.size() != 0) RNSIM_CHECK_ARGUMENT_SIZE("spatial::Simulator", "wheel_torque", ph.wheel_torque.size(), L.nw);
}

void Simulator::Impl::state(const Eigen::Ref<const Eigen::VectorXd>& y) {
  Data& d = *data;
  if (L.full) {
    d.q = y.head(model.nq());
    d.vfull = y.segment(L.vel(), model.nv());
    forwardKinematics(model, d, d.q);
    forwardVelocities(model, d, d.vfull);
  } else {
    placeBaseAtCom(model, d, y.head(4 + L.n), g);
    baseVelocityFromMomentum(model, d, y.segment(L.vel(), model.nr()));
  }
}

// A rate-law phase at (t, y): the command and its exact time derivative from one Dual pass
// of the law (positions seeded with their rates), the servo's joint accelerations acc, and
// from the angular rows of the reduced equations the base's dwb and the joint torques tau.
// Needs nb (the wheels' moment).
void Simulator::Impl::rateServo(double t, const Eigen::Ref<const Eigen::VectorXd>& y) {
  const TorquePhase& ph = *phase;
  const int n = L.n;
  const auto wb = y.segment<3>(L.wb());
  const auto thd = y.segment(L.thetaDot(), n);
  const Eigen::Vector4d qd = quaternionRate<double>(y.segment<4>(L.quat()), wb, opt.quaternion_gain);
  for (int i = 0; i < 4; ++i) sd(i) = DualD(y(L.quat() + i), qd(i));
  for (int k = 0; k < n; ++k) sd(4 + k) = DualD(y(L.theta() + k), thd(k));
  withLaw(ph, [&](auto& slot) { dualRates(slot, t); });
  for (int k = 0; k < n; ++k) {
    cmd(k) = dcmd(k).v;
    ff(k) = dcmd(k).d;
  }
  servoAcceleration(cmd, ff, thd, opt.servo_time_constant, acc);
  rd << wb, thd;
  reducedDynamics(model, *data, y.head(4 + n), rd, g);
  if (ph.wheel_attitude) wheelAttitude(y);
  dwb = computedTorque(data->Ht, data->ct, nb, acc, tau);
}

// The three-axis wheel law at y (after reducedDynamics and the servo's acc): the moment
// that makes dw_b = -kp e - kd w_b with the joints' reaction fed forward, allocated to the
// wheels (A tau_w = -u - w_b x A h, as wheelBaseMoment acts), saturated per wheel; nb then.
void Simulator::Impl::wheelAttitude(const Eigen::Ref<const Eigen::VectorXd>& y) {
  const TorquePhase& ph = *phase;
  const auto wb = y.segment<3>(L.wb());
  const auto h = y.tail(L.nw);
  const Eigen::Matrix3d R = quaternionToMatrix<double>(y.segment<4>(L.quat()));
  const Eigen::Vector3d e = matrixToRotationVector<double>((R_hold.transpose() * R).eval());
  const Eigen::Vector3d u = wheelAttitudeMoment(data->Ht, data->ct, acc, e, Eigen::Vector3d(wb), ph.wheel_gains);
  const Eigen::Vector3d hv = A * h;
  allocateWheelTorques(A, Eigen::Vector3d(-u - wb.cross(hv)), tau_w);
  wheel_saturated = false;
  for (int k = 0; k < L.nw; ++k) {
    const Wheel& w = model.wheels[k];
    double tk = std::max(-w.max_torque, std::min(w.max_torque, tau_w(k)));
    if (std::abs(h(k)) >= w.max_momentum && tk * h(k) > 0) tk = 0;  // at its momentum limit
    wheel_saturated = wheel_saturated || tk != tau_w(k);
    tau_w(k) = tk;
  }
  nb = wheelBaseMoment(model, wb, h, tau_w);
}

// Kinematic mode, a rate-law phase at (t, y): the command (in cmd) exactly as
// the joint rates, and the base rate that keeps the angular momentum at L0:
// H~_w w_b = R_b^T L0 - H~_wm theta_dot - sum_k h_k a_k (base axes).
void Simulator::Impl::kinematicRates(double t, const Eigen::Ref<const Eigen::VectorXd>& y) {
  const TorquePhase& ph = *phase;
  Eigen::Matrix3d Hw;
  Eigen::Vector3d rhs = data->R[0].transpose() * L0;
  withLaw(ph, [&](auto& slot) {
    const auto& tt = terms(slot, y, slot.law->taskFrame());
    slot.law->rates(tt, law_state, t - t0, slot.ws, cmd);
    rhs.noalias() -= tt.Hwm * cmd;
    Hw = tt.Hw;
  });
  tau.setZero();
  if (ph.wheel_attitude) {  // ideal wheels: the base is held (w_b = 0), the wheels take the momentum
    wb_kin.setZero();
    allocateWheelTorques(A, rhs, h_kin);  // minimum-norm A h = R_b^T L0 - H~_wm theta_dot ...
    h_kin += h_null;                      // ... plus what the wheels held outside A's row space
    return;
  }
  for (int k = 0; k < L.nw; ++k) rhs -= y(L.wheels() + k) * model.wheels[k].axis;
  wb_kin = Hw.ldlt().solve(rhs);
}

// Kinematic mode, a wheel-held phase: the ideal wheels' torques tau_w = dh/dt. With the
// base held (w_b = 0: R_b and L0 constant) A h = R_b^T L0 - H~_wm theta_dot + const, so
// dh/dt is the minimum-norm solution of A dh/dt = -d/dt(H~_wm theta_dot), the derivative
// exact from one Dual pass of the terms and the law (positions seeded with their rates).
// Needs cmd (kinematicRates at y).
void Simulator::Impl::idealWheelTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& y) {
  const TorquePhase& ph = *phase;
  for (int i = 0; i < 4; ++i) sd(i) = DualD(y(L.quat() + i), 0.0);
  for (int k = 0; k < L.n; ++k) sd(4 + k) = DualD(y(L.theta() + k), cmd(k));
  Eigen::Vector3d dm = Eigen::Vector3d::Zero();  // d/dt(H~_wm theta_dot)
  withLaw(ph, [&](auto& slot) {
    dualRates(slot, t);
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < L.n; ++k) dm(i) += (slot.dterms.Hwm(i, k) * dcmd(k)).d;
  });
  allocateWheelTorques(A, Eigen::Vector3d(-dm), tau_w);
}

// Kinematic mode: the state's velocity entries from its positions (the sample, the next
// phase and a capture read them).
void Simulator::Impl::setKinematicVelocities(double t, Eigen::VectorXd& y) {
  kinematicRates(t, y);
  y.segment<3>(L.wb()) = wb_kin;
  y.segment(L.thetaDot(), L.n) = cmd;
  if (phase->wheel_attitude) y.tail(L.nw) = h_kin;
}

// Wheel torques (tau_w), their moment on the base (nb) and the joint torques (tau) at time
// t and state y; for a rate-law phase also the servo's accelerations (rateServo).
void Simulator::Impl::torques(double t, const Eigen::Ref<const Eigen::VectorXd>& y) {
  const TorquePhase& ph = *phase;
  for (int k = 0; k < L.nw; ++k) {
    const double lim = model.wheels[k].max_torque, u = ph.wheel_torque.size() ? ph.wheel_torque(k) : 0.0;
    tau_w(k) = std::max(-lim, std::min(lim, u));
  }
  nb = wheelBaseMoment(model, y.segment<3>(L.wb()), y.tail(L.nw), tau_w);
  if (ph.law == TorquePhase::Law::Rate) {
    if (kinematic())
      kinematicRates(t, y);
    else
      rateServo(t, y);
  } else if (ph.law == TorquePhase::Law::OpenLoop) {
    tau = ph.torque;
  } else {
    if (ph.ramp_time > 0) {
      quinticTrajectory(theta_start, ph.goal, ph.ramp_time, t - t0, ref, ref_d, ref_dd);
    } else {
      ref = ph.goal;
      ref_d.setZero();
    }
    tau = ph.kp.cwiseProduct(ref - y.segment(L.theta(), L.n)) + ph.kd.cwiseProduct(ref_d - y.segment(L.thetaDot(), L.n));
  }
}

void Simulator::Impl::evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> yd) {
  torques(t, y);
  const auto q4 = y.segment<4>(L.quat());
  const auto wb = y.segment<3>(L.wb());
  Data& d = *data;
  if (phase->law == TorquePhase::Law::Rate && kinematic()) {
    yd.segment<4>(L.quat()) = quaternionRate<double>(q4, wb_kin, opt.quaternion_gain);
    yd.segment(L.theta(), L.n) = cmd;
    yd.segment<3>(L.wb()).setZero();  // the velocity entries are set from the positions (setKinematicVelocities)
    yd.segment(L.thetaDot(), L.n).setZero();
    yd.tail(L.nw) = tau_w;
    return;
  }
  if (phase->law == TorquePhase::Law::Rate) {
    yd.segment<3>(L.wb()) = dwb;
    yd.segment(L.thetaDot(), L.n) = acc;
  } else if (L.full) {
    tau_full << Eigen::Vector3d::Zero(), nb, tau;
    forwardDynamicsAba(model, d, y.head(model.nq()), y.segment(L.vel(), model.nv()), tau_full);
    yd.head<3>() = d.R[0] * y.segment<3>(L.vel());
    yd.segment(L.vel(), model.nv()) = d.ddq;
  } else {
    tau_r << nb, tau;
    reducedForwardDynamicsAba(model, d, y.head(4 + L.n), y.segment(L.vel(), model.nr()), g, tau_r);
    yd.segment(L.vel(), model.nr()) = d.rdd;
  }
  yd.segment<4>(L.quat()) = quaternionRate<double>(q4, wb, opt.quaternion_gain);
  yd.segment(L.theta(), L.n) = y.segment(L.thetaDot(), L.n);
  yd.tail(L.nw) = tau_w;
}

Sample Simulator::Impl::sample(double t, const Eigen::Ref<const Eigen::VectorXd>& y_in) {
  Eigen::VectorXd y = y_in;
  if (kinematic()) setKinematicVelocities(t, y);
  torques(t, y);
  if (kinematic() && phase->law == TorquePhase::Law::Rate && phase->wheel_attitude) idealWheelTorques(t, y);
  state(y);
  Data& d = *data;
  Sample s;
  s.t = t;
  s.base_position = d.base_position;
  s.quaternion_norm = y.segment<4>(L.quat()).norm();
  s.quaternion = y.segment<4>(L.quat()) / s.quaternion_norm;
  s.v_b = d.vfull.head<3>();
  s.w_b = d.vfull.segment<3>(3);
  s.theta = d.q.tail(L.n);
  s.dtheta = d.vfull.tail(L.n);
  s.tau = tau;
  s.tau_w = tau_w;
  s.h = y.tail(L.nw);
  if (opt.lean_samples) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.com = s.P = s.L = Eigen::Vector3d::Constant(nan);
    s.energy = s.momentum_scale = nan;
  } else {
    fullSample(s);
  }
  taskFigures(y, s);
  return s;
}

// What only the trajectory output and the drift figures need (skipped by lean samples):
// the frames, the CoM, the momenta, the energy and the momentum scale at data's state.
void Simulator::Impl::fullSample(Sample& s) {
  Data& d = *data;
  s.frames.resize(3, static_cast<Eigen::Index>(model.frames.size()));
  for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) s.frames.col(f) = framePosition(model, d, f);
  s.com = centerOfMass(model, d);
  const Vector6Tpl<double> hg = centroidalMomentum(model, d, s.h);
  s.P = hg.head<3>();
  s.L = hg.tail<3>();
  s.energy = kineticEnergy(model, d) + wheelEnergy(model, s.h);
  const Eigen::Vector3d gr = comFromBase(model, d);
  for (int i = 0; i < model.nb(); ++i) {  // the size of the terms whose sum L is
    const Eigen::Vector3d w = d.v[i].head<3>(), vc = d.v[i].tail<3>() + w.cross(d.com[i]);
    s.momentum_scale += (d.R[i] * model.bodies[i].inertia * d.R[i].transpose() * w).norm() +
                        model.bodies[i].mass * (d.com[i] - gr).cross(vc).norm();
  }
  s.momentum_scale += s.h.cwiseAbs().sum();
}

// A rate-law phase with an end-effector target: the error (position; pose laws also the
// orientation's angle) and the task Jacobian's sigma_min.
void Simulator::Impl::taskFigures(const Eigen::Ref<const Eigen::VectorXd>& y, Sample& s) {
  if (!phase || !phase->hasTarget()) return;
  withLaw(*phase, [&](auto& slot) {
    constexpr int D = std::decay_t<decltype(slot.terms)>::kTaskDim;
    const auto* target = slot.law->target();
    const auto& tt = terms(slot, y, target->frame);
    const Eigen::Matrix<double, D, 1> e = target->error(tt);
    s.ee_error = e.template head<3>().norm();
    if constexpr (D == 6) s.ee_orientation_error = e.template tail<3>().norm();
    const Eigen::Vector3d p = target->position.template head<3>();
    s.target = target->frame == TaskFrame::Inertial
                   ? p
                   : Eigen::Vector3d(data->base_position + frameAOrigin(model, *data, model.ee_frame) + data->R[0] * p);
    const auto& J = slot.law->taskJacobian(tt, slot.ws);
    s.sigma_min = smallestSingularValue<D>(J);
    s.manipulability = manipulability<D>(J);
    s.drive_ratio = driveRatio(J, e);
  });
}

// The payload joins the body of its frame; v' = H'^-1 H v keeps the generalized momentum.
void Simulator::Impl::capture(const Payload& p, Eigen::VectorXd& y) {
  state(y);
  Data& d = *data;
  const Eigen::VectorXd q = d.q;
  const Eigen::VectorXd mom = massMatrix(model, d, q) * d.vfull;
  Model m = attachBody(model, p.frame, p.mass, p.com, p.inertia);
  setModel(std::move(m));
  Data& d2 = *data;
  const Eigen::VectorXd v = massMatrix(model, d2, q).llt().solve(mom);
  forwardKinematics(model, d2, q);
  g = centerOfMass(model, d2);
  if (L.full) {
    y.segment(L.vel(), model.nv()) = v;
  } else {
    y.segment(L.vel(), model.nr()) = v.tail(model.nr());
  }
}

void Simulator::Impl::begin(const TorquePhase& ph, double t, Eigen::VectorXd& y) {
  checkPhase(ph);
  phase = &ph;
  t0 = t;
  if (ph.payload.frame >= 0) capture(ph.payload, y);
  startLaw(ph, y);
  if (kinematic()) setKinematicVelocities(t, y);
}

// What the phase's law records at its start: the PD reference's start, the rate law's state.
void Simulator::Impl::startLaw(const TorquePhase& ph, const Eigen::Ref<const Eigen::VectorXd>& y) {
  theta_start = y.segment(L.theta(), L.n);
  if (ph.law == TorquePhase::Law::Rate)
    withLaw(ph, [&](auto& slot) { law_state = slot.law->begin(terms(slot, y, slot.law->taskFrame())); });
  R_hold = quaternionToMatrix<double>(y.segment<4>(L.quat()));
  if (ph.wheel_attitude && L.nw > 0) {  // the part of h the base does not feel (null space of A)
    Eigen::VectorXd hr(L.nw);
    allocateWheelTorques(A, Eigen::Vector3d(A * y.tail(L.nw)), hr);
    h_null = y.tail(L.nw) - hr;
  }
}

PhaseReport Simulator::Impl::runPhase(const TorquePhase& ph, int index, Integrator& integ, double& t, long& k,
                                      Eigen::VectorXd& y, const std::function<void(const Sample&)>& on_sample,
                                      const Sample& first) {
  const auto w0 = std::chrono::steady_clock::now();
  const IntegratorStats st0 = integ.stats();
  begin(ph, t, y);
  PhaseReport r;
  r.name = ph.name;
  r.controller = ph.controllerName();
  r.t_start = t;
  const bool torque_free = ph.law == TorquePhase::Law::OpenLoop && ph.torque.isZero(0) &&
                           (ph.wheel_torque.size() == 0 || ph.wheel_torque.isZero(0));
  const Eigen::Matrix3d R0 = quaternionToMatrix<double>(y.segment<4>(L.quat()));
  double E0 = 0;
  Eigen::Vector3d com0 = Eigen::Vector3d::Zero();
  bool started = false;
  double ee_error = std::numeric_limits<double>::infinity(), drive_ratio = std::numeric_limits<double>::quiet_NaN();
  double t_sample = t;
  const sim::JointLimitWatch<Model> limits(model);
  auto record = [&](double tt) {
    Sample s = sample(tt, y);
    s.phase = index;
    if (!started) {  // after a capture the CoM and the energy start anew
      E0 = s.energy;
      com0 = s.com;
      started = true;
    }
    const Eigen::Matrix3d R = quaternionToMatrix<double>(s.quaternion);
    r.max_attitude_change_deg = std::max(r.max_attitude_change_deg, matrixToRotationVector<double>(R0.transpose() * R).norm() * 180 / M_PI);
    r.max_attitude_deg = std::max(r.max_attitude_deg, matrixToRotationVector<double>(R_run.transpose() * R).norm() * 180 / M_PI);
    r.max_P_drift = std::max(r.max_P_drift, (s.P - first.P).norm());
    r.max_L_drift = std::max(r.max_L_drift, (s.L - first.L).norm());
    r.max_com_drift = std::max(r.max_com_drift, (s.com - com0).norm());
    if (torque_free) r.max_energy_drift = std::max(std::isnan(r.max_energy_drift) ? 0.0 : r.max_energy_drift, std::abs(s.energy - E0));
    r.momentum_scale = std::max(r.momentum_scale, s.momentum_scale);
    r.max_quaternion_norm_error = std::max(r.max_quaternion_norm_error, std::abs(s.quaternion_norm - 1));
    if (ph.wheel_attitude && wheel_saturated && tt > r.t_start) r.wheel_saturation_time += opt.output_dt;
    for (int j = 0; j < L.nw; ++j) {
      r.peak_wheel_torque = std::max(r.peak_wheel_torque, std::abs(s.tau_w(j)));
      r.peak_wheel_momentum = std::max(r.peak_wheel_momentum, std::abs(s.h(j)));
      r.wheel_momentum_exceeded = r.wheel_momentum_exceeded || std::abs(s.h(j)) > model.wheels[j].max_momentum;
    }
    if (ph.law != TorquePhase::Law::OpenLoop && ph.goal.size() == L.n) {  // NaN: a joint the law does not drive
      r.final_joint_error = 0;
      for (int j = 0; j < L.n; ++j)
        if (!std::isnan(ph.goal(j))) r.final_joint_error = std::max(r.final_joint_error, std::abs(ph.goal(j) - s.theta(j)));
    }
    if (!std::isnan(s.sigma_min)) r.min_sigma = std::isnan(r.min_sigma) ? s.sigma_min : std::min(r.min_sigma, s.sigma_min);
    if (!std::isnan(s.manipulability))
      r.min_manipulability = std::isnan(r.min_manipulability) ? s.manipulability : std::min(r.min_manipulability, s.manipulability);
    if (!std::isnan(s.ee_error)) ee_error = s.ee_error;
    drive_ratio = s.drive_ratio;
    t_sample = tt;
    limits.record(s.t, s.theta, s.dtheta, s.tau, r.limit_violations);
    for (int j = 0; j < L.n; ++j)
      if (model.bodies[model.dof_body[j]].joint == JointType::Revolute)
        r.peak_joint_rate = std::max(r.peak_joint_rate, std::abs(s.dtheta(j)));
    if (on_sample) on_sample(s);
  };
  sim::PhaseStop stop(opt.stop_error, ph.hasTarget(), opt.stall_stop_window, opt.stall_stop_after, ph.duration,
                      ph.goal_tolerance, opt.stall_rel_tol, opt.output_dt);
  sim::integrateOnGrid(integ, t, t + ph.duration, k, opt.output_dt, y, record,
                       [&] { return stop.update(t_sample - r.t_start, ee_error, drive_ratio); });
  r.t_end = t;
  r.stopped_stalled = stop.stopped_stalled;
  if (kinematic()) setKinematicVelocities(t, y);  // what the next phase (and a capture) starts from
  if (ph.hasTarget()) finishTarget(ph, y, r);
  if (!std::isnan(r.final_joint_error)) r.goal_met = r.final_joint_error <= ph.joint_tolerance;
  finishChecks(ph, r, limits);
  const IntegratorStats st1 = integ.stats();
  r.steps = st1.steps - st0.steps;
  r.rhs_evals = st1.rhs_evals - st0.rhs_evals;
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return r;
}

// The checks both backends make (sim/phase_checks.hpp) and the wheels' momentum limits.
void Simulator::Impl::finishChecks(const TorquePhase& ph, PhaseReport& r, const sim::JointLimitWatch<Model>& limits) const {
  sim::finishChecks(r, ph, r.peak_wheel_torque, r.max_L_drift, r.momentum_scale, opt.momentum_drift_tolerance, limits);
  if (r.wheel_momentum_exceeded)
    r.violate("peak |h| " + formatNumber(r.peak_wheel_momentum, 6) + " N m s beyond a wheel's max_momentum");
}

// The end of a phase with an end-effector target: reached, or stalled (isStalled; pose
// laws: on the whole error, metres and radians).
void Simulator::Impl::finishTarget(const TorquePhase& ph, const Eigen::VectorXd& y, PhaseReport& r) {
  withLaw(ph, [&](auto& slot) {
    constexpr int D = std::decay_t<decltype(slot.terms)>::kTaskDim;
    const auto* target = slot.law->target();
    const auto& tt = terms(slot, y, target->frame);
    const Eigen::Matrix<double, D, 1> dx = target->error(tt);
    r.final_ee_error = dx.template head<3>().norm();
    r.goal_met = r.final_ee_error <= ph.goal_tolerance;
    if constexpr (D == 6) {
      r.final_orientation_error = dx.template tail<3>().norm();
      r.goal_met = r.goal_met && r.final_orientation_error <= ph.orientation_tolerance;
    }
    if (r.goal_met) return;
    const auto& J = slot.law->taskJacobian(tt, slot.ws);
    r.final_drive = (J.transpose() * dx).norm();
    r.stalled = isStalled(J, dx, ph.goal_tolerance, opt.stall_rel_tol);
  });
}

Simulator::Simulator(Model model, SimOptions options) : impl_(new Impl(std::move(model), std::move(options))) {}
Simulator::~Simulator() = default;

Eigen::VectorXd Simulator::initialState(const InitialState& in) {
  Impl& s = *impl_;
  const Model& m = s.model;
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::Simulator", "theta", in.theta.size(), m.nj());
  if (in.dtheta.size()) RNSIM_CHECK_ARGUMENT_SIZE("spatial::Simulator", "dtheta", in.dtheta.size(), m.nj());
  if (in.h.size()) RNSIM_CHECK_ARGUMENT_SIZE("spatial::Simulator", "h", in.h.size(), m.nw());
  if (!(in.quaternion.norm() > 1e-12) || !in.quaternion.allFinite())
    throw ModelError("initial quaternion must be finite and nonzero");
  Eigen::VectorXd y = Eigen::VectorXd::Zero(s.L.size());
  y.segment<4>(s.L.quat()) = in.quaternion.normalized();
  y.segment(s.L.theta(), m.nj()) = in.theta;
  y.segment<3>(s.L.wb()) = in.w_b;
  if (in.dtheta.size()) y.segment(s.L.thetaDot(), m.nj()) = in.dtheta;
  if (in.h.size()) y.tail(m.nw()) = in.h;
  Data& d = *s.data;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());  // the base frame at the inertial origin at t = 0
  q.segment(3, 4 + m.nj()) = y.segment(s.L.quat(), 4 + m.nj());
  forwardKinematics(m, d, q);
  s.g = centerOfMass(m, d);
  if (s.L.full) {  // the base linear velocity of zero linear momentum
    placeBaseAtCom(m, d, q.tail(4 + m.nj()), s.g);
    y.segment<3>(s.L.vel()) = baseVelocityFromMomentum(m, d, y.segment(s.L.wb(), m.nr())).head<3>();
  }
  return y;
}

void Simulator::rhs(const TorquePhase& phase, const Eigen::VectorXd& y0, double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                    Eigen::Ref<Eigen::VectorXd> ydot) {
  Impl& s = *impl_;
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::Simulator::rhs", "y", y.size(), s.L.size());
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::Simulator::rhs", "ydot", ydot.size(), s.L.size());
  if (s.phase != &phase) {
    s.checkPhase(phase);
    s.phase = &phase;
    s.t0 = 0;
    s.startLaw(phase, y0);
  }
  s.evaluate(t, y, ydot);
}

Sample Simulator::sample(const TorquePhase& phase, double t, const Eigen::Ref<const Eigen::VectorXd>& y) {
  Impl& s = *impl_;
  if (s.phase != &phase) {  // as rhs(): the phase starts at t = 0 from y
    s.checkPhase(phase);
    s.phase = &phase;
    s.t0 = 0;
    s.startLaw(phase, y);
  }
  return s.sample(t, y);
}

SimResult Simulator::run(const InitialState& initial, const std::vector<TorquePhase>& phases,
                         const std::function<void(const Sample&)>& on_sample) {
  Impl& s = *impl_;
  const auto w0 = std::chrono::steady_clock::now();
  for (const TorquePhase& ph : phases) s.checkPhase(ph);
  Eigen::VectorXd y = initialState(initial);
  Integrator integ(
      s.L.size(),
      [&s](double t, const Eigen::Ref<const Eigen::VectorXd>& yy, Eigen::Ref<Eigen::VectorXd> yd) { s.evaluate(t, yy, yd); },
      s.opt.integrator);
  if (phases.empty()) return {};
  s.phase = &phases[0];
  s.t0 = 0;
  s.state(y);  // the angular momentum the kinematic mode keeps: that of the initial state
  s.L0 = centroidalMomentum(s.model, *s.data, y.tail(s.L.nw)).tail<3>();
  s.R_run = quaternionToMatrix<double>(y.segment<4>(s.L.quat()));
  s.startLaw(phases[0], y);
  if (s.kinematic()) s.setKinematicVelocities(0.0, y);
  const Sample first = s.sample(0.0, y);
  SimResult res;
  double t = 0;
  long k = 1;
  sim::runPhases(
      phases.size(), [&](size_t i) -> const std::string& { return phases[i].name; }, t,
      [&](size_t i) { res.phases.push_back(s.runPhase(phases[i], static_cast<int>(i), integ, t, k, y, on_sample, first)); });
  res.stats = integ.stats();
  res.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return res;
}

}  // namespace rnsim::spatial
