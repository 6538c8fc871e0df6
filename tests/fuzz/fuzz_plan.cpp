// libFuzzer harness: the plan parsers and their checks (loadPlanString, validatePlan; the
// spatial plan parser spatial::loadPlanString) on arbitrary bytes. The plan is read as if it were in models/plans/, so seeds that name
// ../paper_3r.urdf load the paper's robot. Every input error must be a PlanError or a
// ModelError (the CLI's exit 3); anything else escaping, a crash, a sanitizer report, a
// leak or a timeout is a finding.
//   tools/fuzz --time 3600 plan        (docs/reliability.md)
#include <cstdint>
#include <string>

#include "rnsim/io/plan.hpp"
#include "rnsim/io/spatial_plan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const rnsim::Plan plan = rnsim::loadPlanString(text, RNSIM_MODELS_DIR "/plans/fuzz.yaml");
    rnsim::validatePlan(plan);
  } catch (const rnsim::PlanError&) {
  } catch (const rnsim::ModelError&) {
  }
  try {
    rnsim::spatial::loadPlanString(text, RNSIM_MODELS_DIR "/plans/fuzz.yaml");
  } catch (const rnsim::PlanError&) {
  } catch (const rnsim::ModelError&) {
  }
  return 0;
}
