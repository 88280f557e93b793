// dvlc: the operator's and developer's command.
#include "tools/dvlc/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"dvlc: heterogeneous robot teams that carry out plain-language missions"};
  app.require_subcommand(1);
  int exit_code = 0;
  dvlc::tools::add_run_command(app, exit_code);
  dvlc::tools::add_demo_command(app, exit_code);
  dvlc::tools::add_vlm_serve_command(app, exit_code);
  dvlc::tools::add_bench_command(app, exit_code);
  dvlc::tools::add_launch_command(app, exit_code);
  dvlc::tools::add_mission_command(app, exit_code);
  dvlc::tools::add_status_command(app, exit_code);
  dvlc::tools::add_faults_command(app, exit_code);
  CLI11_PARSE(app, argc, argv);
  return exit_code;
}
