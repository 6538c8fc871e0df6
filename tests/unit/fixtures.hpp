// Shared robots and random states for the unit tests: declared here, compiled once in
// fixtures.cpp (the rnsim_test_fixtures library every unit test links).
#pragma once

#include <random>

#include "rnsim/io/urdf.hpp"
#include "rnsim/planar/terms.hpp"
#include "rnsim/rnsim.hpp"
#include "rnsim/sim/simulator.hpp"

namespace rnsim_test {

/// The paper's robot from models/paper_3r.urdf.
rnsim::Model paperModel();

/// A branched robot with revolute, prismatic and fixed joints and offset CoMs, so the
/// algorithms are exercised beyond a serial revolute chain.
rnsim::Model branchedModel();

/// The planar models the algorithm tests sweep: the paper's arm, a branched tree, a 6-link chain.
std::vector<rnsim::Model> testModels();

/// One law of each PTP/joint kind for the paper's robot (not started: begin() is the
/// caller's): split PTP and transposed FAR to {A} (-0.4, 0.5), rns_pinv along a path to
/// (-1.2, 1.4) inertial, joint PD + quintic on joints 2, 3 with joint 1 split.
std::vector<std::shared_ptr<const rnsim::RateLaw>> oneLawOfEachKind();

/// Evaluates a RateLaw the way the simulator does: the planar backend fills the terms in
/// the law's frame at (phi_b, theta) with the system CoM at com, then the law runs, in
/// double and in Dual<double>. Every buffer is allocated in the constructor.
struct LawProbe {
  rnsim::Model m;
  rnsim::ModelTpl<rnsim::DualD> md;
  rnsim::Data d;
  rnsim::DataTpl<rnsim::DualD> dd;
  rnsim::PlanarTerms terms;
  rnsim::PlanarTermsTpl<rnsim::DualD> dterms;
  rnsim::LawWorkspace ws;
  rnsim::LawWorkspaceTpl<rnsim::DualD> dws;
  rnsim::VectorXdual dtheta_in;
  Eigen::Vector2d com = Eigen::Vector2d::Zero();

  explicit LawProbe(const rnsim::Model& model);
  /// Terms in @p frame at (phi_b, theta).
  const rnsim::PlanarTerms& termsAt(rnsim::TaskFrame frame, const Eigen::VectorXd& theta, double phi_b = 0);
  /// The law's phase state when a phase starts at (phi_b, theta).
  rnsim::PhaseState begin(const rnsim::RateLaw& law, const Eigen::VectorXd& theta, double phi_b = 0);
  /// dtheta_ref at phase time t.
  void rates(const rnsim::RateLaw& law, const rnsim::PhaseState& st, double t, const Eigen::VectorXd& theta,
             double phi_b, Eigen::VectorXd& out);
  /// dtheta_ref in Dual<double> along (dt/dt = 1, w_b, dtheta).
  void dualRates(const rnsim::RateLaw& law, const rnsim::PhaseState& st, double t, const Eigen::VectorXd& theta,
                 double phi_b, double wb, const Eigen::VectorXd& dtheta, rnsim::VectorXdual& out);
};

/// Uniform random vector in [lo, hi]^n.
Eigen::VectorXd randomVector(std::mt19937& rng, int n, double lo, double hi);

}  // namespace rnsim_test
