// The fixed-size articulated-body and floating-base-terms kernels (serial_chain.hpp)
// against the general ones, for
// every chain length with a kernel, for double, float and the Dual scalar, on random
// states: every documented result within 1e-14 of the general one, relative to the
// result's largest entry (double; the kernels differ by the inline sine and cosine and the
// base's adjugate solve, both a few ulp); detail::sinCos against libm on 10^6 angles; and
// the dispatch: which models get a kernel.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <limits>
#include <optional>
#include <type_traits>

#include "fixtures.hpp"
#include "rnsim/math/sincos.hpp"
#include "rnsim/math/dual.hpp"

using namespace rnsim;
using rnsim_test::randomVector;

namespace {

// A serial revolute chain with unequal links, offset CoMs, a -z joint and a rotated joint
// frame, so every term of the kernels is exercised (planarChain's links are all alike).
// @p ee_link: the link carrying the end-effector (default the last).
Model unevenChain(int n, int ee_link = 0) {
  ModelBuilder b("uneven", "base", 250.0, Eigen::Vector2d(0.07, -0.03), 30.0);
  std::string parent = "base";
  for (int i = 1; i <= n; ++i) {
    BodySpec s;
    s.name = "l" + std::to_string(i);
    s.parent = parent;
    s.joint_name = "j" + std::to_string(i);
    s.joint = JointType::Revolute;
    s.joint_xy = Eigen::Vector2d(i == 1 ? 0.3 : 0.6 + 0.1 * i, i == 1 ? 0.45 : 0.02 * i);
    s.joint_angle = i == 2 ? 0.4 : 0.0;
    s.axis_sign = i == 3 ? -1.0 : 1.0;
    s.mass = 3.0 + 2.0 * i;
    s.com = Eigen::Vector2d(0.2 + 0.05 * i, -0.01 * i);
    s.izz = 0.1 * i;
    b.addBody(s);
    parent = s.name;
  }
  b.setEndEffector(ee_link > 0 ? "l" + std::to_string(ee_link) : parent, Eigen::Vector2d(0.35, 0.05), "tip");
  return b.build();
}

double value(double a) { return a; }
double value(float a) { return a; }
double value(const Dual<double>& a) { return a.v; }
double derivative(double) { return 0; }
double derivative(float) { return 0; }
double derivative(const Dual<double>& a) { return a.d; }

// Largest |a - b| over the entries (values and, for Dual, derivatives), relative to the
// largest |b| (at least 1).
template <typename DA, typename DB>
double deviation(const Eigen::MatrixBase<DA>& a, const Eigen::MatrixBase<DB>& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return std::numeric_limits<double>::infinity();
  double dv = 0, dd = 0, sv = 1, sd = 1;
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      dv = std::max(dv, std::abs(value(a(i, j)) - value(b(i, j))));
      dd = std::max(dd, std::abs(derivative(a(i, j)) - derivative(b(i, j))));
      sv = std::max(sv, std::abs(value(b(i, j))));
      sd = std::max(sd, std::abs(derivative(b(i, j))));
    }
  if (!(dv == dv) || !(dd == dd)) return std::numeric_limits<double>::infinity();
  return std::max(dv / sv, dd / sd);
}

// forwardKinematics' fields of @p a within @p tol of @p b's (deviation).
template <typename Scalar>
void expectKinematicsAgree(const DataTpl<Scalar>& a, const DataTpl<Scalar>& b, double tol, const std::string& what) {
  const auto near = [&](double dev) { return dev <= tol; };
  EXPECT_PRED1(near, deviation(a.angle, b.angle)) << what << " angle";
  EXPECT_PRED1(near, deviation(a.cs, b.cs)) << what << " cs";
  EXPECT_PRED1(near, deviation(a.origin, b.origin)) << what << " origin";
  EXPECT_PRED1(near, deviation(a.com, b.com)) << what << " com";
  EXPECT_PRED1(near, deviation(a.dof_origin, b.dof_origin)) << what << " dof_origin";
  EXPECT_PRED1(near, deviation(a.dof_axis, b.dof_axis)) << what << " dof_axis";
  EXPECT_PRED1(near, deviation(a.ee, b.ee)) << what << " ee";
}

