// Phase-by-phase simulation (kinematic and dynamic modes) over CVODE.
#include "rnsim/sim/simulator.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "rnsim/algorithm/momentum.hpp"
#include "rnsim/algorithm/terms.hpp"
#include "rnsim/control/servo.hpp"

namespace rnsim {

namespace {
constexpr double kRadToDeg = 180.0 / M_PI;

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}
}  // namespace

struct Simulator::Impl {
  SimOptions opt;
  Model initial_model;  // as given: every run starts from it (a capture changes `model`)
  Model model;
  ModelTpl<DualD> dmodel;
  std::unique_ptr<Data> data;
  std::unique_ptr<DataTpl<DualD>> ddata;
  Eigen::Vector2d com = Eigen::Vector2d::Zero();
  int n = 0;
  int a_body = 1;
  double L0 = 0;
  bool kinematic = true;

  const Phase* phase = nullptr;
  PhaseState law_state;  // what the phase's law recorded at its start
  double t0 = 0;
  PlanarTerms terms;
  PlanarTermsTpl<DualD> dterms;
  LawWorkspace ws;
  LawWorkspaceTpl<DualD> dws;
  VectorXdual dtheta_dual;
  Eigen::VectorXd cmd, dd, accel, tau, r, rd, mwm;
  double mw = 0;
  VectorXdual dcmd;

  explicit Impl(Model m, SimOptions o) : opt(std::move(o)), initial_model(m) { setModel(std::move(m)); }

  void setModel(Model m) {
    model = std::move(m);
    dmodel = model.cast<DualD>();
    data = std::make_unique<Data>(model);
    ddata = std::make_unique<DataTpl<DualD>>(dmodel);
    n = model.nj();
    a_body = model.frameABody();
    terms = PlanarTerms(n);
    dterms = PlanarTermsTpl<DualD>(n);
    ws = LawWorkspace(n);
    dws = LawWorkspaceTpl<DualD>(n);
    dtheta_dual.resize(n);
    cmd = dd = accel = tau = mwm = Eigen::VectorXd::Zero(n);
    dcmd.resize(n);
    r = rd = Eigen::VectorXd::Zero(n + 1);
  }

  int stateSize() const { return kinematic ? n + 2 : 2 * n + 3; }

  // Joint-rate command and (if wanted) its time derivative along the motion with base
  // rate wb and joint rates thd. Leaves the position-level terms in *data.
  // With dual_only, the command comes from the value part of the Dual evaluation (the
  // same arithmetic), and *data is left unprepared.
  void command(double tp, double phi, const Eigen::Ref<const Eigen::VectorXd>& theta, bool derivative,
               double wb, const Eigen::Ref<const Eigen::VectorXd>& thd, bool dual_only = false) {
    const TaskFrame frame = phase->law->taskFrame();
    if (!dual_only) {
      computeFloatingBaseTerms(model, *data, phi, theta, com, frame, terms);
      phase->law->rates(terms, law_state, tp, ws, cmd);
    }
    if (!derivative) return;
    for (int i = 0; i < n; ++i) dtheta_dual(i) = DualD(theta(i), thd(i));
    const Eigen::Matrix<DualD, 2, 1> dcom(DualD(com.x()), DualD(com.y()));
    computeFloatingBaseTerms(dmodel, *ddata, DualD(phi, wb), dtheta_dual, dcom, frame, dterms);
    phase->law->rates(dterms, law_state, DualD(tp, 1.0), dws, dcmd);
    for (int i = 0; i < n; ++i) dd(i) = dcmd(i).d;
    if (dual_only)
      for (int i = 0; i < n; ++i) cmd(i) = dcmd(i).v;
  }

  // Row 1 of eq. (1) (m~w, m~wm, c~w) from the last Dual pass of the command.
  double dualAngularRow(const Eigen::VectorXd& rdot) { return angularRowFromDual(ddata->Ht, rdot, mw, mwm); }

