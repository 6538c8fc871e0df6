// No heap allocation inside the hot algorithms once DataTpl is built (STYLE.md).
// Eigen's own guard is used too (EIGEN_RUNTIME_NO_MALLOC, asserts kept on).
#undef NDEBUG
#define EIGEN_RUNTIME_NO_MALLOC
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "fixtures.hpp"

using namespace rnsim;

class NoAlloc : public ::testing::TestWithParam<int> {};

TEST_P(NoAlloc, DynamicsAndJacobians) {
  const int n = GetParam();
  const Model m = n == 3 ? rnsim_test::paperModel() : planarChain(n);
  Data d(m);
  std::mt19937 rng(7);
  const Eigen::VectorXd q = rnsim_test::randomVector(rng, m.nq(), -2, 2);
  const Eigen::VectorXd qd = rnsim_test::randomVector(rng, m.nq(), -1, 1);
  const Eigen::VectorXd r = q.tail(m.nj() + 1), rd = qd.tail(m.nj() + 1);
  const Eigen::VectorXd tau = rnsim_test::randomVector(rng, m.nj(), -1, 1);
  const Eigen::Vector2d com(0.1, 0.2);
  const long count = allocationsIn([&] {
    Eigen::internal::set_is_malloc_allowed(false);
    for (int rep = 0; rep < 3; ++rep) {
      forwardDynamics(m, d, q, qd, 0.1, tau);
      bodyJacobian(m, d, m.nb() - 1);
      reducedForwardDynamics(m, d, r, rd, com, 0.1, tau);
      generalizedJacobian(m, d);
      (void)kineticEnergy(m, d);
      (void)angularMomentumAboutCom(m, d);
    }
    Eigen::internal::set_is_malloc_allowed(true);
  });
  EXPECT_EQ(count, 0);
}

INSTANTIATE_TEST_SUITE_P(Chains, NoAlloc, ::testing::Values(3, 6, 12, 24, 48));
