// propopt plate: placeholder registration until the issue that owns this subcommand lands.
#include "commands.hpp"
#include "errors.hpp"

namespace propopt {

void register_plate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("plate", "(not built yet)");
  cmd->callback([] { throw InputError("propopt plate is not built yet"); });
}

}  // namespace propopt
