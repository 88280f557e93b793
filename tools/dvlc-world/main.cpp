// dvlc-world: the simulated world of dvlc.
//   dvlc-world --scenario NAME|FILE [--seed N] [--speed X] [--out DIR]   the world server (dvlcd, hal: sim)
//   dvlc-world check|generate|render ...
#include <cstdlib>
#include <iostream>

#include "tools/dvlc-world/commands.hpp"
#include "tools/dvlc-world/world_server.hpp"

int main(int argc, char** argv) {
  CLI::App app{"dvlc-world: the simulated world of dvlc"};
  app.require_subcommand(0, 1);
  int exit_code = 0;
  dvlc::tools::WorldServerOptions server;
  if (const char* uri = std::getenv("CYCLONEDDS_URI")) server.link.cyclone_config = uri;
  dvlc::tools::add_world_server_options(app, server);
  dvlc::tools::add_check_command(app, exit_code);
  dvlc::tools::add_generate_command(app, exit_code);
  dvlc::tools::add_render_command(app, exit_code);
  CLI11_PARSE(app, argc, argv);
  if (app.get_subcommands().empty()) {
    if (server.scenario.empty()) {
      std::cerr << "dvlc-world: give --scenario NAME|FILE or a sub-command\n" << app.help();
      return 2;
    }
    return dvlc::tools::run_world_server_command(server);
  }
  return exit_code;
}
