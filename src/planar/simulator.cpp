// The phase runner: a run's start checks and initial state, phase starts (payload
// capture, law state), the CVODE loop with samples on the output grid, and the
// per-phase reports (src/planar/metrics.cpp). The equations are in src/planar/equations.cpp.
#include "rnsim/sim/simulator.hpp"

#include <chrono>
#include <cmath>

#include "planar/equations.hpp"
#include "sim/output_grid.hpp"
#include "planar/metrics.hpp"
#include "sim/phase_checks.hpp"
#include "rnsim/planar/momentum.hpp"
#include "rnsim/planar/reduced.hpp"
#include "rnsim/io/format.hpp"

namespace rnsim {

struct Simulator::Impl {
  SimOptions opt;
  Model initial_model;  // as given: every run starts from it (a capture changes the model)
  sim::PhaseEquations eq;

  Impl(Model m, SimOptions o) : opt(std::move(o)), initial_model(std::move(m)), eq(opt) { eq.setModel(initial_model); }

  int n() const { return eq.layout.n; }

  // A run's start: the model as given, the mode, and the checks on theta0, the output
  // period and the phases.
  void prepareRun(const Eigen::VectorXd& theta0, const Phase* phases, size_t count) {
    eq.setModel(initial_model);
    eq.layout.kinematic = opt.mode == SimMode::Kinematic;
    const int nj = n();
    if (theta0.size() != nj)
      throw PlanError("initial joint angles: expected " + std::to_string(nj) + " values, got " +
                      std::to_string(theta0.size()));
    if (!(opt.output_dt > 0)) throw PlanError("output sample period must be > 0 s");
    for (const Phase* p = phases; p != phases + count; ++p) {
      if (!(p->duration > 0) || !std::isfinite(p->duration))
        throw PlanError("phase '" + p->name + "': duration must be > 0 s, got " + formatNumber(p->duration, 6));
      if (!p->law && eq.layout.kinematic)
        throw PlanError("phase '" + p->name + "': an open-loop torque phase needs mode 'dynamic'");
      if (!p->law && p->torque.size() != nj)
        throw PlanError("phase '" + p->name + "': torque needs " + std::to_string(nj) + " values");
    }
  }

  // The state at t = 0: base at the origin with attitude 0, total momentum zero; sets the
  // system CoM and L0.
  Eigen::VectorXd initialState(const Eigen::VectorXd& theta0, const Eigen::VectorXd& dtheta0) {
    const Model& model = eq.model();
    const int nj = n();
    Data d(model);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
    q.tail(nj) = theta0;
    forwardKinematics(model, d, q);
    eq.com = centerOfMass(model, d);
    eq.L0 = 0;
    Eigen::VectorXd y = Eigen::VectorXd::Zero(eq.layout.size());
    y.segment(1, nj) = theta0;
    if (!eq.layout.kinematic) {
      Eigen::VectorXd r(nj + 1);
      r << 0.0, theta0;
      reducedKinematics(model, d, r, eq.com);
      reducedInertia(model, d);
      const int jr = eq.layout.jointRates();
      y.segment(jr, nj) = dtheta0.size() == nj ? dtheta0 : Eigen::VectorXd::Zero(nj);
      y(eq.layout.baseRate()) = -d.Ht.row(0).tail(nj).dot(y.segment(jr, nj)) / d.Ht(0, 0);
    }
    return y;
  }

  // Phase start at time t and state y: payload capture (may change y), law start.
  void beginPhase(const Phase& ph, double t, Eigen::VectorXd& y) {
    if (ph.payload_mass != 0) capture(ph.payload_mass, y);
    eq.begin(ph, t, y);
  }

  // Point mass captured at the end-effector: new model, new CoM, and in dynamic mode the
  // velocity jump that conserves the combined generalized momentum (target at rest).
  void capture(double mass, Eigen::VectorXd& y) {
    const int nj = n();
    const sim::StateLayout& L = eq.layout;
    Eigen::VectorXd r(nj + 1), rd = Eigen::VectorXd::Zero(nj + 1);
    r << y(0), y.segment(1, nj);
    if (!L.kinematic) rd << y(L.baseRate()), y.segment(L.jointRates(), nj);
    Data& d = eq.data();
    reducedDynamics(eq.model(), d, r, rd, eq.com);
    const Eigen::VectorXd q = d.q, qd_minus = d.qd;
    const Eigen::MatrixXd H_minus = d.H;
    const Eigen::Vector2d ee = d.ee;
    const double M = eq.model().totalMass();
    Model captured = addPointMass(eq.model(), eq.model().endEffector().body, eq.model().endEffector().offset, mass);
    eq.com = (M * eq.com + mass * ee) / (M + mass);
    eq.setModel(std::move(captured));
    if (!L.kinematic) {
      Data& d2 = eq.data();
      forwardKinematics(eq.model(), d2, q);
      massMatrix(eq.model(), d2);
      const Eigen::VectorXd qd_plus = d2.H.llt().solve(H_minus * qd_minus);
      y(L.baseRate()) = qd_plus(2);
      y.segment(L.jointRates(), nj) = qd_plus.tail(nj);
    }
  }

