// `rnsim run PLAN.yaml`: simulate, write the CSV, print the per-phase report.
#include <memory>

#include "commands.hpp"
#include "rnsim/io/output.hpp"
#include "rnsim/io/plan.hpp"
#include "rnsim/io/spatial_plan.hpp"

namespace rnsim_cli {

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
      if (rnsim::planBackend(opt->plan) == rnsim::Backend::Spatial) return runSpatialPlan(*opt);
      rnsim::Plan plan = rnsim::loadPlan(opt->plan);
      if (!opt->mode.empty()) rnsim::overrideSimMode(plan, rnsim::simModeFromName(opt->mode), "--mode");
      for (const std::string& w : plan.warnings) std::cerr << "rnsim: warning: " << w << "\n";
      for (const std::string& n : plan.notes) std::cerr << "rnsim: note: " << n << "\n";
      rnsim::protectInput(opt->plan);  // no output may replace an input of the run
      rnsim::protectInput(plan.urdf_path);
      const std::string csv_path = opt->csv.empty() ? plan.defaultCsvPath() : opt->csv;
      std::unique_ptr<TrajectoryFile<rnsim::TrajectoryColumns, rnsim::CsvWriter>> csv;
      if (!opt->no_csv) csv = std::make_unique<TrajectoryFile<rnsim::TrajectoryColumns, rnsim::CsvWriter>>(csv_path, plan.model, plan.phases);
      std::unique_ptr<rnsim::AtomicFile> json_file;
      if (!opt->json.empty()) json_file = std::make_unique<rnsim::AtomicFile>(opt->json);
      rnsim::Simulator sim(plan.model, plan.options);
      const rnsim::SimResult res = sim.run(plan.theta0, plan.dtheta0, plan.phases, [&](const rnsim::Sample& s) {
        if (csv) csv->write(s);
      });
      if (csv) csv->commit();
      if (json_file) {
        json_file->write(rnsim::reportJson(plan, res, opt->no_csv ? "" : csv_path));
        json_file->commit();
      }
      if (!opt->quiet) {  // to stderr when an output goes to standard output
        std::ostream& rep = (csv && csv_path == "-") || opt->json == "-" ? std::cerr : std::cout;
        rep << rnsim::formatReport(plan, res);
        if (csv) rep << csv->summary() << "\n";
        if (json_file) rep << "json: " << opt->json << "\n";
      }
      bool failed = !res.constraints_ok();
      for (const auto& p : res.phases) failed = failed || (p.has_goal && !p.goal_met);
      if (failed && opt->strict) {
        std::cerr << "rnsim: task failed (--strict): a constraint was violated or a goal missed\n";
        return kTaskFailed;
      }
      return kOk;
    };
  });
}

}  // namespace rnsim_cli