// A random vector; for Dual also a random derivative (a direction through the state).
template <typename Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, 1> randomState(std::mt19937& rng, int n, double lo, double hi) {
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> v = randomVector(rng, n, lo, hi).template cast<Scalar>();
  if constexpr (std::is_same<Scalar, Dual<double>>::value)
    for (int i = 0; i < n; ++i) v(i).d = randomVector(rng, 1, -1, 1)(0);
  return v;
}

// Largest error of each algorithm against a long double evaluation (of the general one).
struct Accuracy {
  double fixed = 0, general = 0;
};

// Runs both full and reduced ABA with the fixed kernel (model) and the general one (a copy
// without serial_revolute_n) and compares every documented result within @p tol of the
// general one's, except, with @p acc (double only), the accelerations: those are compared
// with a long double evaluation instead, each within 5e-13 (relative to the largest), the
// worst errors in @p acc. (The general algorithm's own error on these states reaches
// 1.7e-13, so the two double results differ by ~1e-13 at times: comparing them with each
// other would test round-off, not the kernel; a wrong term errs by 1e-3 and more.)
template <typename Scalar>
void expectKernelsAgree(const ModelTpl<Scalar>& fixed, std::mt19937& rng, int trials, double tol,
                        Accuracy* acc = nullptr) {
  using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using VectorL = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
  const auto near = [&](double dev) { return dev <= tol; };
  ModelTpl<Scalar> general = fixed;
  general.serial_revolute_n = 0;
  DataTpl<Scalar> df(fixed), dg(general);
  constexpr bool kDouble = std::is_same<Scalar, double>::value;  // the reference needs value casts
  ModelTpl<long double> precise;
  if constexpr (kDouble) precise = fixed.template cast<long double>();
  precise.serial_revolute_n = 0;
  std::optional<DataTpl<long double>> dl;
  if (acc) dl.emplace(precise);
  // a, b: fixed, general; ref: their long double counterpart
  const auto compare = [&](const VectorX& a, const VectorX& b, const VectorL& ref, const char* what, int t) {
    if (!acc) {
      EXPECT_PRED1(near, deviation(a, b)) << what << ", n = " << fixed.nj() << ", trial " << t;
      return;
    }
    double ef = 0, eg = 0;
    if constexpr (kDouble) {
      ef = deviation(a, ref.template cast<Scalar>());
      eg = deviation(b, ref.template cast<Scalar>());
    }
    EXPECT_LE(ef, 5e-13) << what << ", n = " << fixed.nj() << ", trial " << t;
    acc->fixed = std::max(acc->fixed, ef);
    acc->general = std::max(acc->general, eg);
  };
  const int n = fixed.nj();
  for (int t = 0; t < trials; ++t) {
    const VectorX q = randomState<Scalar>(rng, n + 3, -3, 3);
    const VectorX qd = randomState<Scalar>(rng, n + 3, -1, 1);
    const VectorX tau = randomState<Scalar>(rng, n, -5, 5);
    const Scalar trw = randomState<Scalar>(rng, 1, -1, 1)(0);
    const VectorX a = forwardDynamicsAba(fixed, df, q, qd, trw, tau);
    const VectorX b = forwardDynamicsAba(general, dg, q, qd, trw, tau);
    VectorL ref;
    if constexpr (kDouble)
      if (acc) ref = forwardDynamicsAba(precise, *dl, q.template cast<long double>().eval(),
                                        qd.template cast<long double>().eval(), static_cast<long double>(trw),
                                        tau.template cast<long double>().eval());
    compare(a, b, ref, "full", t);
    expectKinematicsAgree(df, dg, tol, "full");

    const VectorX r = q.tail(n + 1), rd = qd.tail(n + 1);
    const Eigen::Matrix<Scalar, 2, 1> com = q.head(2);
    const VectorX ra = reducedForwardDynamicsAba(fixed, df, r, rd, com, trw, tau);
    const VectorX rb = reducedForwardDynamicsAba(general, dg, r, rd, com, trw, tau);
    if constexpr (kDouble)
      if (acc) ref = reducedForwardDynamicsAba(precise, *dl, r.template cast<long double>().eval(),
                                               rd.template cast<long double>().eval(),
                                               com.template cast<long double>().eval(),
                                               static_cast<long double>(trw), tau.template cast<long double>().eval());
    compare(ra, rb, ref, "reduced", t);
    compare(df.qdd, dg.qdd, acc ? dl->qdd : VectorL(), "reduced qdd", t);
    EXPECT_PRED1(near, deviation(df.q, dg.q)) << "reduced q";
    EXPECT_PRED1(near, deviation(df.qd, dg.qd)) << "reduced qd";
    expectKinematicsAgree(df, dg, tol, "reduced");
  }
}