  PhaseReport runPhase(const Phase& ph, int index, Integrator& integ, double& t, long& k, Eigen::VectorXd& y,
                       const std::function<void(const Sample&)>& on_sample);
};

// One phase: samples on the global output grid k * output_dt, the phase end, the report.
PhaseReport Simulator::Impl::runPhase(const Phase& ph, int index, Integrator& integ, double& t, long& k,
                                      Eigen::VectorXd& y, const std::function<void(const Sample&)>& on_sample) {
  const auto pw0 = std::chrono::steady_clock::now();
  const IntegratorStats st0 = integ.stats();
  beginPhase(ph, t, y);
  sim::PhaseMetrics metrics(ph, eq.model(), t, y(0), eq.L0);
  Sample smp;
  auto record = [&](double tt) {
    eq.evaluate(tt, y, nullptr, &smp);
    smp.phase = index;
    metrics.record(smp);
    if (on_sample) on_sample(smp);
  };
  sim::PhaseStop stop(opt.stop_error, ph.law && ph.law->target(), opt.stall_stop_window, opt.stall_stop_after,
                      ph.duration, ph.goal.tolerance, opt.stall_rel_tol, opt.output_dt);
  const double t_phase = t;
  sim::integrateOnGrid(integ, t, t + ph.duration, k, opt.output_dt, y, record,
                       [&] { return stop.update(smp.t - t_phase, smp.ee_error, smp.drive_ratio); });
  PhaseReport rep = metrics.finish(smp, eq.terms(), eq.workspace(), opt.stall_rel_tol, opt.momentum_drift_tolerance);
  rep.stopped_stalled = stop.stopped_stalled;
  const IntegratorStats st1 = integ.stats();
  rep.steps = st1.steps - st0.steps;
  rep.rhs_evals = st1.rhs_evals - st0.rhs_evals;
  rep.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - pw0).count();
  return rep;
}

Simulator::Simulator(Model model, SimOptions options) : impl_(new Impl(std::move(model), std::move(options))) {}
Simulator::~Simulator() = default;

Eigen::VectorXd Simulator::startPhase(const Eigen::VectorXd& theta0, const Phase& phase) {
  Impl& s = *impl_;
  s.prepareRun(theta0, &phase, 1);
  Eigen::VectorXd y = s.initialState(theta0, Eigen::VectorXd());
  s.beginPhase(phase, 0.0, y);
  started_ = true;
  return y;
}

void Simulator::rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> ydot) {
  Impl& s = *impl_;
  if (!started_) throw PlanError("Simulator::rhs: call startPhase first");
  RNSIM_CHECK_ARGUMENT_SIZE("Simulator::rhs", "y", y.size(), s.eq.layout.size());
  RNSIM_CHECK_ARGUMENT_SIZE("Simulator::rhs", "ydot", ydot.size(), s.eq.layout.size());
  s.eq.evaluate(t, y, ydot.data(), nullptr);
}

SimResult Simulator::run(const Eigen::VectorXd& theta0, const Eigen::VectorXd& dtheta0,
                         const std::vector<Phase>& phases, const std::function<void(const Sample&)>& on_sample) {
  Impl& s = *impl_;
  const auto wall0 = std::chrono::steady_clock::now();
  s.prepareRun(theta0, phases.data(), phases.size());
  Eigen::VectorXd y = s.initialState(theta0, dtheta0);
  Integrator integ(
      s.eq.layout.size(),
      [&s](double t, const Eigen::Ref<const Eigen::VectorXd>& yy, Eigen::Ref<Eigen::VectorXd> yd) {
        s.eq.evaluate(t, yy, yd.data(), nullptr);
      },
      s.opt.integrator);
  SimResult result;
  double t = 0;
  long k = 1;
  sim::runPhases(
      phases.size(), [&](size_t i) -> const std::string& { return phases[i].name; }, t,
      [&](size_t i) { result.phases.push_back(s.runPhase(phases[i], static_cast<int>(i), integ, t, k, y, on_sample)); });
  started_ = false;
  result.stats = integ.stats();
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

}  // namespace rnsim
