// validatePlan: the checks of a parsed plan that need the robot's geometry.
#include <sstream>

#include "rnsim/io/format.hpp"
#include "rnsim/planar/terms.hpp"
#include "rnsim/control/diagnostics.hpp"
#include "rnsim/io/output.hpp"
#include "rnsim/io/plan.hpp"

namespace rnsim {

namespace {

std::string num(double v) { return formatNumber(v, 10); }

std::string prefixed(const std::string& where, const std::string& what) {
  return where.empty() ? what : where + ": " + what;
}

// Sum of the end-effector chain's link lengths [m] and the {A} origin at t = 0.
double reachFromJoint1(const Model& m, const Eigen::VectorXd& theta0, Eigen::Vector2d& joint1) {
  Data d(m);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
  q.tail(m.nj()) = theta0;
  forwardKinematics(m, d, q);
  joint1 = d.origin.col(m.frameABody());
  std::vector<int> chain;
  for (int b = m.endEffector().body; b > 0; b = m.bodies[b].parent)
    if (m.bodies[b].joint != JointType::Fixed) chain.insert(chain.begin(), b);
  double reach = 0;
  for (size_t k = 0; k < chain.size(); ++k) {
    const Eigen::Vector2d to = k + 1 < chain.size() ? Eigen::Vector2d(d.origin.col(chain[k + 1])) : Eigen::Vector2d(d.ee);
    reach += (to - d.origin.col(chain[k])).norm();
  }
  return reach;
}

// The first phase's PTP law must not start at a singular posture of its task Jacobian.
void checkStartPosture(const Plan& plan, const Phase& ph, std::vector<std::string>& warnings) {
  const Model& m = plan.model;
  Data d(m);
  PlanarTerms terms(m.nj());
  LawWorkspace ws(m.nj());
  double s = 0;
  try {
    computeFloatingBaseTerms(m, d, 0.0, plan.theta0, Eigen::Vector2d::Zero().eval(), ph.law->taskFrame(), terms);
    s = smallestSingularValue(ph.law->taskJacobian(terms, ws));
  } catch (const ControlError& e) {
    throw PlanError(prefixed(plan.initial_where, std::string("the start posture is singular: ") + e.what()));
  }
  const std::string& kind = ph.law->kind();
  if (s < 1e-9)
    throw PlanError(prefixed(plan.initial_where, "the start posture is singular for '" + kind +
                                                     "' (smallest singular value " + num(s) +
                                                     " m); move theta away from it"));
  if (s < 0.05)
    warnings.push_back(prefixed(plan.initial_where, "the start posture is near-singular for '" + kind +
                                                        "' (smallest singular value " + num(s) + " m)"));
}

}  // namespace

// The CSV's size from the sample count and the columns (csvColumnCount), ~12 bytes a
// number: refused above options.max_output_gb before anything is simulated or written.
void checkOutputSize(const Plan& plan) {
  double samples = 0;
  for (const Phase& ph : plan.phases) samples += ph.duration / plan.options.output_dt + 2;
  const double gb = samples * csvColumnCount(plan.model) * 12.0 / 1e9;
  if (!(gb <= plan.options.max_output_gb))
    throw PlanError(prefixed(plan.output_where.empty() ? plan.path + ": phases[].duration / simulation.output_dt"
                                                       : plan.output_where,
                             "the trajectory CSV would be about " + num(gb) + " GB (" + num(samples) +
                             " samples of " + std::to_string(csvColumnCount(plan.model)) +
                             " columns): raise output_dt, shorten the phases or set simulation.max_output_gb"));
}

std::vector<std::string> validatePlan(const Plan& plan) {
  const Model& m = plan.model;
  std::vector<std::string> warnings;
  checkOutputSize(plan);
  Eigen::Vector2d joint1_0;
  const double reach = reachFromJoint1(m, plan.theta0, joint1_0);
  AccessibleArea area;
  try {
    area = accessibleArea(m);
  } catch (const ModelError&) {
    area.valid = false;
  }
  for (size_t i = 0; i < plan.phases.size(); ++i) {
    const Phase& ph = plan.phases[i];
    const std::string where = i < plan.goal_where.size() ? plan.goal_where[i] : "phase '" + ph.name + "': goal.ee";
    if (ph.goal.kind == PhaseGoal::Kind::EndEffector) {
      const EndEffectorTarget& t = ph.goal.target;
      // from joint 1 (frame {A} origin; its t = 0 position for inertial targets)
      const double dist = t.frame == TaskFrame::A ? t.position.norm() : (t.position - joint1_0).norm();
      if (dist > reach)
        throw PlanError(prefixed(where, "target [" + num(t.position(0)) + ", " + num(t.position(1)) + "] m is " +
                                            num(dist) + " m from joint 1, beyond the arm's reach of " + num(reach) +
                                            " m"));
      const bool transposed = ph.law && controller(ph.law->kind()).transposed_ptp;
      if (transposed && area.valid && dist >= area.radius)
        warnings.push_back(prefixed(where, std::string("target ") + (t.frame == TaskFrame::A ? "{A} " : "") + "is " +
                                               num(dist) + " m from joint 1, outside the accessible area (R_ex = " +
                                               num(area.radius) +
                                               " m, eq. 10): reaching it is not guaranteed and the PTP law may stall"));
    }
    if (i == 0 && ph.law && controller(ph.law->kind()).ptp) checkStartPosture(plan, ph, warnings);
  }
  return warnings;
}

}  // namespace rnsim
