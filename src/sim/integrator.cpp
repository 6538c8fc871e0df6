// CVODE integrator. Only this file includes SUNDIALS headers.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <sstream>

#include "rnsim/errors.hpp"
#include "rnsim/sim/integrator.hpp"
#include "sim/dense_lu.hpp"
#include "sim/small_vector.hpp"

namespace rnsim {

namespace {

std::string flagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string s = name ? name : "UNKNOWN";
  std::free(name);
  return s;
}

// A CVodeGet* query: its flag checked (CVODE's getters fail only on a null or
// uninitialised memory block, which would be a bug here, so say which call failed).
void checkGet(int flag, const char* what) {
  if (flag != CV_SUCCESS) throw IntegrationError(std::string("CVODE ") + what + " failed with " + flagName(flag));
}

}  // namespace

struct Integrator::Impl {
  int n = 0;
  Rhs rhs;
  IntegratorOptions opt;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  SUNNonlinearSolver NLS = nullptr;
  void* mem = nullptr;
  bool initialized = false;
  IntegratorStats done;            // counters of finished segments
  std::exception_ptr rhs_error;    // exception caught in the callback
  std::string last_message;        // CVODE's last error text

  ~Impl() {
    if (mem) CVodeFree(&mem);
    if (NLS) SUNNonlinSolFree(NLS);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }

  [[noreturn]] void fail(const char* call, int flag, double t) {
    std::ostringstream os;
    os.precision(10);
    os << "CVODE " << call << " failed with " << flagName(flag) << " at t = " << t << " s";
    if (!last_message.empty()) os << ": " << last_message;
    throw IntegrationError(os.str());
  }
  void check(const char* call, int flag, double t = 0) {
    if (flag < 0) fail(call, flag, t);
  }

  static int f(realtype t, N_Vector yv, N_Vector ydv, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      Eigen::Map<const Eigen::VectorXd> ym(N_VGetArrayPointer(yv), self->n);
      Eigen::Map<Eigen::VectorXd> ydm(N_VGetArrayPointer(ydv), self->n);
      self->rhs(t, ym, ydm);
      if (!ydm.allFinite()) return 1;  // recoverable: CVODE retries with a smaller step
      return 0;
    } catch (...) {
      self->rhs_error = std::current_exception();
      return -1;
    }
  }

  long dq_rhs_evals = 0;  // rhs evaluations for the Jacobian (since the last CVodeInit)

  // Dense difference-quotient Jacobian for Newton iteration: the algorithm of CVODE's own
  // cvLsDenseDQJac (column j perturbed by max(sqrt(eps) |y_j|, minInc / ewt_j), minInc =
  // 1000 |h| eps N ||f||_wrms), written straight into the matrix columns. CVODE's version
  // allocates a vector wrapper on every call; this one allocates nothing.
  static int jac(realtype t, N_Vector yv, N_Vector fy, SUNMatrix J, void* user, N_Vector ewt, N_Vector ftemp,
                 N_Vector) {
    auto* self = static_cast<Impl*>(user);
    const int n = self->n;
    if (CVodeGetErrWeights(self->mem, ewt) != CV_SUCCESS) return -1;
    realtype h = 0;
    if (CVodeGetCurrentStep(self->mem, &h) != CV_SUCCESS) return -1;
    const double* w = N_VGetArrayPointer(ewt);
    const double* f0 = N_VGetArrayPointer(fy);
    const double* f1 = N_VGetArrayPointer(ftemp);
    double* y = N_VGetArrayPointer(yv);
    const double fnorm = N_VWrmsNorm(fy, ewt);
    const double srur = std::sqrt(DBL_EPSILON);
    const double min_inc = fnorm != 0 ? 1000.0 * std::abs(h) * DBL_EPSILON * n * fnorm : 1.0;
    for (int j = 0; j < n; ++j) {
      const double saved = y[j];
      const double inc = std::max(srur * std::abs(saved), min_inc / w[j]);
      y[j] += inc;
      const int r = f(t, yv, ftemp, user);
      ++self->dq_rhs_evals;
      y[j] = saved;
      if (r != 0) return r;
      double* col = SUNDenseMatrix_Column(J, j);
      const double inv = 1.0 / inc;
      for (int i = 0; i < n; ++i) col[i] = inv * (f1[i] - f0[i]);  // as N_VLinearSum(inv, f1, -inv, f0)
    }
    return 0;
  }

  static void errHandler(int, const char* module, const char* function, char* msg, void* user) {
    auto* self = static_cast<Impl*>(user);
    std::string m = std::string(module ? module : "CVODE") + "::" + (function ? function : "") + ": " + (msg ? msg : "");
    for (char& c : m)
      if (c == '\n') c = ' ';
    self->last_message = m;
  }

  void accumulate() {
    if (!initialized) return;
    const IntegratorStats s = current();
    done.steps += s.steps;
    done.rhs_evals += s.rhs_evals;
    done.error_test_failures += s.error_test_failures;
    done.nonlinear_failures += s.nonlinear_failures;
    done.jacobian_evals += s.jacobian_evals;
  }

  IntegratorStats current() const {
    IntegratorStats s;
    if (!initialized) return s;
    long v = 0;
    checkGet(CVodeGetNumSteps(mem, &v), "CVodeGetNumSteps");
    s.steps = v;
    checkGet(CVodeGetNumRhsEvals(mem, &v), "CVodeGetNumRhsEvals");
    s.rhs_evals = v;
    if (usesNewton(opt)) {
      s.rhs_evals += dq_rhs_evals;
      checkGet(CVodeGetNumJacEvals(mem, &v), "CVodeGetNumJacEvals");
      s.jacobian_evals = v;
    }
    checkGet(CVodeGetNumErrTestFails(mem, &v), "CVodeGetNumErrTestFails");
    s.error_test_failures = v;
    checkGet(CVodeGetNumNonlinSolvConvFails(mem, &v), "CVodeGetNumNonlinSolvConvFails");
    s.nonlinear_failures = v;
    realtype h = 0;
    checkGet(CVodeGetLastStep(mem, &h), "CVodeGetLastStep");
    s.last_step = h;
    return s;
  }
};

