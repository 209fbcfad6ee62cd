// propopt analyze: placeholder registration until the issue that owns this subcommand lands.
#include "commands.hpp"
#include "errors.hpp"

namespace propopt {

void register_analyze_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("analyze", "(not built yet)");
  cmd->callback([] { throw InputError("propopt analyze is not built yet"); });
}

}  // namespace propopt