// The fixed-size kernel detail::serialChainFloatingBaseTerms (model) and
// computeFloatingBaseTerms on the general passes (a copy without serial_revolute_n), in
// both task frames, on random states and CoMs: every term,
// and what the kernel documents leaving in data (forwardKinematics' fields, q, and the row
// and column 0 of H~), within @p tol of the general result (relative to the largest entry).
// With @p acc (double only), also the inertia terms H~_w, H~_wm of both against the general
// passes in long double: the worst errors, relative to m~w, in @p acc.
template <typename Scalar>
void expectTermsAgree(const ModelTpl<Scalar>& fixed, std::mt19937& rng, int trials, double tol,
                      Accuracy* acc = nullptr) {
  using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  const auto near = [&](double dev) { return dev <= tol; };
  ModelTpl<Scalar> general = fixed;
  general.serial_revolute_n = 0;
  DataTpl<Scalar> df(fixed), dg(general);
  const int n = fixed.nj();
  PlanarTermsTpl<Scalar> tf(n), tg(n);
  for (int t = 0; t < trials; ++t)
    for (const TaskFrame frame : {TaskFrame::Inertial, TaskFrame::A}) {
      const VectorX theta = randomState<Scalar>(rng, n, -3, 3);
      const VectorX pc = randomState<Scalar>(rng, 3, -2, 2);  // phi_b and the CoM
      const Eigen::Matrix<Scalar, 2, 1> com(pc(1), pc(2));
      // the kernel itself (computeFloatingBaseTerms runs it in double only)
      ASSERT_TRUE(detail::dispatchSerialChain(fixed, [&](auto N) {
        detail::serialChainFloatingBaseTerms<decltype(N)::value>(fixed, df, pc(0), theta, com, frame, tf);
      }));
      computeFloatingBaseTerms(general, dg, pc(0), theta, com, frame, tg);
      if constexpr (std::is_same<Scalar, double>::value) {  // ... and dispatches to it
        PlanarTerms td(n);
        DataTpl<Scalar> dd(fixed);
        computeFloatingBaseTerms(fixed, dd, pc(0), theta, com, frame, td);
        EXPECT_TRUE(td.Hw == tf.Hw && td.Hwm == tf.Hwm && td.J == tf.J && td.x == tf.x) << "not dispatched";
      }
      if constexpr (std::is_same<Scalar, double>::value)
        if (acc) {
          ModelTpl<long double> precise = fixed.template cast<long double>();
          precise.serial_revolute_n = 0;
          DataTpl<long double> dl(precise);
          PlanarTermsTpl<long double> tl(n);
          computeFloatingBaseTerms(precise, dl, static_cast<long double>(pc(0)),
                                   theta.template cast<long double>().eval(),
                                   com.template cast<long double>().eval(), frame, tl);
          const double scale = static_cast<double>(tl.Hw(0, 0));
          const auto err = [&](const PlanarTerms& x) {
            return std::max(std::abs(x.Hw(0, 0) - static_cast<double>(tl.Hw(0, 0))),
                            (x.Hwm - tl.Hwm.template cast<double>()).cwiseAbs().maxCoeff()) / scale;
          };
          acc->fixed = std::max(acc->fixed, err(tf));
          acc->general = std::max(acc->general, err(tg));
        }
      const std::string what = std::string(taskFrameName(frame)) + ", n = " + std::to_string(n) +
                               ", end-effector on body " + std::to_string(fixed.endEffector().body) +
                               ", trial " + std::to_string(t) + ": ";
      EXPECT_TRUE(tf.frame == frame) << what;
      EXPECT_PRED1(near, deviation(tf.theta, tg.theta)) << what << "theta";
      EXPECT_PRED1(near, deviation(tf.Hw, tg.Hw)) << what << "Hw";
      EXPECT_PRED1(near, deviation(tf.Hwm, tg.Hwm)) << what << "Hwm";
      EXPECT_PRED1(near, deviation(tf.x, tg.x)) << what << "x";
      EXPECT_PRED1(near, deviation(tf.J, tg.J)) << what << "J";
      EXPECT_PRED1(near, deviation(df.q, dg.q)) << what << "q";
      EXPECT_PRED1(near, deviation(df.Ht.row(0), dg.Ht.row(0))) << what << "Ht row 0";
      EXPECT_PRED1(near, deviation(df.Ht.col(0), dg.Ht.col(0))) << what << "Ht column 0";
      expectKinematicsAgree(df, dg, tol, what);
    }
}

}  // namespace

