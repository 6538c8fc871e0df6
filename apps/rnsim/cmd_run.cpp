// `rnsim run PLAN.yaml`: simulate, write the CSV, print the per-phase report; one driver
// (runPlan) for both backends.
#include <memory>

#include "commands.hpp"
#include "rnsim/io/output.hpp"
#include "rnsim/io/plan.hpp"
#include "rnsim/io/spatial_output.hpp"
#include "rnsim/io/spatial_plan.hpp"

namespace rnsim_cli {

namespace {

// What the one run driver (runPlan) needs of a backend: its plan, columns and CSV writer,
// the inputs an output may not replace, the simulation, and what a missed goal is.
struct PlanarRun {
  using Plan = rnsim::Plan;
  using File = TrajectoryFile<rnsim::TrajectoryColumns, rnsim::CsvWriter>;
  static Plan load(const std::string& path) { return rnsim::loadPlan(path); }
  static std::vector<std::string> inputs(const Plan& p) { return {p.urdf_path}; }
  template <class OnSample>
  static rnsim::SimResult simulate(const Plan& p, OnSample&& on_sample) {
    rnsim::Simulator sim(p.model, p.options);
    return sim.run(p.theta0, p.dtheta0, p.phases, on_sample);
  }
  static bool goalMissed(const rnsim::PhaseReport& r) { return r.has_goal && !r.goal_met; }
};

struct SpatialRun {
  using Plan = rnsim::spatial::Plan;
  using File = TrajectoryFile<rnsim::spatial::TrajectoryColumns, rnsim::spatial::CsvWriter>;
  static Plan load(const std::string& path) { return rnsim::spatial::loadPlan(path); }
  static std::vector<std::string> inputs(const Plan& p) {
    std::vector<std::string> in{p.urdf_path};
    if (!p.wheels_path.empty()) in.push_back(p.wheels_path);
    return in;
  }
  template <class OnSample>
  static rnsim::spatial::SimResult simulate(const Plan& p, OnSample&& on_sample) {
    rnsim::spatial::Simulator sim(p.model, p.options);
    return sim.run(p.initial, p.phases, on_sample);
  }
  static bool goalMissed(const rnsim::spatial::PhaseReport& r) { return !r.goal_met; }
};

// `rnsim run` for a plan of backend B: load (with the --mode override), warnings and notes
// to stderr, the trajectory file and the JSON report committed atomically, the report
// table, exit 5 under --strict when a constraint is violated or a goal missed.
template <class B>
int runPlan(const RunOptions& opt) {
  typename B::Plan plan = B::load(opt.plan);
  if (!opt.mode.empty()) overrideSimMode(plan, rnsim::simModeFromName(opt.mode), "--mode");
  for (const std::string& w : plan.warnings) std::cerr << "rnsim: warning: " << w << "\n";
  for (const std::string& n : plan.notes) std::cerr << "rnsim: note: " << n << "\n";
  rnsim::protectInput(opt.plan);  // no output may replace an input of the run
  for (const std::string& in : B::inputs(plan)) rnsim::protectInput(in);
  const std::string csv_path = opt.csv.empty() ? plan.defaultCsvPath() : opt.csv;
  std::unique_ptr<typename B::File> csv;
  if (!opt.no_csv) csv = std::make_unique<typename B::File>(csv_path, plan.model, plan.phases);
  std::unique_ptr<rnsim::AtomicFile> json_file;
  if (!opt.json.empty()) json_file = std::make_unique<rnsim::AtomicFile>(opt.json);
  const auto res = B::simulate(plan, [&](const auto& s) {
    if (csv) csv->write(s);
  });
  if (csv) csv->commit();
  if (json_file) {
    json_file->write(reportJson(plan, res, opt.no_csv ? "" : csv_path));
    json_file->commit();
  }
  if (!opt.quiet) {  // to stderr when an output goes to standard output
    std::ostream& rep = (csv && csv_path == "-") || opt.json == "-" ? std::cerr : std::cout;
    rep << formatReport(plan, res);
    if (csv) rep << csv->summary() << "\n";
    if (json_file) rep << "json: " << opt.json << "\n";
  }
  bool failed = !res.constraints_ok();
  for (const auto& p : res.phases) failed = failed || B::goalMissed(p);
  if (failed && opt.strict) {
    std::cerr << "rnsim: task failed (--strict): a constraint was violated or a goal missed\n";
    return kTaskFailed;
  }
  return kOk;
}

}  // namespace

void setupRun(CLI::App& app, std::function<int()>& action) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Simulate a phase plan: CSV trajectory and per-phase report");
  run->add_option("plan", opt->plan, "Phase plan (YAML, see docs/plan.md)")->required();
  run->add_option("-o,--output", opt->csv,
                  "Trajectory CSV to write (default: next to the plan, PLAN.csv; - for standard output). A path "
                  "ending in .npy writes a NumPy structured array instead: numpy.load(path)['t_s'], one field per "
                  "CSV column, full precision. An existing regular file is replaced atomically; a device, FIFO, "
                  "directory, symbolic link or an input of the run never is (exit 6)");
  run->add_option("--report-json", opt->json, "Also write the per-phase report as JSON to this file");
  run->add_option("--mode", opt->mode, "Override simulation.mode of the plan (kinematic: rate-law phases only)")->check(CLI::IsMember({"kinematic", "dynamic"}));
  run->add_flag("--strict", opt->strict, "Exit 5 if a task constraint is violated or a phase goal is missed");
  run->add_flag("--no-csv", opt->no_csv, "Do not write the trajectory CSV");
  run->add_flag("-q,--quiet", opt->quiet, "Do not print the report table (warnings and errors still go to stderr)");
  run->callback([&action, opt] {
    action = [opt]() -> int {
      return rnsim::planBackend(opt->plan) == rnsim::Backend::Spatial ? runPlan<SpatialRun>(*opt) : runPlan<PlanarRun>(*opt);
    };
  });
}

}  // namespace rnsim_cli
