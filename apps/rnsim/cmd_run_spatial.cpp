// `rnsim run PLAN.yaml` for a spatial robot: simulate, write the CSV, print the report.
#include <memory>

#include "commands.hpp"
#include "rnsim/io/spatial_output.hpp"

namespace rnsim_cli {

int runSpatialPlan(const RunOptions& opt) {
  namespace sp = rnsim::spatial;
  sp::Plan plan = sp::loadPlan(opt.plan);
  if (!opt.mode.empty()) sp::overrideSimMode(plan, rnsim::simModeFromName(opt.mode), "--mode");
  for (const std::string& w : plan.warnings) std::cerr << "rnsim: warning: " << w << "\n";
  rnsim::protectInput(opt.plan);  // no output may replace an input of the run
  rnsim::protectInput(plan.urdf_path);
  if (!plan.wheels_path.empty()) rnsim::protectInput(plan.wheels_path);
  const std::string csv_path = opt.csv.empty() ? plan.defaultCsvPath() : opt.csv;
  std::unique_ptr<rnsim::AtomicFile> json_file;
  std::unique_ptr<TrajectoryFile<sp::TrajectoryColumns, sp::CsvWriter>> csv;
  if (!opt.no_csv) csv = std::make_unique<TrajectoryFile<sp::TrajectoryColumns, sp::CsvWriter>>(csv_path, plan.model, plan.phases);
  if (!opt.json.empty()) json_file = std::make_unique<rnsim::AtomicFile>(opt.json);
  sp::Simulator sim(plan.model, plan.options);
  const sp::SimResult res = sim.run(plan.initial, plan.phases, [&](const sp::Sample& s) {
    if (csv) csv->write(s);
  });
  if (csv) csv->commit();
  if (json_file) {
    json_file->write(sp::reportJson(plan, res, opt.no_csv ? "" : csv_path));
    json_file->commit();
  }
  if (!opt.quiet) {
    std::ostream& rep = (csv && csv_path == "-") || opt.json == "-" ? std::cerr : std::cout;
    rep << sp::formatReport(plan, res);
    if (csv) rep << csv->summary() << "\n";
    if (json_file) rep << "json: " << opt.json << "\n";
  }
  bool failed = !res.constraints_ok();  // as the planar run: a constraint violated or a goal missed
  for (const auto& p : res.phases) failed = failed || !p.goal_met;
  if (failed && opt.strict) {
    std::cerr << "rnsim: task failed (--strict): a constraint was violated or a goal missed\n";
    return kTaskFailed;
  }
  return kOk;
}

}  // namespace rnsim_cli
