// libFuzzer harness: the URDF loaders (rnsim's text checks, urdfdom, the planar and the
// spatial model builders), the accessible area and one spatial mass matrix on arbitrary
// bytes. Every input error must be a
// ModelError (the CLI's exit 3); anything else escaping, a crash, a sanitizer report, a
// leak (urdfdom leaks on joint loops unless rnsim refuses them first) or a timeout is a
// finding.
//   tools/fuzz --time 3600 urdf        (docs/reliability.md)
#include <cstdint>
#include <string>

#include "rnsim/io/urdf.hpp"
#include "rnsim/control/diagnostics.hpp"
#include "rnsim/spatial/dynamics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const rnsim::Model model = rnsim::loadUrdfString(text, "fuzz.urdf");
    rnsim::accessibleArea(model);
  } catch (const rnsim::ModelError&) {
  }
  try {
    const rnsim::spatial::Model model = rnsim::spatial::loadUrdfString(text, "fuzz.urdf");
    rnsim::spatial::Data data(model);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
    q(6) = 1;
    rnsim::spatial::massMatrix(model, data, q);
  } catch (const rnsim::ModelError&) {
  }
  return 0;
}
