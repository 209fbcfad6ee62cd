// propopt reproduce: placeholder registration until the issue that owns this subcommand lands.
#include "commands.hpp"
#include "errors.hpp"

namespace propopt {

void register_reproduce_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("reproduce", "(not built yet)");
  cmd->callback([] { throw InputError("propopt reproduce is not built yet"); });
}

}  // namespace propopt