Integrator::Integrator(int n, Rhs rhs, const IntegratorOptions& options) : impl_(new Impl) {
  Impl& d = *impl_;
  if (n <= 0) throw IntegrationError("integrator: state dimension must be positive, got " + std::to_string(n));
  if (!(options.rtol > 0) || !std::isfinite(options.rtol))
    throw IntegrationError("integrator: rtol must be > 0, got " + std::to_string(options.rtol));
  if (!(options.atol > 0) || !std::isfinite(options.atol))
    throw IntegrationError("integrator: atol must be > 0, got " + std::to_string(options.atol));
  if (!(options.max_step >= 0) || !std::isfinite(options.max_step))
    throw IntegrationError("integrator: max_step must be >= 0 (0 = no limit), got " + std::to_string(options.max_step));
  d.n = n;
  d.rhs = std::move(rhs);
  d.opt = options;
  if (SUNContext_Create(nullptr, &d.ctx) != 0) throw IntegrationError("SUNContext_Create failed");
  d.y = N_VNew_Serial(n, d.ctx);
  if (!d.y) throw IntegrationError("N_VNew_Serial failed");
  N_VConst(0.0, d.y);
  // fused vector operations: CVODE's predictor/corrector combine many vectors per step;
  // for small states the call overhead of one N_VLinearSum per pair dominates
  if (N_VEnableFusedOps_Serial(d.y, SUNTRUE) != 0) throw IntegrationError("N_VEnableFusedOps_Serial failed");
  // rnsim's operations (sim/small_vector.hpp) replace the serial module's, bit-identical;
  // CVODE clones this vector, so every vector it allocates carries them
  if (options.kernels == Kernels::Rnsim) detail::useSmallVectorOps(d.y);
  d.mem = CVodeCreate(options.method == Method::Adams ? CV_ADAMS : CV_BDF, d.ctx);
  if (!d.mem) throw IntegrationError("CVodeCreate failed");
}

Integrator::~Integrator() = default;
Integrator::Integrator(Integrator&&) noexcept = default;
Integrator& Integrator::operator=(Integrator&&) noexcept = default;

int Integrator::size() const { return impl_->n; }

