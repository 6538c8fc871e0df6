// Internal (src/sim): the output grid of a phase, shared by the planar and the spatial
// simulators. Samples fall on the run's global grid k * dt and at the phase's start and end.
#pragma once

#include <cmath>

#include "rnsim/sim/integrator.hpp"

namespace rnsim::sim {

/// Integrates @p y from @p t to @p t1 with @p integ, calling record(t) at t (the start),
/// at every grid time k * dt inside the phase and at t1; @p k is the next grid index and
/// is advanced past t1. After a record, stop() may end the phase early (true). On return
/// @p t is the time reached.
template <typename Record, typename Stop>
void integrateOnGrid(Integrator& integ, double& t, double t1, long& k, double dt, Eigen::VectorXd& y, Record&& record,
                     Stop&& stop) {
  record(t);  // the phase's start state (also the previous phase's end state)
  integ.reset(t, y);
  integ.setStopTime(t1);
  for (; k * dt < t1 - 1e-9 * dt; ++k) {
    const double tk = k * dt;
    t = integ.advance(tk, y);
    record(tk);
    if (stop()) {
      ++k;
      return;
    }
  }
  integ.advance(t1, y);
  t = t1;
  if (std::abs(k * dt - t1) <= 1e-9 * dt) ++k;  // t1 is on the grid: recorded here
  record(t1);
}

}  // namespace rnsim::sim