// The closed-form terms of the fixed-size kernel (angular momentum about the fixed CoM per
// unit rate, the end-effector Jacobian with the base's compensating translation) against
// the general passes (composite inertias, the Schur complement of the base rows of H):
// two independent formulations, to round-off; the kernel's H~_w, H~_wm as accurate as the
// general passes' (against long double: at most 2 x the general passes' worst error).
TEST(SerialChain, FloatingBaseTermsAgreeWithTheGeneralPasses) {
  std::mt19937 rng(83);
  Accuracy acc;
  expectTermsAgree(rnsim_test::paperModel(), rng, 300, 1e-14, &acc);
  for (int n = 1; n <= detail::kMaxFixedChain; ++n) {
    expectTermsAgree(unevenChain(n), rng, 50, 1e-14, &acc);
    expectTermsAgree(planarChain(n), rng, 20, 1e-14, &acc);
    if (n > 1) expectTermsAgree(unevenChain(n, n / 2), rng, 30, 1e-14, &acc);  // joints past the end-effector
  }
  std::cout << "largest error of H~_w, H~_wm against long double, relative to m~w: fixed-size " << acc.fixed
            << ", general " << acc.general << "\n";
  EXPECT_LE(acc.fixed, 2 * acc.general);
  EXPECT_GT(acc.general, 0);
  // Dual (the dynamic mode's derivative pass), values and derivatives: the kernel is right
  // there too, though computeFloatingBaseTerms keeps the general passes for Dual (terms.hpp)
  expectTermsAgree(unevenChain(3).cast<Dual<double>>(), rng, 30, 1e-13);
  expectTermsAgree(unevenChain(4, 2).cast<Dual<double>>(), rng, 30, 1e-13);
  expectTermsAgree(rnsim_test::paperModel().cast<Dual<double>>(), rng, 30, 1e-13);
}

TEST(SerialChain, ModelsWithAKernel) {
  EXPECT_EQ(rnsim_test::paperModel().serial_revolute_n, 3);
  for (int n = 1; n <= 8; ++n) EXPECT_EQ(planarChain(n).serial_revolute_n, n);
  EXPECT_EQ(rnsim_test::branchedModel().serial_revolute_n, 0);  // a tree with prismatic and fixed joints
  EXPECT_EQ(rnsim_test::paperModel().cast<float>().serial_revolute_n, 3);
  // a prismatic joint or a fixed body anywhere in the chain: the general algorithm
  for (const JointType t : {JointType::Prismatic, JointType::Fixed}) {
    ModelBuilder b("mixed", "base", 100.0, Eigen::Vector2d::Zero(), 10.0);
    BodySpec s;
    s.name = "l1"; s.parent = "base"; s.joint_name = "j1"; s.joint = JointType::Revolute; s.mass = 1; s.izz = 0.1;
    b.addBody(s);
    s.name = "l2"; s.parent = "l1"; s.joint_name = "j2"; s.joint = t; s.joint_xy = Eigen::Vector2d(1, 0);
    b.addBody(s);
    EXPECT_EQ(b.build().serial_revolute_n, 0) << jointTypeName(t);
  }
}

