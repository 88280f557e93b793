// The fleet key in the configuration: `fleet_key_file` in the team file
// (relative to it) and `team.fleet_key_file` in a robot YAML (overrides the
// team file's); a key file others can read is an error with file:line, and
// the key never shows in any message.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "onboard/daemon/robot_config.hpp"
#include "onboard/daemon/team_config.hpp"

using namespace dvlc::onboard;
namespace fs = std::filesystem;

namespace {

const std::string kSecret = "00112233445566778899aabbccddeeff00112233445566778899aabbccddeeff";

struct Dir {
  fs::path path = fs::temp_directory_path() / ("dvlc_fleet_key_cfg_" + std::to_string(::getpid()));
  Dir() {
    fs::create_directories(path);
    std::ifstream in(std::string(DVLC_SOURCE_DIR) + "/config/team.yaml");
    std::string team((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(path / "team.yaml") << "fleet_key_file: keys/fleet.key\n" << team;
    fs::create_directories(path / "keys");
    write_key("keys/fleet.key", 0600);
    write_key("robot.key", 0600);
  }
  ~Dir() { fs::remove_all(path); }
  void write_key(const std::string& name, mode_t mode) {
    std::ofstream(path / name) << kSecret << "\n";
    ::chmod((path / name).c_str(), mode);
  }
  std::string robot_yaml(const std::string& team_extra) const {
    return "id: 0\nhal: sim\nteam: {file: team.yaml" + team_extra + "}\nsim: {dds_domain: 1}\nstate_dir: " +
           (path / "state").string() + "\nprompts_dir: " + DVLC_SOURCE_DIR + "/prompts\n";
  }
};

std::string all(const std::vector<std::string>& errors) {
  std::string s;
  for (const auto& e : errors) s += e + "\n";
  return s;
}

}  // namespace

TEST(FleetKeyConfig, TeamFileKeyIsResolvedAndChecked) {
  Dir d;
  auto r = load_team_config((d.path / "team.yaml").string());
  ASSERT_TRUE(r.ok()) << all(r.errors);
  EXPECT_EQ(r.team.fleet_key_file, (d.path / "keys/fleet.key").string());

  d.write_key("keys/fleet.key", 0644);
  r = load_team_config((d.path / "team.yaml").string());
  ASSERT_FALSE(r.ok());
  const std::string e = all(r.errors);
  EXPECT_NE(e.find((d.path / "team.yaml").string() + ":1: fleet_key_file: "), std::string::npos) << e;
  EXPECT_NE(e.find("group/other permissions (mode 0644)"), std::string::npos) << e;
  EXPECT_EQ(e.find(kSecret.substr(0, 12)), std::string::npos) << "the key must not show";
}

TEST(FleetKeyConfig, RobotYamlInheritsOrOverridesTheTeamFilesKey) {
  Dir d;
  RobotConfigOptions opt;
  opt.require_environment = false;
  const std::string file = (d.path / "robot.yaml").string();
  auto r = parse_robot_config(d.robot_yaml(""), file, opt);
  ASSERT_TRUE(r.ok()) << all(r.errors);
  EXPECT_EQ(r.config.team.fleet_key_file, (d.path / "keys/fleet.key").string());

  r = parse_robot_config(d.robot_yaml(", fleet_key_file: robot.key"), file, opt);
  ASSERT_TRUE(r.ok()) << all(r.errors);
  EXPECT_EQ(r.config.team.fleet_key_file, (d.path / "robot.key").string());

  d.write_key("robot.key", 0640);
  r = parse_robot_config(d.robot_yaml(", fleet_key_file: robot.key"), file, opt);
  ASSERT_FALSE(r.ok());
  const std::string e = all(r.errors);
  EXPECT_NE(e.find("team.fleet_key_file: fleet key file"), std::string::npos) << e;
  EXPECT_NE(e.find("chmod 600"), std::string::npos) << e;
  EXPECT_EQ(e.find(kSecret.substr(0, 12)), std::string::npos);

  r = parse_robot_config(d.robot_yaml(", fleet_key_file: missing.key"), file, opt);
  EXPECT_FALSE(r.ok());
}
