#pragma once
// The team file (config/team.yaml): every robot's description, functions and
// body parameters. Errors name the file, line and field.
#include <string>
#include <vector>

#include "onboard/reasoning/contracts.hpp"

namespace dvlc::onboard {

struct TeamMember {
  RobotDescription description;
  double max_speed = 1.0;
  double max_accel = 1.0;
  double radius = 0.3;
  double altitude = 0.0;  // flying height; 0 for ground robots
};

struct TeamConfig {
  int leader = 0;
  std::vector<TeamMember> robots;
  std::string file;
  std::string fleet_key_file;  // "" = team messages not authenticated (onboard/team/authenticated_team_link.hpp)
  std::vector<RobotDescription> descriptions() const;
  const TeamMember* find(int id) const;
};

struct TeamConfigResult {
  TeamConfig team;
  std::vector<std::string> errors;  // "file:line: field: message"
  bool ok() const { return errors.empty(); }
};

TeamConfigResult load_team_config(const std::string& path);
TeamConfigResult parse_team_config(const std::string& yaml_text, const std::string& file);
// ./config/team.yaml, or the installed copy next to the executable.
std::string default_team_file();

}  // namespace dvlc::onboard