void Integrator::reset(double t0, const Eigen::Ref<const Eigen::VectorXd>& y0) {
  Impl& d = *impl_;
  if (y0.size() != d.n) throw IntegrationError("integrator: initial state has the wrong size");
  if (!y0.allFinite()) throw IntegrationError("integrator: initial state is not finite at t = " + std::to_string(t0) + " s");
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(d.y), d.n) = y0;
  d.rhs_error = nullptr;
  d.last_message.clear();
  if (!d.initialized) {
    d.check("CVodeInit", CVodeInit(d.mem, &Impl::f, t0, d.y), t0);
    d.check("CVodeSetErrHandlerFn", CVodeSetErrHandlerFn(d.mem, &Impl::errHandler, &d), t0);
    d.check("CVodeSetUserData", CVodeSetUserData(d.mem, &d), t0);
    d.check("CVodeSStolerances", CVodeSStolerances(d.mem, d.opt.rtol, d.opt.atol), t0);
    d.check("CVodeSetMaxNumSteps", CVodeSetMaxNumSteps(d.mem, d.opt.max_num_steps), t0);
    if (d.opt.max_step > 0) d.check("CVodeSetMaxStep", CVodeSetMaxStep(d.mem, d.opt.max_step), t0);
    if (usesNewton(d.opt)) {  // CVodeCreate attached CVODE's Newton solver; it needs the linear solver
      d.A = SUNDenseMatrix(d.n, d.n, d.ctx);
      if (!d.A) throw IntegrationError("SUNDenseMatrix failed");
      const bool own = d.opt.kernels == Kernels::Rnsim;  // rnsim's LU (sim/dense_lu.hpp), bit-identical
      if (own) detail::useDenseMatrixOps(d.A);
      d.LS = own ? detail::newDenseLuSolver(d.n, d.ctx) : SUNLinSol_Dense(d.y, d.A, d.ctx);
      if (!d.LS) throw IntegrationError(own ? "rnsim's dense LU solver: allocation failed" : "SUNLinSol_Dense failed");
      d.check("CVodeSetLinearSolver", CVodeSetLinearSolver(d.mem, d.LS, d.A), t0);
      d.check("CVodeSetJacFn", CVodeSetJacFn(d.mem, &Impl::jac), t0);
    } else {
      d.NLS = SUNNonlinSol_FixedPoint(d.y, 0, d.ctx);
      if (!d.NLS) throw IntegrationError("SUNNonlinSol_FixedPoint failed");
      d.check("CVodeSetNonlinearSolver", CVodeSetNonlinearSolver(d.mem, d.NLS), t0);
    }
    d.initialized = true;
  } else {
    d.accumulate();
    d.dq_rhs_evals = 0;  // CVodeReInit restarts CVODE's counters too
    d.check("CVodeReInit", CVodeReInit(d.mem, t0, d.y), t0);
  }
  if (d.opt.init_step > 0) d.check("CVodeSetInitStep", CVodeSetInitStep(d.mem, d.opt.init_step), t0);
}

void Integrator::setStopTime(double t_stop) {
  Impl& d = *impl_;
  if (!d.initialized) throw IntegrationError("integrator: setStopTime before reset");
  d.check("CVodeSetStopTime", CVodeSetStopTime(d.mem, t_stop), t_stop);
}

double Integrator::advance(double t_out, Eigen::Ref<Eigen::VectorXd> y) {
  Impl& d = *impl_;
  if (!d.initialized) throw IntegrationError("integrator: advance before reset");
  realtype t = 0;
  const int flag = CVode(d.mem, t_out, d.y, &t, CV_NORMAL);
  if (d.rhs_error) {
    std::exception_ptr e = d.rhs_error;
    d.rhs_error = nullptr;
    std::rethrow_exception(e);
  }
  if (flag < 0) {
    realtype tc = t;
    if (CVodeGetCurrentTime(d.mem, &tc) != CV_SUCCESS) tc = t;  // keep CVode's own failure as the message
    d.fail("CVode", flag, tc);
  }
  y = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(d.y), d.n);
  return t;
}

IntegratorStats Integrator::stats() const {
  IntegratorStats s = impl_->current();
  const IntegratorStats& d = impl_->done;
  s.steps += d.steps;
  s.rhs_evals += d.rhs_evals;
  s.error_test_failures += d.error_test_failures;
  s.nonlinear_failures += d.nonlinear_failures;
  s.jacobian_evals += d.jacobian_evals;
  return s;
}

}  // namespace rnsim
