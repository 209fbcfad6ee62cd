// propopt bem: placeholder registration until the issue that owns this subcommand lands.
#include "commands.hpp"
#include "errors.hpp"

namespace propopt {

void register_bem_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bem", "(not built yet)");
  cmd->callback([] { throw InputError("propopt bem is not built yet"); });
}

}  // namespace propopt
