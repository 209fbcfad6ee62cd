// propopt optimize: placeholder registration until the issue that owns this subcommand lands.
#include "commands.hpp"
#include "errors.hpp"

namespace propopt {

void register_optimize_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("optimize", "(not built yet)");
  cmd->callback([] { throw InputError("propopt optimize is not built yet"); });
}

}  // namespace propopt
