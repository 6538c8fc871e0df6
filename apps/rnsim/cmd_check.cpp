// `rnsim check PLAN.yaml`: validate only.
#include <memory>

#include "commands.hpp"
#include "rnsim/io/plan.hpp"
#include "rnsim/io/spatial_plan.hpp"

namespace rnsim_cli {

void setupCheck(CLI::App& app, std::function<int()>& action) {
  auto plan_path = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("check", "Validate a plan (keys, values, URDF, reachability) without simulating");
  c->add_option("plan", *plan_path, "Phase plan (YAML)")->required();
  c->callback([&action, plan_path] {
    action = [plan_path]() -> int {
      if (rnsim::planBackend(*plan_path) == rnsim::Backend::Spatial) {
        const rnsim::spatial::Plan plan = rnsim::spatial::loadPlan(*plan_path);
        for (const std::string& w : plan.warnings) std::cerr << "rnsim: warning: " << w << "\n";
        double total = 0;
        for (const auto& p : plan.phases) total += p.duration;
        std::cout << *plan_path << ": ok: plan '" << plan.name << "', spatial robot '" << plan.model.name << "' ("
                  << plan.model.nj() << " joints, " << plan.model.nw() << " wheels), " << plan.phases.size() << " phases, "
                  << total << " s, " << rnsim::spatial::formulationName(plan.options.formulation) << " formulation\n";
        for (const std::string& n : plan.notes) std::cout << "  note: " << n << "\n";
        for (const auto& p : plan.phases)
          std::cout << "  " << p.name << ": " << p.controllerName() << ", " << p.duration << " s"
                    << (p.payload.frame >= 0 ? ", payload " + std::to_string(p.payload.mass) + " kg" : "") << "\n";
        return kOk;
      }
      const rnsim::Plan plan = rnsim::loadPlan(*plan_path);
      for (const std::string& w : plan.warnings) std::cerr << "rnsim: warning: " << w << "\n";
      double total = 0;
      for (const auto& p : plan.phases) total += p.duration;
      std::cout << *plan_path << ": ok: plan '" << plan.name << "', robot '" << plan.model.name << "' ("
                << plan.model.nj() << " joints), " << plan.phases.size() << " phases, " << total << " s, "
                << rnsim::simModeName(plan.options.mode) << " mode, " << plan.warnings.size() << " warning(s)\n";
      for (const std::string& n : plan.notes) std::cout << "  note: " << n << "\n";
      for (const auto& p : plan.phases)
        std::cout << "  " << p.name << ": " << (p.law ? p.law->kind() : std::string("torque")) << ", " << p.duration
                  << " s" << (p.wheel ? ", wheel" : "") << (p.payload_mass ? ", payload " + std::to_string(p.payload_mass) + " kg" : "")
                  << "\n";
      return kOk;
    };
  });
}

}  // namespace rnsim_cli
