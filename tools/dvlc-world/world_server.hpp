#pragma once
// dvlc-world run: the simulated world for separate daemons (dvlcd, hal: sim).
// Lockstep over the simulator link (sim_hal/server/sim_link.hpp): at each
// control period the world sends every connected robot its body state, the
// LiDAR sweep and camera frames that are due, then the tick; it steps once
// every live robot has acked (commands precede the ack), at most `speed`
// times real time. A robot that has not acked within ack_timeout (wall) is
// presumed dead: its body holds still and the world goes on; it is live
// again when it acks a tick or says hello (restart). The manipulator's base
// and arm are simulated CiA 402 drives on its UDP CAN bus (the robot YAML's
// can.bus), stepped with the world. The mission ends when every live robot
// is done (termination declared) or at the budget; report.json then.
#include <optional>
#include <string>
#include <vector>

#include "sim_hal/server/sim_link.hpp"

namespace dvlc::tools {

struct WorldServerOptions {
  std::string scenario;                   // name or file
  std::string team_file;                  // "" = config/team.yaml
  std::vector<std::string> robot_configs; // robot YAMLs (their can: buses get simulated drives)
  uint64_t seed = 1;
  double speed = 1.0;                     // at most this times real time; 0 = unpaced
  std::optional<double> budget_s;         // default: the scenario's
  double control_period_s = 0.1;
  // Wall seconds without an ack before a robot is presumed dead: 3 s, the
  // same bound as the team link's "a dead teammate is noticed within 3 s"
  // (a daemon slowed by load is not dropped by the world before its
  // teammates would drop it); --ack-timeout to change it.
  double ack_timeout_s = 3.0;
  double connect_timeout_s = 60.0;        // wall: every robot's hello before the first tick
  std::string out_dir;                    // report.json, report.md; "" = none
  sim::SimLinkConfig link;
  bool progress = true;
  std::string drive_trace;                // "" = off; else a JSON line per tick per CAN robot (drive_trace.hpp)
};

// Runs the mission; 0 when a report was written (whatever its success), 1
// on a set-up error (printed), 2 when no robot connected.
int run_world_server(const WorldServerOptions& opt);

}  // namespace dvlc::tools
