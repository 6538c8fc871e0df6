// libFuzzer harness: the two sweep parsers on arbitrary bytes. An input starting with
// "case,law," is a sweep CSV (SweepCsvReader, every row); anything else a sweep file
// (loadSweepString as if in models/sweeps/, then the first 64 cases of its stream, and
// of its shard 2/3). Every input error must be a PlanError or a ModelError; anything else
// escaping, a crash, a sanitizer report, a leak or a timeout is a finding.
//   tools/fuzz --time 3600 sweep       (docs/reliability.md)
#include <cstdint>
#include <sstream>
#include <string>

#include "rnsim/io/sweep.hpp"

namespace {

void readCsv(const std::string& text) {
  std::istringstream in(text);
  rnsim::SweepCsvReader reader(in, "fuzz.csv");
  std::string line;
  for (rnsim::SweepRecord rec; reader.next(line, rec);) {
  }
}

void readSweep(const std::string& text) {
  const rnsim::SweepPlan plan = rnsim::loadSweepString(text, RNSIM_MODELS_DIR "/sweeps/fuzz.yaml");
  for (const rnsim::Shard shard : {rnsim::Shard{1, 1}, rnsim::Shard{2, 3}}) {
    rnsim::SweepCaseStream cases(plan, shard);
    rnsim::SweepCase c;
    for (int i = 0; i < 64 && cases.next(c); ++i) {
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    if (text.rfind("case,law,", 0) == 0)
      readCsv(text);
    else
      readSweep(text);
  } catch (const rnsim::PlanError&) {
  } catch (const rnsim::ModelError&) {
  }
  return 0;
}
