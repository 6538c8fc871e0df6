// The law adapters of JointQuinticLawTpl (control/rate_law.hpp; task dimensions 2, 3), compiled once
// for every translation unit that links rnsim::instances (which declares them `extern
// template`). One file per law, as each law had in its controller's file: GCC's inliner
// (its growth limits are per translation unit, and it inlines a helper called once)
// then compiles each law as before, and the files build in parallel.
#include "rnsim/control/rate_law.hpp"

namespace rnsim {

RNSIM_LAW_ADAPTER_INSTANCE(template, JointQuinticLawTpl<2>)
RNSIM_LAW_ADAPTER_INSTANCE(template, JointQuinticLawTpl<3>)

}  // namespace rnsim