// Positions and velocities within 1e-15 of the general algorithm's; accelerations as
// accurate as its own (against long double: each within 5e-13, the worst over all states
// at most 2 x the general algorithm's worst).
TEST(SerialChain, FixedKernelsAreAsAccurateAsTheGeneralAlgorithm) {
  std::mt19937 rng(71);
  Accuracy acc;
  expectKernelsAgree(rnsim_test::paperModel(), rng, 500, 1e-15, &acc);
  for (int n = 1; n <= detail::kMaxFixedChain; ++n) {
    expectKernelsAgree(unevenChain(n), rng, 100, 1e-15, &acc);
    expectKernelsAgree(planarChain(n), rng, 50, 1e-15, &acc);
  }
  std::cout << "largest error against long double, relative to the largest acceleration: fixed-size "
            << acc.fixed << ", general " << acc.general << "\n";
  EXPECT_LE(acc.fixed, 2 * acc.general);
  EXPECT_GT(acc.general, 0);  // long double does resolve the double round-off
}

TEST(SerialChain, FixedKernelsAgreeInFloatAndDual) {
  std::mt19937 rng(73);
  // float: a few hundred ulp of float for these condition numbers (eps_float = 1.2e-7)
  expectKernelsAgree(unevenChain(3).cast<float>(), rng, 50, 2e-5);
  expectKernelsAgree(unevenChain(5).cast<float>(), rng, 20, 2e-5);
  // Dual: values and derivatives (std::sin/cos in both; only the base solve differs)
  expectKernelsAgree(unevenChain(3).cast<Dual<double>>(), rng, 20, 1e-13);
}

// detail::sinCos (the kernels' inline sine and cosine) against libm: within 2 ulp of
// glibc (2.3e-16 absolute) on 10^6 angles up to 1e5 rad, and libm's own results beyond.
TEST(SerialChain, InlineSinCosMatchesLibm) {
  std::mt19937_64 rng(7);
  double worst = 0;
  for (const double range : {1e-6, 0.5, 4.0, 100.0, 1e5}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int i = 0; i < 200000; ++i) {
      const double x = u(rng);
      double s, c;
      detail::sinCos(x, s, c);
      worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
    }
  }
  EXPECT_LE(worst, 2.3e-16);
  for (const double x : {2e5, -1e9, 1e300}) {
    double s, c;
    detail::sinCos(x, s, c);
    EXPECT_EQ(s, std::sin(x));
    EXPECT_EQ(c, std::cos(x));
  }
  double s, c;
  detail::sinCos(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  detail::sinCos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
}

// Longer chains keep the general algorithm (and its results, against H + Cholesky in
// test_dynamics); a chain one longer than the longest kernel is checked here once more.
TEST(SerialChain, LongerChainsUseTheGeneralAlgorithm) {
  const Model m = unevenChain(detail::kMaxFixedChain + 1);
  EXPECT_EQ(m.serial_revolute_n, detail::kMaxFixedChain + 1);
  EXPECT_FALSE(detail::dispatchSerialChain(m, [](auto) {}));
  std::mt19937 rng(79);
  Data d(m), a(m);
  const Eigen::VectorXd q = randomVector(rng, m.nq(), -3, 3), qd = randomVector(rng, m.nq(), -1, 1);
  const Eigen::VectorXd tau = randomVector(rng, m.nj(), -5, 5);
  const Eigen::VectorXd ref = forwardDynamics(m, d, q, qd, 0.2, tau);
  EXPECT_LT((forwardDynamicsAba(m, a, q, qd, 0.2, tau) - ref).norm(), 1e-10 * (1 + ref.norm()));
}
