// dvlcd: the robot daemon.
//   dvlcd --check-config FILE         validate, print a summary or every error (file:line: field: message);
//                                     FILE is a robot YAML, or the team file or a scenario of config/
//                                     (told apart by their top-level keys)
//   dvlcd --config ROBOT.yaml         run: lifecycle, systemd notify/watchdog, state, signals
// The wiring (HAL, reasoner, team link, agent) is tools/dvlcd/robot_daemon.
#include <CLI/CLI.hpp>
#include <iostream>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include "drivers/can/steady_clock.hpp"
#include "onboard/daemon/daemon_shell.hpp"
#include "onboard/daemon/robot_config.hpp"
#include "onboard/daemon/team_config.hpp"
#include "sim_hal/world/scenario_loader.hpp"
#include "tools/dvlcd/robot_daemon.hpp"

using namespace dvlc;

namespace {

constexpr int kExitConfig = 78;  // EX_CONFIG: the unit's RestartPreventExitStatus

enum class ConfigKind { Robot, Team, Scenario };

// The three YAML files of config/ have disjoint top-level keys: a team file
// lists `robots`, a scenario has `walls` and a `mission` (and robots too), a
// robot file has none of them. A file that does not parse is checked as a robot file, whose loader
// reports the syntax error with its line.
ConfigKind config_kind(const std::string& file) {
  try {
    const YAML::Node root = YAML::LoadFile(file);
    if (root.IsMap()) {
      if (root["walls"] || root["mission"]) return ConfigKind::Scenario;
      if (root["robots"] && !root["hal"]) return ConfigKind::Team;
    }
  } catch (const YAML::Exception&) {
  }
  return ConfigKind::Robot;
}

int report(const std::string& file, const std::vector<std::string>& errors, const std::string& summary) {
  if (errors.empty()) {
    std::cout << file << ": ok: " << summary << "\n";
    return 0;
  }
  for (const auto& e : errors) std::cout << e << "\n";
  std::cout << file << ": " << errors.size() << " error" << (errors.size() == 1 ? "" : "s") << "\n";
  return 1;
}

int check_team(const std::string& file) {
  const auto r = onboard::load_team_config(file);
  return report(file, r.errors,
                "team file, " + std::to_string(r.team.robots.size()) + " robots, leader " + std::to_string(r.team.leader));
}

int check_scenario(const std::string& file) {
  const auto r = sim::load_scenario_file(file);
  std::vector<std::string> errors;
  for (const auto& e : r.errors) errors.push_back(e.str());
  return report(file, errors, "scenario '" + r.scenario.name + "'");
}

int check_config(const std::string& file) {
  switch (config_kind(file)) {
    case ConfigKind::Team: return check_team(file);
    case ConfigKind::Scenario: return check_scenario(file);
    case ConfigKind::Robot: break;
  }
  onboard::RobotConfigOptions opt;
  opt.require_environment = false;  // $CREDENTIALS_DIRECTORY exists only under systemd
  const auto r = onboard::load_robot_config(file, opt);
  for (const auto& n : r.notes) std::cerr << "note: " << n << "\n";
  if (!r.ok()) {
    for (const auto& e : r.errors) std::cout << e << "\n";
    std::cout << file << ": " << r.errors.size() << " error" << (r.errors.size() == 1 ? "" : "s") << "\n";
    return 1;
  }
  std::cout << file << ": ok: " << onboard::summary(r.config, r.team) << "\n";
  return 0;
}

int run(const std::string& file, double run_for_s) {
  const auto r = onboard::load_robot_config(file);
  if (!r.ok()) {
    for (const auto& e : r.errors) spdlog::error("{}", e);
    return kExitConfig;
  }
  const onboard::RobotConfig& cfg = r.config;
  spdlog::info("{}: {}", cfg.name, onboard::summary(cfg, r.team));

  drivers::SteadyClock clock;  // the shell's loop and watchdog (the agent runs on the HAL's clock)
  tools::RobotDaemon daemon(cfg, r.team);
  onboard::DaemonShellOptions opt;
  opt.name = cfg.name;
  opt.state_dir = cfg.state_dir;
  opt.run_for = hal::from_seconds(run_for_s);
  opt.control_period = daemon.control_period();
  onboard::DaemonShell shell(opt, daemon.hooks(), clock);
  return shell.run();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dvlcd: the dvlc robot daemon"};
  std::string check, config;
  double run_for = 0;
  app.add_option("--check-config", check, "validate a robot YAML and exit (0 = valid)");
  app.add_option("--config", config, "run with this robot YAML");
  app.add_option("--run-for", run_for, "stop by itself after this many seconds (tests)");
  CLI11_PARSE(app, argc, argv);
  if (!check.empty()) return check_config(check);
  if (config.empty()) {
    std::cerr << "dvlcd: give --config ROBOT.yaml or --check-config ROBOT.yaml\n" << app.help();
    return 2;
  }
  spdlog::set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] %v");
  return run(config, run_for);
}
