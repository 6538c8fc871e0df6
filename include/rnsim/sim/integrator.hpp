/// @file
/// CVODE (SUNDIALS 6) integration of y' = f(t, y), double only. SUNDIALS headers stay in
/// src/; this interface hides them behind a pimpl.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>

namespace rnsim {

/// Linear multistep family.
enum class Method {
  Adams,  ///< Adams-Moulton (non-stiff; default), fixed-point iteration unless told otherwise
  Bdf     ///< BDF (stiff), Newton iteration unless told otherwise
};

/// How CVODE solves each step's implicit corrector equation.
enum class NonlinearSolver {
  MethodDefault,  ///< fixed point for Adams, Newton for BDF
  Newton,         ///< Newton with a dense direct linear solver; the Jacobian by difference
                  ///< quotients (CVODE's algorithm, done allocation-free in rnsim). Lets Adams
                  ///< take steps past the stability limit of fixed-point iteration on a
                  ///< mildly stiff system (the dynamic mode's servo poles at -1/T_s)
  FixedPoint      ///< functional iteration: no Jacobian, step size bounded by the stiffness
};

/// Whose numerical kernels CVODE runs on: its vector operations (the same serial data
/// layout either way) and the dense LU of Newton iteration.
enum class Kernels {
  Rnsim,    ///< rnsim's, compiled with the project's flags (default): the same operations in
            ///< the same order, so bit-identical results, without the overhead of Debian's
            ///< unoptimised libsundials (BENCHMARKS.md)
  Sundials  ///< SUNDIALS' serial vector and SUNLinSol_Dense as installed: the reference for
            ///< tests and benchmarks
};

/// CVODE settings.
struct IntegratorOptions {
  Method method = Method::Adams;
  double rtol = 1e-8;          ///< relative tolerance, > 0
  double atol = 1e-10;         ///< absolute tolerance (all components), > 0
  double max_step = 0;         ///< largest step [s]; 0 = no limit
  double init_step = 0;        ///< first step [s]; 0 = CVODE's estimate
  long max_num_steps = 500000; ///< steps allowed between two outputs before CV_TOO_MUCH_WORK
  NonlinearSolver nonlinear_solver = NonlinearSolver::MethodDefault;  ///< corrector iteration
  Kernels kernels = Kernels::Rnsim;  ///< vector operations and dense LU (results do not depend on it)
};

/// Cumulative CVODE counters (summed over every reset()).
struct IntegratorStats {
  long steps = 0;                ///< internal steps taken
  long rhs_evals = 0;            ///< right-hand-side evaluations (incl. for Jacobians)
  long error_test_failures = 0;  ///< local error test failures
  long nonlinear_failures = 0;   ///< nonlinear solver convergence failures
  long jacobian_evals = 0;       ///< dense Jacobian evaluations (Newton iteration only)
  double last_step = 0;          ///< size of the last internal step [s]
};

/// RAII wrapper of one CVODE integrator: context, vector, solvers and memory are freed
/// in reverse order of creation, the context last. Every CVODE return flag is checked;
/// failures become IntegrationError with the flag name, the time and CVODE's message.
/// An exception thrown by the right-hand side is caught in the C callback (never
/// crosses into C), the step fails, and the exception is rethrown from advance().
class Integrator {
 public:
  /// y' = f(t, y) written into ydot (both of dim n). Called inside CVODE.
  using Rhs = std::function<void(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                                 Eigen::Ref<Eigen::VectorXd> ydot)>;

  /// Creates the integrator for a system of dimension @p n. Throws IntegrationError on
  /// invalid options.
  Integrator(int n, Rhs rhs, const IntegratorOptions& options = {});
  ~Integrator();
  Integrator(Integrator&&) noexcept;
  Integrator& operator=(Integrator&&) noexcept;
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  /// (Re)starts at time @p t0 from @p y0 (CVodeInit the first time, CVodeReInit after):
  /// used at phase switches and after a discontinuity in the state (capture).
  void reset(double t0, const Eigen::Ref<const Eigen::VectorXd>& y0);
  /// CVODE will not step past @p t_stop (CVodeSetStopTime); set it to the phase end.
  void setStopTime(double t_stop);
  /// Integrates to @p t_out (or the stop time if it comes first) and writes y there.
  /// Returns the time reached.
  double advance(double t_out, Eigen::Ref<Eigen::VectorXd> y);
  /// Counters so far.
  IntegratorStats stats() const;
  /// Dimension n.
  int size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// "adams" or "bdf".
inline const char* methodName(Method m) { return m == Method::Adams ? "adams" : "bdf"; }

/// Whether @p o integrates with Newton iteration (its own choice, else the method's default).
inline bool usesNewton(const IntegratorOptions& o) {
  return o.nonlinear_solver == NonlinearSolver::MethodDefault ? o.method == Method::Bdf
                                                              : o.nonlinear_solver == NonlinearSolver::Newton;
}

/// "newton" or "fixed_point": the nonlinear solver @p o actually uses.
inline const char* nonlinearSolverName(const IntegratorOptions& o) { return usesNewton(o) ? "newton" : "fixed_point"; }

/// The method as reports print it: "adams", "bdf", or with a solver that is not the
/// method's default, "adams+newton" / "bdf+fixed_point".
inline std::string integratorName(const IntegratorOptions& o) {
  const bool default_solver = usesNewton(o) == (o.method == Method::Bdf);
  return std::string(methodName(o.method)) + (default_solver ? "" : std::string("+") + nonlinearSolverName(o));
}

}  // namespace rnsim
