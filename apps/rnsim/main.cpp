// rnsim: reactionless control of free-floating space robots, from the command line.
#include <cstring>
#include <vector>

#include "commands.hpp"
#include "rnsim/control/registry.hpp"
#include "rnsim/version.hpp"

int main(int argc, char** argv) {
  // `rnsim PLAN.yaml [options]` is short for `rnsim run PLAN.yaml [options]`.
  std::vector<char*> args(argv, argv + argc);
  static char run[] = "run";
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] == '-') continue;
    if (std::strcmp(argv[i], "run") && std::strcmp(argv[i], "check") && std::strcmp(argv[i], "model") &&
        std::strcmp(argv[i], "sweep") && std::strcmp(argv[i], "sweep-merge") &&
        std::strcmp(argv[i], "controllers"))
      args.insert(args.begin() + 1, run);
    break;
  }
  CLI::App app{
      "rnsim " RNSIM_VERSION_STRING
      ": reactionless control of a free-floating space robot.\n"
      "Simulates a phase plan (YAML) on a planar robot (URDF) and writes the trajectory CSV\n"
      "and a per-phase report. Spatial robots (6-DOF base; a URDF that leaves the xy plane, or\n"
      "model.backend: spatial) run torque-driven plans (docs/spatial.md).\n\n"
      "  rnsim PLAN.yaml [options]     same as: rnsim run PLAN.yaml [options]\n"
      "  rnsim check PLAN.yaml         validate a plan without simulating\n"
      "  rnsim model ROBOT.urdf        print the parsed robot (planar or spatial)\n"
      "  rnsim sweep SWEEP.yaml        many PTP cases in parallel (accessible-area sweeps)\n"
      "  rnsim sweep-merge -o OUT SHARDS...   join sweep shards\n"
      "  rnsim controllers             the controllers a plan can use, with their keys\n\n"
      "Exit codes: 0 ok, 2 usage, 3 invalid input (plan/URDF), 4 simulation failed (CVODE or\n"
      "controller), 5 task constraint violated or goal missed (with --strict), 6 output not writable.",
      "rnsim"};
  app.set_version_flag("-V,--version", "rnsim " RNSIM_VERSION_STRING);
  app.require_subcommand(1);
  std::string names;
  for (const std::string& n : rnsim::controllerNames()) names += (names.empty() ? "" : ", ") + n;
  app.footer("Controllers: " + names + " (rnsim controllers lists their keys).\nPlan keys: docs/plan.md. Units: SI; "
             "angles in degrees in plans and CSV (metres for prismatic joints).");
  std::function<int()> action;
  rnsim_cli::setupRun(app, action);
  rnsim_cli::setupCheck(app, action);
  rnsim_cli::setupModel(app, action);
  rnsim_cli::setupSweep(app, action);
  rnsim_cli::setupControllers(app, action);
  try {
    app.parse(static_cast<int>(args.size()), args.data());
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "rnsim: usage error: " << e.what() << " (run 'rnsim --help')\n";
    return rnsim_cli::kUsage;
  }
  return rnsim_cli::guarded(action);
}
