// dvlc-world: the simulated world. `check`, `generate`, `render` here; the
// world server for separate daemons comes with the DDS issue.
#include "tools/dvlc-world/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"dvlc-world: the simulated world of dvlc"};
  app.require_subcommand(1);
  int exit_code = 0;
  dvlc::tools::add_check_command(app, exit_code);
  dvlc::tools::add_generate_command(app, exit_code);
  dvlc::tools::add_render_command(app, exit_code);
  CLI11_PARSE(app, argc, argv);
  return exit_code;
}
