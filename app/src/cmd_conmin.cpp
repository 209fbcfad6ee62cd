// propopt conmin: placeholder registration until the issue that owns this subcommand lands.
#include "commands.hpp"
#include "errors.hpp"

namespace propopt {

void register_conmin_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("conmin", "(not built yet)");
  cmd->callback([] { throw InputError("propopt conmin is not built yet"); });
}

}  // namespace propopt
