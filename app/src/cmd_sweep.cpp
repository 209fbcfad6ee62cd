// propopt sweep: placeholder registration until the issue that owns this subcommand lands.
#include "commands.hpp"
#include "errors.hpp"

namespace propopt {

void register_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "(not built yet)");
  cmd->callback([] { throw InputError("propopt sweep is not built yet"); });
}

}  // namespace propopt
