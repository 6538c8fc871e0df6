// The floating-base terms of both backends (planar/terms.hpp, spatial/terms.hpp) and the
// laws' diagnostics (control/diagnostics.hpp) for double and Dual, compiled once for every
// translation unit that links rnsim::instances.
#include "rnsim/control/diagnostics.hpp"
#include "rnsim/planar/terms.hpp"
#include "rnsim/spatial/terms.hpp"

namespace rnsim {
RNSIM_INSTANCES(template, RNSIM_SCALAR_INSTANCES, RNSIM_PLANAR_TERMS_INSTANCE)
RNSIM_INSTANCES(template, RNSIM_DIAGNOSTICS_INSTANCES, RNSIM_DIAGNOSTICS_INSTANCE)
}  // namespace rnsim

namespace rnsim::spatial {
RNSIM_INSTANCES(template, RNSIM_SPATIAL_TERMS_INSTANCES, RNSIM_SPATIAL_TERMS_INSTANCE)
}  // namespace rnsim::spatial
