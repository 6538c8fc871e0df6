// The planar and spatial ModelBuilder, the model helpers (addPointMass, planarChain,
// withWheels, attachBody, spatialChain) and the Data buffers for double and Dual, compiled
// once (rnsim::instances; model_impl.hpp holds the definitions, inline for header-only use).
#define RNSIM_INLINE
#include "rnsim/planar/data.hpp"
#include "rnsim/planar/model_impl.hpp"
#include "rnsim/spatial/data.hpp"
#include "rnsim/spatial/model_impl.hpp"

namespace rnsim {
RNSIM_INSTANCES(template, RNSIM_SCALAR_INSTANCES, RNSIM_DATA_INSTANCE)
}  // namespace rnsim

namespace rnsim::spatial {
RNSIM_INSTANCES(template, RNSIM_SCALAR_INSTANCES, RNSIM_DATA_INSTANCE)
}  // namespace rnsim::spatial
