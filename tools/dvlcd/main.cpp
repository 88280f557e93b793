// dvlcd: the robot daemon.
//   dvlcd --check-config ROBOT.yaml   validate, print a summary or every error (file:line: field: message)
//   dvlcd --config ROBOT.yaml         run: lifecycle, systemd notify/watchdog, state, signals
// The wiring of the agent, the team link and the HAL goes into the hooks
// below (skeleton for now: the lifecycle and the state round trip only).
#include <CLI/CLI.hpp>
#include <iostream>
#include <spdlog/spdlog.h>

#include "drivers/can/steady_clock.hpp"
#include "onboard/daemon/daemon_shell.hpp"
#include "onboard/daemon/robot_config.hpp"

using namespace dvlc;

namespace {

constexpr int kExitConfig = 78;  // EX_CONFIG: the unit's RestartPreventExitStatus

int check_config(const std::string& file) {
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
  const onboard::AgentConfig agent = onboard::to_agent_config(cfg, r.team);
  (void)agent;  // handed to the agent once it is wired

  drivers::SteadyClock clock;
  onboard::DaemonShellOptions opt;
  opt.name = cfg.name;
  opt.state_dir = cfg.state_dir;
  opt.run_for = hal::from_seconds(run_for_s);

  // Skeleton state: the history is carried over restarts with a start count.
  nlohmann::json history = nlohmann::json::object({{"robot", cfg.id}, {"starts", 0}, {"entries", nlohmann::json::array()}});
  std::vector<uint8_t> map;

  onboard::DaemonHooks hooks;
  hooks.configure = [] { return drivers::SetupStatus::success(); };  // TODO(wiring): HAL, buses, sensors, team link
  hooks.activate = [] { return drivers::SetupStatus::success(); };   // TODO(wiring): enable the drives
  hooks.quick_stop = [] {};                                          // TODO(wiring): CanActuators quick stop
  hooks.restore_state = [&](const std::optional<nlohmann::json>& h, const std::optional<std::vector<uint8_t>>& m) {
    if (h && h->is_object()) history = *h;
    if (m) map = *m;
  };
  hooks.save_state = [&](onboard::StateStore& store) {
    history["starts"] = history.value("starts", 0) + 1;
    if (auto st = store.save_history(history); !st) spdlog::error("{}", st.message);
    if (auto st = store.save_map(map); !st) spdlog::error("{}", st.message);
  };
  hooks.status = [] { return std::string("active"); };
  onboard::DaemonShell shell(opt, hooks, clock);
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
