// `rnsim controllers`: the controller registry (names, keys with types, defaults and
// units, goals), as docs/plan.md shows it.
#include "commands.hpp"
#include "rnsim/control/registry.hpp"

namespace rnsim_cli {

void setupControllers(CLI::App& app, std::function<int()>& action) {
  CLI::App* c = app.add_subcommand("controllers",
                                   "List the controllers a plan can use, with their keys (the registry; Markdown)");
  c->callback([&action] {
    action = []() -> int {
      std::cout << rnsim::controllerTableMarkdown();
      return kOk;
    };
  });
}

}  // namespace rnsim_cli
