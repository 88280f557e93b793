// dvlc mission "INSTRUCTION": sends a mission to a running team over the team
// link (as the operator, kOperatorId); the leader passes it on. With a fleet
// key (--fleet-key, else the team file's fleet_key_file) the mission is sealed
// at the team's clock (tools/dvlc/fleet_operator_link.hpp), as authenticated
// daemons require.
#include <fmt/format.h>

#include <iostream>
#include <thread>

#include "tools/dvlc/commands.hpp"
#include "tools/dvlc/fleet_operator_link.hpp"
#include "tools/dvlcd/operator_team_link.hpp"

namespace dvlc::tools {

void add_mission_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("mission", "send a mission to a running team");
  auto o = std::make_shared<OperatorLinkOptions>();
  auto instruction = std::make_shared<std::string>();
  auto wait_s = std::make_shared<double>(10.0);
  auto robots = std::make_shared<int>(0);
  cmd->add_option("instruction", *instruction, "the instruction, in plain language")->required();
  cmd->add_option("--team-domain", o->domain, "DDS domain of the team link");
  cmd->add_option("--cyclonedds", o->cyclonedds, "Cyclone DDS XML (default config/cyclonedds.xml)");
  cmd->add_option("--team", o->team_file, "team file (default config/team.yaml)");
  cmd->add_option("--wait", *wait_s, "seconds to wait for the robots to be seen");
  cmd->add_option("--robots", *robots, "robots to wait for (default: the whole team)");
  cmd->add_option("--fleet-key", o->fleet_key,
                  "fleet key file (hex, mode 600) of an authenticated team (default: the team file's fleet_key_file)");
  cmd->callback([=, &exit_code] {
    try {
      std::vector<int> ids;
      int leader = 0;
      auto link = FleetOperatorLink::open(*o, kOperatorId, &ids, &leader);
      const int want = *robots > 0 ? *robots : static_cast<int>(ids.size());
      const int alive = send_mission(*link, *instruction, leader, want,
                                     std::chrono::milliseconds(static_cast<int>(*wait_s * 1000)));
      // Reliable delivery takes a few round trips before the writer goes.
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
      while (std::chrono::steady_clock::now() < until) {
        while (link->team().receive()) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      std::cout << fmt::format("dvlc mission: sent to {} of {} robots (leader {}): \"{}\"\n", alive, ids.size(), leader,
                               *instruction);
      std::cout << "dvlc mission: " << link->auth_summary() << "\n";
      exit_code = alive > 0 ? 0 : 1;
      if (link->authenticated() && !link->synced()) {
        std::cerr << "dvlc mission: no message of the team opened with this fleet key, so the mission was sealed on "
                     "this machine's clock and the robots will most likely reject it (wrong key, or no robot "
                     "running?)\n";
        exit_code = 1;
      }
    } catch (const std::exception& e) {
      std::cerr << "dvlc mission: " << e.what() << "\n";
      exit_code = 2;
    }
  });
}

}  // namespace dvlc::tools
