// dvlc launch --scenario NAME --out DIR: dvlc-world and one dvlcd per robot
// as separate processes (launch_plan.hpp), the mission sent over the team
// link, the end awaited, report.json collected, everything stopped
// (SIGTERM, then SIGKILL; Ctrl-C too).
#include <fmt/format.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "drivers/can/steady_clock.hpp"
#include "tools/dvlc/commands.hpp"
#include "tools/dvlc/launch_plan.hpp"
#include "tools/dvlc/fleet_operator_link.hpp"
#include "tools/dvlc/process_group.hpp"
#include "tools/dvlcd/operator_team_link.hpp"

namespace dvlc::tools {

namespace fs = std::filesystem;

namespace {

std::atomic<int> g_signal{0};
void on_signal(int s) { g_signal = s; }

bool file_has(const std::string& file, const std::string& needle) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.find(needle) != std::string::npos) return true;
  return false;
}

std::string quoted(const std::vector<std::string>& argv) {
  std::string s;
  for (const auto& a : argv) s += (s.empty() ? "" : " ") + a;
  return s;
}

int launch(const LaunchOptions& o, bool prepare_only) {
  LaunchPlan plan;
  try {
    plan = make_launch_plan(o);
  } catch (const std::exception& e) {
    std::cerr << "dvlc launch: " << e.what() << "\n";
    return 2;
  }
  if (prepare_only) {
    std::cout << "world: " << quoted(plan.world_argv) << "\n";
    for (const auto& r : plan.robots) std::cout << "robot " << r.id << ": " << quoted(r.argv) << "\n";
    return 0;
  }
  fs::remove(fs::path(o.out_dir) / "report.json");
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr);

  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  ProcessGroup procs;
  std::string err;
  const pid_t world = procs.spawn("dvlc-world", plan.world_argv, plan.world_log, &err);
  if (world < 0) {
    std::cerr << "dvlc launch: " << err << "\n";
    return 1;
  }
  std::vector<pid_t> daemons;
  for (const auto& r : plan.robots) {
    const pid_t pid = procs.spawn(r.name, r.argv, r.log, &err);
    if (pid < 0) {
      std::cerr << "dvlc launch: " << err << "\n";
      return 1;
    }
    daemons.push_back(pid);
  }
  std::cout << fmt::format("dvlc launch: {} with {} robots (world pid {}, logs in {})\n", plan.scenario.name,
                           plan.robots.size(), world, o.out_dir);
  std::cout.flush();

  int rc = 1;
  auto stop = [&](const char* why) {
    std::cout << fmt::format("dvlc launch: stopping everything ({})\n", why);
    std::cout.flush();
    for (pid_t d : daemons) procs.stop(d, std::chrono::seconds(8));
    procs.stop_all(std::chrono::seconds(5));
  };
  // The world runs once every robot said hello; then the mission.
  while (!g_signal && procs.running(world) && !file_has(plan.world_log, "dvlc-world: running") && elapsed() < 120)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  if (g_signal || !procs.running(world) || elapsed() >= 120) {
    std::cerr << "dvlc launch: the world did not start (see " << plan.world_log << ")\n";
    stop(g_signal ? "signal" : "world did not start");
    return g_signal ? 130 : 1;
  }
  std::unique_ptr<FleetOperatorLink> op;  // sealed when the team file names a fleet key
  try {
    op = FleetOperatorLink::open({o.team_domain, plan.cyclonedds, o.team_file}, kOperatorId);
  } catch (const std::exception& e) {
    std::cerr << "dvlc launch: " << e.what() << "\n";
    stop("no operator link");
    return 1;
  }
  const int alive = send_mission(*op, plan.instruction, plan.leader, static_cast<int>(plan.robots.size()),
                                 std::chrono::seconds(30));
  std::cout << fmt::format("dvlc launch: mission sent to {} robots at {:.1f} s: \"{}\"\n", alive, elapsed(),
                           plan.instruction);
  std::cout.flush();
  const double budget = o.budget_s > 0 ? o.budget_s : plan.scenario.mission.budget_s;
  const double wall_limit = 120 + budget / std::max(0.05, o.speed) * 3;
  while (!g_signal && procs.running(world) && elapsed() < wall_limit) {
    while (op->team().receive()) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (g_signal) {
    stop("signal");
    return 130;
  }
  if (procs.running(world)) {
    std::cerr << "dvlc launch: the world did not end within " << wall_limit << " s\n";
    stop("timeout");
    return 1;
  }
  op.reset();
  stop("mission over");
  const fs::path report = fs::path(o.out_dir) / "report.json";
  if (!fs::exists(report)) {
    std::cerr << "dvlc launch: no report (world exit " << procs.exit_code(world) << ", see " << plan.world_log << ")\n";
    return 1;
  }
  const auto r = nlohmann::json::parse(std::ifstream(report));
  const double sim_s = r.value("sim_time_s", 0.0);
  std::cout << fmt::format("dvlc launch: success={} completion_time_s={} sim {:.1f} s, wall {:.1f} s\n",
                           r["success"].get<bool>(), r["completion_time_s"].dump(), sim_s, elapsed());
  for (const auto& [id, b] : r["bytes_sent"].items())
    std::cout << fmt::format("  robot {}: team bytes sent {} ({:.0f} B/s of sim time), steps {}\n", id,
                             b.get<uint64_t>(), b.get<double>() / std::max(1e-9, sim_s), r["steps"].value(id, 0));
  std::cout << "dvlc launch: report " << report.string() << "\n";
  rc = r["success"].get<bool>() ? 0 : 1;
  return rc;
}

}  // namespace

void add_launch_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("launch", "run a mission with dvlc-world and one dvlcd per robot as separate processes");
  auto o = std::make_shared<LaunchOptions>();
  auto prepare = std::make_shared<bool>(false);
  cmd->add_option("--scenario", o->scenario, "scenario name or file")->required();
  cmd->add_option("--out", o->out_dir, "output folder (robot configs, logs, report.json)")->required();
  cmd->add_option("--seed", o->seed, "world seed");
  cmd->add_option("--speed", o->speed, "at most this many times real time");
  cmd->add_option("--budget", o->budget_s, "mission budget (sim s; default: the scenario's)");
  cmd->add_option("--team-domain", o->team_domain, "DDS domain of the team link");
  cmd->add_option("--sim-domain", o->sim_domain, "DDS domain of the simulator link");
  cmd->add_option("--cyclonedds", o->cyclonedds, "Cyclone DDS XML (default config/cyclonedds.xml)");
  cmd->add_option("--team", o->team_file, "team file (default config/team.yaml)");
  cmd->add_option("--bin-dir", o->bin_dir, "folder of dvlc-world and dvlcd (default: next to dvlc)");
  cmd->add_option("--robot-config", o->robot_configs, "use these robot YAMLs instead of generated ones (repeat)");
  cmd->add_option("--reasoning-latency", o->reasoning_latency_s, "built-in reasoner's modelled latency (sim s)");
  cmd->add_option("--ack-timeout", o->world_ack_timeout_s,
                  "wall seconds without a daemon's ack before the world presumes it dead (default 3, the team's liveliness bound)");
  cmd->add_flag("--no-can", o->no_can, "the manipulator's base and arm over the simulator link, not the UDP CAN bus");
  cmd->add_flag("--prepare-only", *prepare, "write the robot configs and print the command lines, start nothing");
  cmd->callback([o, prepare, &exit_code] { exit_code = launch(*o, *prepare); });
}

}  // namespace dvlc::tools
