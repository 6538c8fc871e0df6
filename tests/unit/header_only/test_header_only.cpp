// The headers alone, without rnsim::instances (no RNSIM_EXTERN_TEMPLATES: every template and
// model builder is defined inline here), and one scalar the library does not compile
// (long double): the floating-base terms of both backends in long double agree with those in
// double (both instantiated here, header-only) to double precision. (The laws in long
// double are left out: compiling them here took 50 s of CPU more.)
#include <gtest/gtest.h>

#include "rnsim/planar/terms.hpp"
#include "rnsim/spatial/terms.hpp"

#ifdef RNSIM_EXTERN_TEMPLATES
#error "this test must build against rnsim::core alone (header-only)"
#endif

namespace {

using LD = long double;

TEST(HeaderOnly, PlanarTermsInLongDoubleAgreeWithDouble) {
  const rnsim::Model m = rnsim::planarChain(4);  // the builder, inline
  const rnsim::ModelTpl<LD> ml = m.cast<LD>();
  rnsim::Data d(m);
  rnsim::DataTpl<LD> dl(ml);
  rnsim::PlanarTerms t(m.nj());
  rnsim::PlanarTermsTpl<LD> tl(m.nj());
  const Eigen::VectorXd theta = (Eigen::VectorXd(4) << 0.3, -0.8, 1.1, 0.4).finished();
  for (const rnsim::TaskFrame frame : {rnsim::TaskFrame::Inertial, rnsim::TaskFrame::A}) {
    rnsim::computeFloatingBaseTerms(m, d, 0.2, theta, Eigen::Vector2d(0.1, -0.05), frame, t);
    rnsim::computeFloatingBaseTerms(ml, dl, LD(0.2), theta.cast<LD>().eval(), Eigen::Matrix<LD, 2, 1>(0.1L, -0.05L),
                                    frame, tl);
    EXPECT_LT((tl.Hwm.cast<double>() - t.Hwm).norm(), 1e-12 * t.Hwm.norm());
    EXPECT_LT((tl.J.cast<double>() - t.J).norm(), 1e-12 * t.J.norm());
    EXPECT_LT((tl.x.cast<double>() - t.x).norm(), 1e-12);
  }
}

TEST(HeaderOnly, SpatialTermsInLongDoubleAgreeWithDouble) {
  namespace sp = rnsim::spatial;
  const sp::Model m = sp::spatialChain(5);
  const sp::ModelTpl<LD> ml = m.cast<LD>();
  sp::Data d(m);
  sp::DataTpl<LD> dl(ml);
  rnsim::SpatialTerms t(m.nj());
  rnsim::FloatingBaseTermsTpl<LD, 3, 3> tl(m.nj());
  Eigen::VectorXd s(4 + m.nj());
  s << 0.1, -0.2, 0.05, 0, 0.4, -0.9, 0.7, 0.2, -0.3;
  s.head<4>().normalize();
  sp::computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), rnsim::TaskFrame::Inertial, t);
  sp::computeFloatingBaseTerms(ml, dl, s.cast<LD>().eval(), Eigen::Matrix<LD, 3, 1>::Zero().eval(),
                               rnsim::TaskFrame::Inertial, tl);
  EXPECT_LT((tl.Hw.cast<double>() - t.Hw).norm(), 1e-12 * t.Hw.norm());
  EXPECT_LT((tl.Hwm.cast<double>() - t.Hwm).norm(), 1e-12 * t.Hwm.norm());
  EXPECT_LT((tl.J.cast<double>() - t.J).norm(), 1e-12 * t.J.norm());
}

}  // namespace