  // y' = f(t, y) (ydot may be null) and, if s is given, the full sample.
  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& y, double* yd, Sample* s) {
    Eigen::Map<Eigen::VectorXd> ydot(yd, yd ? stateSize() : 0);
    const double tp = t - t0;
    const double phi = y(0);
    const auto theta = y.segment(1, n);
    double wb = 0, tau_rw = 0, h = 0, dwb = 0;
    bool sat = false;
    r(0) = phi;
    r.tail(n) = theta;
    if (kinematic) {
      h = y(n + 1);
      command(tp, phi, theta, false, 0, cmd);
      mw = terms.Hw(0, 0);
      wb = (L0 - h - terms.Hwm.dot(cmd)) / mw;
      rd(0) = wb;
      rd.tail(n) = cmd;
      if (phase->wheel || s)  // cmd is known: only the Dual pass for its derivative
        command(tp, phi, theta, true, wb, cmd, /*dual_only=*/true);
      if (s) reducedDynamics(model, *data, r, rd, com);
      if (phase->wheel) {
        const double cw = dualAngularRow(rd);
        const double ff = wheelFeedForward(mwm, cw, dd);
        const WheelCommand<double> c = wheelTorque(mw, ff, phi, wb, phase->wheel_params);
        tau_rw = c.tau;
        sat = c.saturated;
      }
      if (yd) {
        ydot(0) = wb;
        ydot.segment(1, n) = cmd;
        ydot(n + 1) = -tau_rw;
      }
      if (s) {
        computedTorque(data->Ht, data->ct, tau_rw, dd, tau);
        s->dtheta = cmd;
      }
    } else {
      wb = y(n + 1);
      const auto thd = y.segment(n + 2, n);
      h = y(2 * n + 2);
      rd(0) = wb;
      rd.tail(n) = thd;
      if (phase->law) {
        // The servo needs row 1 of eq. (1) only (m~w, m~wm, c~w), and the Dual pass of
        // the command has it; the joint torques (row 2) are for samples.
        command(tp, phi, theta, true, wb, thd, /*dual_only=*/true);
        const double cw = dualAngularRow(rd);
        servoAcceleration(cmd, dd, thd, opt.servo_time_constant, accel);
        if (phase->wheel) {
          const double ff = wheelFeedForward(mwm, cw, accel);
          const WheelCommand<double> c = wheelTorque(mw, ff, phi, wb, phase->wheel_params);
          tau_rw = c.tau;
          sat = c.saturated;
        }
        dwb = (tau_rw - cw - mwm.dot(accel)) / mw;
        if (s) {
          reducedDynamics(model, *data, r, rd, com);
          computedTorque(data->Ht, data->ct, tau_rw, accel, tau);
        }
      } else {
        reducedDynamics(model, *data, r, rd, com);
        if (phase->wheel) {
          const WheelCommand<double> c = wheelTorque(data->Ht(0, 0), data->ct(0), phi, wb, phase->wheel_params);
          tau_rw = c.tau;
          sat = c.saturated;
        }
        tau = phase->torque;
        reducedForwardDynamicsAba(model, *data, r, rd, com, tau_rw, tau);  // O(n); data's H~, c~ stay
        dwb = data->rdd(0);
        accel = data->rdd.tail(n);
      }
      if (yd) {
        ydot(0) = wb;
        ydot.segment(1, n) = thd;
        ydot(n + 1) = dwb;
        ydot.segment(n + 2, n) = accel;
        ydot(2 * n + 2) = -tau_rw;
      }
      if (s) s->dtheta = thd;
    }
    if (!s) return;
    // from the full H~ of reducedDynamics (an independent path from the laws' terms)
    s->L_total = data->Ht.row(0).dot(rd) + h;  // rd = [w_b, dtheta] in both modes here
    const EndEffectorTarget* tg = sampleTarget();
    // the task terms in the target's frame (the command's terms are in the law's frame)
    const TaskFrame frame = phase->law ? phase->law->taskFrame() : tg ? tg->frame : TaskFrame::Inertial;
    computeFloatingBaseTerms(model, *data, phi, theta, com, frame, terms);
    s->t = t;
    s->phi_b = phi;
    s->w_b = wb;
    s->base = data->q.head<2>();
    s->theta = theta;
    s->tau = tau;
    s->ee = data->ee;
    s->ee_A = inertialToA(data->ee, data->origin.col(a_body), phi);
    s->tau_rw = tau_rw;
    s->saturated = sat;
    s->h_w = h;
    s->sigma_min = smallestSingularValue(phase->law ? phase->law->taskJacobian(terms, ws) : farTaskJacobian(terms, ws));
    if (tg) {
      s->ee_error = tg->error(terms).norm();
      s->target = tg->frame == TaskFrame::Inertial ? tg->position
                                                   : aToInertial(tg->position, data->origin.col(a_body), phi);
    } else {
      s->ee_error = std::numeric_limits<double>::quiet_NaN();
      s->target.setConstant(std::numeric_limits<double>::quiet_NaN());
    }
    s->joint_positions.resize(2, n);
    for (int k = 0; k < n; ++k) s->joint_positions.col(k) = data->origin.col(model.dof_body[k]);
  }

  // The end-effector target of the current phase: its law's, else its goal's, else null.
  const EndEffectorTarget* sampleTarget() const {
    const EndEffectorTarget* tg = phase->law ? phase->law->target() : nullptr;
    if (!tg && phase->goal.kind == PhaseGoal::Kind::EndEffector) tg = &phase->goal.target;
    return tg;
  }

  // A run's start: the model as given, the mode, and the checks on theta0, the output
  // period and the phases.
  void prepareRun(const Eigen::VectorXd& theta0, const Phase* phases, size_t count) {
    setModel(initial_model);
    kinematic = opt.mode == SimMode::Kinematic;
    if (theta0.size() != n)
      throw PlanError("initial joint angles: expected " + std::to_string(n) + " values, got " + std::to_string(theta0.size()));
    if (!(opt.output_dt > 0)) throw PlanError("output sample period must be > 0 s");
    for (const Phase* p = phases; p != phases + count; ++p) {
      if (!(p->duration > 0) || !std::isfinite(p->duration))
        throw PlanError("phase '" + p->name + "': duration must be > 0 s, got " + fmt(p->duration));
      if (!p->law && kinematic)
        throw PlanError("phase '" + p->name + "': an open-loop torque phase needs mode 'dynamic'");
      if (!p->law && p->torque.size() != n)
        throw PlanError("phase '" + p->name + "': torque needs " + std::to_string(n) + " values");
    }
  }

  // The state at t = 0: base at the origin with attitude 0, total momentum zero; sets the
  // system CoM and L0.
  Eigen::VectorXd initialState(const Eigen::VectorXd& theta0, const Eigen::VectorXd& dtheta0) {
    {
      Data d(model);
      Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
      q.tail(n) = theta0;
      forwardKinematics(model, d, q);
      com = centerOfMass(model, d);
    }
    L0 = 0;
    Eigen::VectorXd y = Eigen::VectorXd::Zero(stateSize());
    y.segment(1, n) = theta0;
    if (!kinematic) {
      r(0) = 0;
      r.tail(n) = theta0;
      reducedKinematics(model, *data, r, com);
      reducedInertia(model, *data);
      y.segment(n + 2, n) = dtheta0.size() == n ? dtheta0 : Eigen::VectorXd::Zero(n);
      y(n + 1) = -data->Ht.row(0).tail(n).dot(y.segment(n + 2, n)) / data->Ht(0, 0);
    }
    return y;
  }

  // Phase start at time t and state y: payload capture (may change y), law start.
  void beginPhase(const Phase& ph, double t, Eigen::VectorXd& y) {
    phase = &ph;
    if (ph.payload_mass != 0) capture(ph.payload_mass, y);
    t0 = t;
    law_state.resize(0);
    if (ph.law) {
      computeFloatingBaseTerms(model, *data, y(0), y.segment(1, n), com, ph.law->taskFrame(), terms);
      law_state = ph.law->begin(terms);
    }
  }

  // Point mass captured at the end-effector: new model, new CoM, and in dynamic mode the
  // velocity jump that conserves the combined generalized momentum (target at rest).
  void capture(double mass, Eigen::VectorXd& y) {
    const double phi = y(0);
    r(0) = phi;
    r.tail(n) = y.segment(1, n);
    if (kinematic) {
      rd.setZero();
    } else {
      rd(0) = y(n + 1);
      rd.tail(n) = y.segment(n + 2, n);
    }
    reducedDynamics(model, *data, r, rd, com);
    const Eigen::VectorXd q = data->q, qd_minus = data->qd;
    const Eigen::MatrixXd H_minus = data->H;
    const Eigen::Vector2d ee = data->ee;
    const double M = model.totalMass();
    Model captured = addPointMass(model, model.ee_body, model.ee_offset, mass);
    com = (M * com + mass * ee) / (M + mass);
    setModel(std::move(captured));
    if (!kinematic) {
      forwardKinematics(model, *data, q);
      massMatrix(model, *data);
      const Eigen::VectorXd qd_plus = data->H.llt().solve(H_minus * qd_minus);
      y(n + 1) = qd_plus(2);
      y.segment(n + 2, n) = qd_plus.tail(n);
    }
  }
};

