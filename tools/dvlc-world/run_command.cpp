// dvlc-world --scenario NAME|FILE [--seed N] [--speed X] [--out DIR]: the
// world server for separate daemons (world_server.hpp).
#include <cstdlib>

#include "tools/dvlc-world/commands.hpp"
#include "tools/dvlc-world/world_server.hpp"

namespace dvlc::tools {

void add_world_server_options(CLI::App& app, WorldServerOptions& o) {
  app.add_option("--scenario", o.scenario, "run the world: a scenario name (config/scenarios/NAME.yaml) or file");
  app.add_option("--seed", o.seed, "world seed (sensor noise)");
  app.add_option("--speed", o.speed, "at most this many times real time (0 = as fast as the daemons go)");
  app.add_option("--out", o.out_dir, "folder for report.json and report.md");
  app.add_option("--budget", o.budget_s, "mission budget in sim seconds (default: the scenario's)");
  app.add_option("--team", o.team_file, "team file (default config/team.yaml)");
  app.add_option("--robot-config", o.robot_configs, "robot YAML whose can: bus gets simulated drives (repeat)");
  app.add_option("--sim-domain", o.link.domain_id, "DDS domain of the simulator link");
  app.add_option("--cyclonedds", o.link.cyclone_config, "Cyclone DDS XML (default $CYCLONEDDS_URI)");
  app.add_option("--ack-timeout", o.ack_timeout_s, "wall seconds before a silent robot is presumed dead (default 3)");
  app.add_option("--connect-timeout", o.connect_timeout_s, "wall seconds to wait for every robot at the start");
  app.add_option("--control-period", o.control_period_s, "sim seconds per lockstep tick");
  app.add_flag("!--no-progress", o.progress, "no progress line on stderr");
  app.add_option("--drive-trace", o.drive_trace, "write the simulated wheel drives' state each tick (JSON lines) to FILE");
}

int run_world_server_command(const WorldServerOptions& o) { return run_world_server(o); }

}  // namespace dvlc::tools