Simulator::Simulator(Model model, SimOptions options) : impl_(new Impl(std::move(model), std::move(options))) {}

Eigen::VectorXd Simulator::startPhase(const Eigen::VectorXd& theta0, const Phase& phase) {
  Impl& s = *impl_;
  s.prepareRun(theta0, &phase, 1);
  Eigen::VectorXd y = s.initialState(theta0, Eigen::VectorXd());
  s.beginPhase(phase, 0.0, y);
  return y;
}

void Simulator::rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> ydot) {
  Impl& s = *impl_;
  if (!s.phase) throw PlanError("Simulator::rhs: call startPhase first");
  if (y.size() != s.stateSize() || ydot.size() != s.stateSize())
    throw PlanError("Simulator::rhs: state dimension must be " + std::to_string(s.stateSize()));
  s.evaluate(t, y, ydot.data(), nullptr);
}
Simulator::~Simulator() = default;

SimResult Simulator::run(const Eigen::VectorXd& theta0, const Eigen::VectorXd& dtheta0, const std::vector<Phase>& phases,
                         const std::function<void(const Sample&)>& on_sample) {
  Impl& s = *impl_;
  const auto wall0 = std::chrono::steady_clock::now();
  s.prepareRun(theta0, phases.data(), phases.size());
  const int n = s.n;

  Eigen::VectorXd y = s.initialState(theta0, dtheta0);

  Integrator integ(
      s.stateSize(),
      [&s](double t, const Eigen::Ref<const Eigen::VectorXd>& yy, Eigen::Ref<Eigen::VectorXd> yd) {
        s.evaluate(t, yy, yd.data(), nullptr);
      },
      s.opt.integrator);

  SimResult result;
  double t = 0;
  const double dt = s.opt.output_dt;
  long k = 1;
  Sample smp;
  for (size_t i = 0; i < phases.size(); ++i) {
    const Phase& ph = phases[i];
    s.phase = &ph;
    PhaseReport rep;
    rep.name = ph.name;
    rep.controller = ph.law ? ph.law->kind() : "torque";
    rep.t_start = t;
    const auto pw0 = std::chrono::steady_clock::now();
    const IntegratorStats st0 = integ.stats();
    auto where = [&](double tt) { return "phase '" + ph.name + "' at t = " + fmt(tt) + " s: "; };
    try {
      s.beginPhase(ph, t, y);
      const double t1 = t + ph.duration;
      double phi_start = y(0);
      bool first = true;
      double t_prev = t;
      bool sat_prev = false;
      auto record = [&](double tt) {
        s.evaluate(tt, y, nullptr, &smp);
        smp.phase = static_cast<int>(i);
        const double att = std::abs(smp.phi_b) * kRadToDeg;
        rep.max_attitude_deg = std::max(rep.max_attitude_deg, att);
        rep.max_attitude_change_deg = std::max(rep.max_attitude_change_deg, std::abs(smp.phi_b - phi_start) * kRadToDeg);
        rep.peak_wheel_torque = std::max(rep.peak_wheel_torque, std::abs(smp.tau_rw));
        if (!first && sat_prev && smp.saturated) rep.time_saturated += tt - t_prev;
        const double last = std::abs(std::remainder(smp.theta(n - 1), 2 * M_PI)) * kRadToDeg;
        rep.min_abs_last_joint_deg = first ? last : std::min(rep.min_abs_last_joint_deg, last);
        rep.min_sigma = first ? smp.sigma_min : std::min(rep.min_sigma, smp.sigma_min);
        rep.momentum_drift = std::max(rep.momentum_drift, std::abs(smp.L_total - s.L0));
        sat_prev = smp.saturated;
        t_prev = tt;
        first = false;
        if (on_sample) on_sample(smp);
      };
      record(t);  // the phase's start state (also the previous phase's end state)
      integ.reset(t, y);
      integ.setStopTime(t1);
      bool stopped = false;
      for (; k * dt < t1 - 1e-9 * dt; ++k) {
        const double tk = k * dt;
        t = integ.advance(tk, y);
        record(tk);
        if (s.opt.stop_error > 0 && smp.ee_error < s.opt.stop_error) {
          stopped = true;
          ++k;
          break;
        }
      }
      if (!stopped) {
        integ.advance(t1, y);
        t = t1;
        if (std::abs(k * dt - t1) <= 1e-9 * dt) ++k;  // t1 is on the grid: recorded here
        record(t1);
      }

      // end-of-phase figures
      const IntegratorStats st1 = integ.stats();
      rep.steps = st1.steps - st0.steps;
      rep.rhs_evals = st1.rhs_evals - st0.rhs_evals;
      rep.t_end = t;
      if (ph.goal.kind == PhaseGoal::Kind::Joints) {
        rep.has_goal = true;
        rep.error_unit = "rad";
        rep.final_error = 0;  // over the joints the goal names (NaN entries are free)
        for (int j = 0; j < n; ++j)
          if (!std::isnan(ph.goal.joints(j)))
            rep.final_error = std::max(rep.final_error, std::abs(smp.theta(j) - ph.goal.joints(j)));
        rep.goal_met = rep.final_error <= ph.goal.tolerance;
      } else if (ph.goal.kind == PhaseGoal::Kind::EndEffector || (ph.law && ph.law->target())) {
        rep.has_goal = true;
        rep.error_unit = "m";
        rep.final_error = smp.ee_error;
        rep.goal_met = rep.final_error <= ph.goal.tolerance;
        if (ph.law && ph.law->target() && !rep.goal_met) {
          // the last sample left the terms in the law's frame at the final state
          const Eigen::Matrix2Xd& J = ph.law->taskJacobian(s.terms, s.ws);
          const Eigen::Vector2d dx = ph.law->target()->error(s.terms);
          rep.final_drive = (J.transpose() * dx).norm();
          rep.stalled = isStalled(J, dx, ph.goal.tolerance, s.opt.stall_rel_tol);
        }
      }
      if (rep.max_attitude_deg > ph.max_attitude_deg) {
        rep.constraint_violated = true;
        rep.constraint_message = "max |base attitude| " + fmt(rep.max_attitude_deg) + " deg > " + fmt(ph.max_attitude_deg) + " deg";
      }
      if (rep.peak_wheel_torque > ph.max_wheel_torque + 1e-12) {
        rep.constraint_violated = true;
        if (!rep.constraint_message.empty()) rep.constraint_message += "; ";
        rep.constraint_message += "peak |tau_RW| " + fmt(rep.peak_wheel_torque) + " N m > " + fmt(ph.max_wheel_torque) + " N m";
      }
    } catch (const ControlError& e) {
      throw ControlError(where(t) + e.what());
    } catch (const IntegrationError& e) {
      throw IntegrationError(where(t) + e.what());
    } catch (const ModelError& e) {
      throw ModelError(where(t) + e.what());
    }
    rep.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - pw0).count();
    result.phases.push_back(rep);
  }
  result.stats = integ.stats();
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

}  // namespace rnsim
