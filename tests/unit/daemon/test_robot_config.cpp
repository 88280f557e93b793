// The robot YAML loader: one test per error class, the shipped examples, and
// the mapping to AgentConfig / CanConfig.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "onboard/daemon/config_reader.hpp"
#include "onboard/daemon/robot_config.hpp"
#include "onboard/daemon/robot_config_parts.hpp"

using namespace dvlc;
using namespace dvlc::onboard;
namespace fs = std::filesystem;

namespace {

const std::string kTeam = fs::absolute("config/team.yaml").string();
const std::string kPrompts = fs::absolute("prompts").string();
const fs::path kDir = fs::temp_directory_path() / ("dvlc_robot_cfg_" + std::to_string(::getpid()));
// The tests' folder goes with the process (destroyed before kDir, defined above).
struct RemoveAtExit {
  ~RemoveAtExit() {
    std::error_code ec;
    fs::remove_all(kDir, ec);
  }
} remove_at_exit;

std::string sim_drone(const std::string& extra = "", int id = 0) {
  return "id: " + std::to_string(id) + "\nhal: sim\nteam: {file: " + kTeam + ", dds_domain: 0}\nsim: {dds_domain: 1}\n" +
         "state_dir: " + (kDir / "state").string() + "\nprompts_dir: " + kPrompts + "\n" + extra;
}

const std::string kManipulatorCan = R"(can:
  bus: udp:239.0.0.9:20009
  base:
    left: {node: 1}
    right: {node: 2}
  arm:
    nodes: [11, 12, 13, 14, 15, 16]
)";

RobotConfigResult parse(const std::string& text, RobotConfigOptions opt = {}) {
  fs::create_directories(kDir);
  return parse_robot_config(text, (kDir / "robot.yaml").string(), opt);
}

// The one error whose text contains `needle` (and every error is file:line: field: message).
std::string find_error(const RobotConfigResult& r, const std::string& needle) {
  static const std::regex form(R"(^.+\.yaml:\d+: [^:]+: .+$)");
  std::string all;
  for (const auto& e : r.errors) {
    EXPECT_TRUE(std::regex_match(e, form)) << "not file:line: field: message: " << e;
    all += e + "\n";
    if (e.find(needle) != std::string::npos) return e;
  }
  ADD_FAILURE() << "no error containing '" << needle << "' in:\n" << all;
  return "";
}

int line_of(const std::string& e) {
  const auto a = e.find(".yaml:") + 6;
  return std::atoi(e.c_str() + a);
}

}  // namespace

TEST(RobotConfig, MinimalSimDroneIsValid) {
  const auto r = parse(sim_drone());
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.config.id, 0);
  EXPECT_EQ(r.config.name, "robot0");
  EXPECT_EQ(r.config.hal, HalBackend::Sim);
  EXPECT_EQ(r.team.robots.size(), 3u);
  EXPECT_EQ(r.config.limits.max_speed, 2.0);  // the team file's
  EXPECT_EQ(r.config.sensors.lidar.driver, LidarDriver::Sim);
}

TEST(RobotConfig, YamlSyntaxErrorHasItsLine) {
  const auto r = parse("id: 0\nhal: sim\nteam: {file: [unclosed\n");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.errors[0].find("robot.yaml:"), std::string::npos);
  EXPECT_GE(line_of(r.errors[0]), 3);
}

TEST(RobotConfig, UnknownKeysSuggestTheClosestOne) {
  auto r = parse(sim_drone("reasonr: {backend: builtin}\nagent:\n  candidates: {g_mni: 0.5}\n  perceptoin_period_s: 2\n"));
  auto e = find_error(r, "reasonr");
  EXPECT_NE(e.find("did you mean `reasoner`"), std::string::npos) << e;
  EXPECT_EQ(line_of(e), 7);
  e = find_error(r, "agent.candidates.g_mni");
  EXPECT_NE(e.find("did you mean `g_min`"), std::string::npos) << e;
  EXPECT_EQ(line_of(e), 9);
  e = find_error(r, "agent.perceptoin_period_s");
  EXPECT_NE(e.find("`perception_period_s`"), std::string::npos) << e;
  r = parse(sim_drone("sensors:\n  lidar: {drivr: vlp16}\n"));
  EXPECT_NE(find_error(r, "sensors.lidar.drivr").find("`driver`"), std::string::npos);
  r = parse(sim_drone(kManipulatorCan + "  extra: 1\n", 2));
  EXPECT_NE(find_error(r, "can.extra").find("valid keys: bus, master, base, arm"), std::string::npos);
}

TEST(RobotConfig, WrongTypesNameTheExpectedType) {
  auto r = parse(sim_drone("sensors:\n  lidar: {driver: vlp16, port: seventy}\n  cameras: {name: front}\n"
                           "reasoner: {structured_output: maybe}\n"));
  EXPECT_NE(find_error(r, "sensors.lidar.port").find("expected an integer in [1, 65535], got `seventy`"), std::string::npos);
  EXPECT_NE(find_error(r, "sensors.cameras").find("must be a list"), std::string::npos);
  EXPECT_NE(find_error(r, "reasoner.structured_output").find("expected true or false"), std::string::npos);
  r = parse("id: zero\nhal: sim\n");
  EXPECT_NE(find_error(r, "id: expected an integer").find("got `zero`"), std::string::npos);
  r = parse(sim_drone("agent:\n  candidates: {g_min: wide}\n  grid: 5\n"));
  EXPECT_NE(find_error(r, "agent.candidates.g_min").find("expected a number"), std::string::npos);
  EXPECT_NE(find_error(r, "agent.grid").find("must be a mapping"), std::string::npos);
}

TEST(RobotConfig, IdMustBeInTheTeam) {
  const auto r = parse(sim_drone("", 9));
  const auto e = find_error(r, "id: 9 is not a robot of the team file");
  EXPECT_NE(e.find("ids there: 0, 1, 2"), std::string::npos) << e;
  EXPECT_EQ(line_of(e), 1);
}

TEST(RobotConfig, MissingRequiredKeys) {
  const auto r = parse("name: x\n");
  find_error(r, "id: missing (required)");
  find_error(r, "hal: missing (required): one of sim, hardware");
}

// A section that is not in the file at all is reported at line 1 (there is
// no line of its own), never at line 0.
TEST(RobotConfig, MissingSectionsAreReportedAtTheTopOfTheFile) {
  std::string text = sim_drone();
  text.replace(text.find("hal: sim"), 8, "hal: hardware");
  const auto r = parse(text);
  const auto e = find_error(r, "sensors: missing");
  EXPECT_EQ(line_of(e), 1) << e;
  for (const auto& err : r.errors) EXPECT_EQ(err.find(".yaml:0:"), std::string::npos) << err;
}

// hal: sim takes sensor data from dvlc-world: a hardware driver there would be
// silently unused, so it is an error.
TEST(RobotConfig, HardwareSensorDriversNeedHalHardware) {
  const auto r = parse(sim_drone("sensors:\n  lidar: {driver: vlp16}\n  odometry: {source: udp}\n"));
  EXPECT_NE(find_error(r, "sensors.lidar.driver").find("vlp16 needs hal: hardware"), std::string::npos);
  EXPECT_NE(find_error(r, "sensors.odometry.source").find("udp needs hal: hardware"), std::string::npos);
}

TEST(RobotConfig, NodeIdsClashingOnABus) {
  std::string can = kManipulatorCan;
  can.replace(can.find("[11,"), 4, "[2, ");  // arm joint 0 takes the right wheel's node
  auto r = parse(sim_drone(can, 2));
  auto e = find_error(r, "can.arm.nodes[0]");
  EXPECT_NE(e.find("node id 2 is also used by can.base.right.node"), std::string::npos) << e;
  EXPECT_EQ(line_of(e), 13);
  // The master's id against a drive's.
  r = parse(sim_drone(kManipulatorCan + "  master: {node_id: 16}\n", 2));
  e = find_error(r, "can.arm.nodes[5]");
  EXPECT_NE(e.find("also used by can.master.node_id"), std::string::npos) << e;
}

TEST(RobotConfig, BusUrisThatCannotBeParsed) {
  EXPECT_EQ(check_can_bus_uri("socketcan:can0", true), "");
  EXPECT_EQ(check_can_bus_uri("udp:239.0.0.1:20000", false), "");
  EXPECT_NE(check_can_bus_uri("socketcan", true).find("cannot be parsed"), std::string::npos);
  EXPECT_NE(check_can_bus_uri("socketcan:", true).find("cannot be parsed"), std::string::npos);
  EXPECT_NE(check_can_bus_uri("socketcan:a_very_long_interface", true).find("15 characters"), std::string::npos);
  EXPECT_NE(check_can_bus_uri("udp:10.0.0.1:20000", false).find("not a multicast group"), std::string::npos);
  EXPECT_NE(check_can_bus_uri("udp:239.0.0.1:0", false).find("port"), std::string::npos);
  EXPECT_NE(check_can_bus_uri("udp:239.0.0.1", false).find("expected udp:"), std::string::npos);
  EXPECT_NE(check_can_bus_uri("udp:239.0.0.1:20000", true).find("hal: hardware needs socketcan"), std::string::npos);
  EXPECT_NE(check_can_bus_uri("memory:can0", false).find("only inside one process"), std::string::npos);
  EXPECT_NE(check_can_bus_uri("pcan:usb0", true).find("unknown scheme `pcan`"), std::string::npos);
  std::string can = kManipulatorCan;
  can.replace(can.find("udp:239.0.0.9:20009"), 19, "can0");
  const auto r = parse(sim_drone(can, 2));
  const auto e = find_error(r, "can.bus");
  EXPECT_NE(e.find("`can0` cannot be parsed: expected socketcan:IFNAME"), std::string::npos) << e;
  EXPECT_EQ(line_of(e), 8);
}

TEST(RobotConfig, SimManipulatorMayUseTheSimulatorLinkInsteadOfCan) {
  auto with_sim = [](const std::string& sim) {
    std::string y = sim_drone("", 2);
    y.replace(y.find("sim: {dds_domain: 1}"), 20, sim);
    return y;
  };
  EXPECT_TRUE(parse(with_sim("sim: {dds_domain: 1, actuators: link}")).ok());
  auto r = parse(with_sim("sim: {dds_domain: 1, actuators: can}"));
  find_error(r, "can: missing: a mobile manipulator");
  r = parse(with_sim("sim: {dds_domain: 1, actuators: wheels}"));
  EXPECT_NE(find_error(r, "sim.actuators").find("can (the simulated drives"), std::string::npos);
}

TEST(RobotConfig, CanValuesOutOfRange) {
  auto r = parse(sim_drone(kManipulatorCan + "  master: {node_id: 200}\n", 2));
  EXPECT_NE(find_error(r, "can.master.node_id").find("must be in [1, 127]"), std::string::npos);
  std::string can = kManipulatorCan;
  can.replace(can.find("left: {node: 1}"), 15, "left: {node: 1, gear_ratio: -3}");
  r = parse(sim_drone(can, 2));
  EXPECT_NE(find_error(r, "can.base.left.gear_ratio").find("(0, 10000]"), std::string::npos);
  r = parse(sim_drone(kManipulatorCan + "  extra_section: {}\n", 2));
  EXPECT_FALSE(r.ok());
  r = parse(sim_drone("can: {bus: 'udp:239.0.0.9:20009'}\n", 2));
  find_error(r, "can.base: missing: a mobile manipulator");
  r = parse(sim_drone("", 2));
  find_error(r, "can: missing: a mobile manipulator");
  r = parse(sim_drone(kManipulatorCan, 0));
  find_error(r, "a drone has no wheel or arm drives");
}

TEST(RobotConfig, LimitsOutOfRangeSayTheRange) {
  auto r = parse(sim_drone("limits: {max_speed: 3.5, max_yaw_rate: 9, geofence: [0, 0, 10]}\n"));
  auto e = find_error(r, "limits.max_speed");
  EXPECT_NE(e.find("3.5 is out of range: must be in (0, 2]"), std::string::npos) << e;
  EXPECT_NE(find_error(r, "limits.max_yaw_rate").find("(0, 6.3] rad/s"), std::string::npos);
  EXPECT_NE(find_error(r, "limits.geofence").find("[min_x, min_y, max_x, max_y]"), std::string::npos);
  r = parse(sim_drone("limits: {geofence: [5, 0, 4, 10]}\n"));
  find_error(r, "needs max_x >= min_x + 1");
  r = parse(sim_drone("agent:\n  candidates: {alpha: 1.0, n_rays: 4}\n  local: {max_speed: 1.8}\nlimits: {max_speed: 1.0}\n"));
  EXPECT_NE(find_error(r, "agent.candidates.alpha").find("must be in (0, 1)"), std::string::npos);
  EXPECT_NE(find_error(r, "agent.candidates.n_rays").find("must be in [8, 1440]"), std::string::npos);
  find_error(r, "agent.local.max_speed: exceeds limits.max_speed");
  r = parse(sim_drone("agent:\n  candidates: {g_min: 3.0, g_max: 2.0}\n"));
  find_error(r, "agent.candidates.g_min: must be below candidates.g_max");
}

TEST(RobotConfig, PromptsFolderMissing) {
  std::string text = sim_drone();
  text.replace(text.find(kPrompts), kPrompts.size(), "/nonexistent/prompts");
  auto r = parse(text);
  const auto e = find_error(r, "prompts_dir");
  EXPECT_NE(e.find("folder /nonexistent/prompts is missing"), std::string::npos) << e;
  // A folder that exists but lacks the prompt files.
  fs::create_directories(kDir / "empty_prompts");
  text = sim_drone();
  text.replace(text.find(kPrompts), kPrompts.size(), (kDir / "empty_prompts").string());
  r = parse(text);
  find_error(r, "prompts_dir");
}

TEST(RobotConfig, KeyFilePermissionsAndCredentialsDirectory) {
  const fs::path creds = kDir / "creds";
  fs::create_directories(creds);
  const fs::path key = creds / "vlm-key";
  std::ofstream(key) << "sk-test\n";
  ::chmod(key.c_str(), 0644);
  const std::string reasoner =
      "reasoner: {backend: http, base_url: 'http://127.0.0.1:8000/v1', model: m, api_key_file: "
      "'${CREDENTIALS_DIRECTORY}/vlm-key'}\n";
  ::setenv("CREDENTIALS_DIRECTORY", creds.c_str(), 1);
  auto r = parse(sim_drone(reasoner));
  const auto e = find_error(r, "reasoner.api_key_file");
  EXPECT_NE(e.find("group/other permissions (mode 0644): chmod 600"), std::string::npos) << e;
  ::chmod(key.c_str(), 0600);
  r = parse(sim_drone(reasoner));
  EXPECT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.config.reasoner.api_key_file, key.string());
  EXPECT_EQ(to_http_reasoner_config(r.config).api_key_file, key.string());
  ::unsetenv("CREDENTIALS_DIRECTORY");
  r = parse(sim_drone(reasoner));
  find_error(r, "environment variable CREDENTIALS_DIRECTORY is not set");
  RobotConfigOptions lenient;
  lenient.require_environment = false;
  r = parse(sim_drone(reasoner), lenient);
  EXPECT_TRUE(r.ok());
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("checked when the daemon starts"), std::string::npos);
}

TEST(RobotConfig, EnvironmentDefaults) {
  ::unsetenv("DVLC_TEST_UNSET");
  auto r = parse("id: 0\nhal: sim\nteam: {file: " + kTeam + "}\nprompts_dir: " + kPrompts +
                 "\nstate_dir: ${DVLC_TEST_UNSET:-" + kDir.string() + "/s}/drone0\n");
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.config.state_dir, kDir.string() + "/s/drone0");
}

TEST(RobotConfig, HardwareAndSimulationMismatches) {
  auto r = parse("id: 0\nhal: hardware\nteam: {file: " + kTeam + "}\nprompts_dir: " + kPrompts +
                 "\nsim: {dds_domain: 1}\nsensors:\n  lidar: {driver: sim}\n  cameras: [{name: front}]\n"
                 "  odometry: {source: sim}\n");
  find_error(r, "sim: only with hal: sim");
  find_error(r, "sensors.lidar.driver: sim needs hal: sim");
  find_error(r, "sensors.cameras[0]: hal: hardware needs `device: /dev/videoN`");
  find_error(r, "sensors.odometry.source: sim needs hal: sim");
  r = parse(sim_drone("sensors:\n  lidar: {driver: vlp16, port: 9870}\n  odometry: {source: udp, port: 9870}\n"));
  find_error(r, "each UDP input needs its own port");
  r = parse("id: 0\nhal: sim\nteam: {file: " + kTeam + ", dds_domain: 1}\nprompts_dir: " + kPrompts + "\n");
  find_error(r, "sim.dds_domain: 1 is also team.dds_domain");
  r = parse(sim_drone("sensors:\n  cameras:\n    - {name: a}\n    - {name: a}\n    - {name: b}\n    - {name: c}\n    - {name: d}\n"));
  find_error(r, "at most 4");
  find_error(r, "`a` is used by another camera");
}

TEST(RobotConfig, ReasonerBackends) {
  auto r = parse(sim_drone("reasoner: {backend: http}\n"));
  find_error(r, "reasoner.base_url: missing (required)");
  find_error(r, "reasoner.model: missing (required)");
  r = parse(sim_drone("reasoner: {backend: replay, replay_file: nope.jsonl}\n"));
  find_error(r, "nope.jsonl does not exist");
  r = parse(sim_drone("reasoner: {backend: gpt}\n"));
  find_error(r, "`gpt` is not valid: one of builtin, http, replay");
  r = parse(sim_drone("reasoner: {backend: http, base_url: 'http://h/v1', model: m, bbox_format: norm1000, "
                      "connect_timeout_ms: 9000, total_timeout_ms: 5000}\n"));
  find_error(r, "must not be shorter than connect_timeout_ms");
  r = parse(sim_drone("reasoner: {backend: http, base_url: 'http://h/v1', model: m, image_format: gif}\n"));
  find_error(r, "reasoner.image_format: `gif` is not valid: one of png, jpeg");
  r = parse(sim_drone("reasoner: {backend: http, base_url: 'http://h/v1', model: m, image_format: jpeg}\n"));
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(to_http_reasoner_config(r.config).image_format, ImageFormat::Jpeg);
}

TEST(RobotConfig, ToAgentConfig) {
  const auto r = parse(sim_drone("limits: {geofence: [0, 0, 24, 16], max_speed: 1.5, max_yaw_rate: 1.0}\n"
                                 "agent:\n  policy: greedy\n  perception_period_s: 2.5\n  max_history: 32\n"
                                 "  candidates: {g_min: 0.5, n_rays: 90}\n  astar: {unknown_is_free: false}\n"
                                 "  ablations: {text_only: true}\n"));
  ASSERT_TRUE(r.ok()) << r.errors.front();
  const AgentConfig a = to_agent_config(r.config, r.team);
  EXPECT_EQ(a.self.id, 0);
  EXPECT_EQ(a.self.robot_type, "drone");
  EXPECT_EQ(a.team.size(), 3u);
  EXPECT_EQ(a.policy, Policy::Greedy);
  EXPECT_EQ(a.perception_period_s, 2.5);
  EXPECT_EQ(a.max_history, 32);
  EXPECT_EQ(a.candidates.g_min, 0.5);
  EXPECT_EQ(a.candidates.n_rays, 90);
  EXPECT_EQ(a.candidates.g_max, CandidateConfig{}.g_max);
  EXPECT_FALSE(a.astar.unknown_is_free);
  EXPECT_TRUE(a.ablations.text_only);
  // From the team file, then capped by the limits.
  EXPECT_EQ(a.local.max_speed, 1.5);
  EXPECT_EQ(a.local.max_yaw_rate, 1.0);
  EXPECT_DOUBLE_EQ(a.astar.inflation_radius, 0.4);
  EXPECT_DOUBLE_EQ(a.mapper.max_z, 1.8);
  // The geofence, and a grid that covers it.
  EXPECT_EQ(a.geofence.max_x, 24.0);
  EXPECT_FALSE(a.geofence.contains({25, 5}));
  EXPECT_EQ(a.grid.origin_x, -2.0);
  EXPECT_EQ(a.grid.width, 280);
  EXPECT_EQ(a.grid.height, 200);
  EXPECT_EQ(a.mapper.voxel, a.grid.resolution);
}

TEST(RobotConfig, EffectiveCanConfigAppliesTheLimits) {
  const auto r = parse(sim_drone(kManipulatorCan + "limits: {max_speed: 0.5, max_yaw_rate: 0.7}\n", 2));
  ASSERT_TRUE(r.ok()) << r.errors.front();
  const auto can = effective_can_config(r.config);
  ASSERT_TRUE(can.base.has_value());
  ASSERT_TRUE(can.arm.has_value());
  EXPECT_EQ(can.bus_uri, "udp:239.0.0.9:20009");
  EXPECT_EQ(can.base->max_speed, 0.5);
  EXPECT_EQ(can.base->max_yaw_rate, 0.7);
  EXPECT_EQ(can.arm->joints[3].node, 14);
}

TEST(RobotConfig, ShippedExamplesAreValid) {
  int n = 0;
  const fs::path creds = kDir / "creds_ok";
  fs::create_directories(creds);
  std::ofstream(creds / "vlm-key") << "sk-test\n";
  ::chmod((creds / "vlm-key").c_str(), 0600);
  ::setenv("CREDENTIALS_DIRECTORY", creds.c_str(), 1);
  for (const auto& e : fs::directory_iterator("config/robots")) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    const auto r = load_robot_config(e.path().string());  // strict: as the daemon under systemd
    EXPECT_TRUE(r.ok()) << e.path() << ": " << (r.errors.empty() ? "" : r.errors.front());
    EXPECT_EQ(r.config.name + (r.config.hal == HalBackend::Sim ? "_sim" : "_hardware"), e.path().stem().string());
    EXPECT_FALSE(summary(r.config, r.team).empty());
    const auto a = to_agent_config(r.config, r.team);
    EXPECT_TRUE(a.geofence.contains({a.geofence.min_x + 0.5, a.geofence.min_y + 0.5}));
  }
  ::unsetenv("CREDENTIALS_DIRECTORY");
  EXPECT_GE(n, 5);
}

TEST(ConfigReader, ClosestKey) {
  EXPECT_EQ(closest_key("reasonr", {"reasoner", "sensors"}), "reasoner");
  EXPECT_EQ(closest_key("xyz", {"reasoner", "sensors"}), "");
  EXPECT_EQ(closest_key("cam", {"cameras", "lidar"}), "cameras");
  EXPECT_EQ(Range::open_closed(0, 2).text(), "(0, 2]");
}

namespace {

// A drone on hal: hardware with every section but `flight:`, which `flight` adds.
std::string hardware_drone(const std::string& flight) {
  return "id: 0\nhal: hardware\nteam: {file: " + kTeam + "}\nprompts_dir: " + kPrompts + "\nstate_dir: " +
         (kDir / "state").string() +
         "\nsensors:\n  lidar: {driver: vlp16, port: 2368}\n  cameras: [{name: front, device: /dev/video0}]\n"
         "  odometry: {source: udp, port: 9870}\n" + flight;
}

}  // namespace

TEST(RobotConfig, FlightSectionOfAHardwareDrone) {
  auto r = parse(hardware_drone("flight:\n  driver: mavlink\n  bind: 127.0.0.1\n  port: 14541\n"
                                "  autopilot: 192.168.1.10:14580\n  system_id: 2\n  component_id: 195\n"
                                "  target_system: 2\n  target_component: 0\n  frame: body_ned\n"
                                "  setpoint_rate_hz: 30\n  heartbeat_timeout_ms: 2000\n  command_timeout_ms: 300\n"));
  ASSERT_TRUE(r.ok()) << r.errors.front();
  ASSERT_TRUE(r.config.flight.has_value());
  const auto& f = *r.config.flight;
  EXPECT_EQ(f.bind, "127.0.0.1");
  EXPECT_EQ(f.port, 14541);
  EXPECT_EQ(f.autopilot_host, "192.168.1.10");
  EXPECT_EQ(f.autopilot_port, 14580);
  EXPECT_EQ(f.system_id, 2);
  EXPECT_EQ(f.component_id, 195);
  EXPECT_EQ(f.target_system, 2);
  EXPECT_EQ(f.target_component, 0);
  EXPECT_EQ(f.frame, FlightFrame::BodyNed);
  EXPECT_EQ(f.setpoint_rate_hz, 30);
  EXPECT_EQ(f.heartbeat_timeout_ms, 2000);
  EXPECT_EQ(f.command_timeout_ms, 300);
  // The defaults: PX4 SITL's ports, system 1, our component 191, the local NED frame at 20 Hz.
  r = parse(hardware_drone("flight: {driver: mavlink}\n"));
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.config.flight->port, 14540);
  EXPECT_EQ(r.config.flight->autopilot_host, "");  // answer the heartbeat's sender
  EXPECT_EQ(r.config.flight->component_id, 191);
  EXPECT_EQ(r.config.flight->target_component, 1);
  EXPECT_EQ(r.config.flight->frame, FlightFrame::LocalNed);
  EXPECT_EQ(r.config.flight->setpoint_rate_hz, 20);
  EXPECT_EQ(r.config.flight->heartbeat_timeout_ms, 1500);
}

TEST(RobotConfig, FlightSectionIsRequiredForADroneOnHardwareOnly) {
  auto r = parse(hardware_drone(""));
  auto e = find_error(r, "flight: missing: a drone on hal: hardware flies through its autopilot");
  EXPECT_EQ(line_of(e), 1) << e;
  r = parse(sim_drone("flight: {driver: mavlink}\n"));
  e = find_error(r, "flight: only with hal: hardware");
  EXPECT_EQ(line_of(e), 7) << e;
  EXPECT_FALSE(r.config.flight.has_value());
  r = parse(sim_drone("flight: {driver: mavlink}\n" + kManipulatorCan, 2));
  find_error(r, "flight: only for a drone (this robot is a mobile_manipulator in the team file)");
  EXPECT_TRUE(parse(sim_drone()).ok());  // a drone in simulation needs none
}

TEST(RobotConfig, FlightValuesAreCheckedWithTheirLines) {
  const auto r = parse(hardware_drone("flight:\n"                                  // line 10
                                      "  driver: px4\n"                            // 11
                                      "  bind: localhost\n"                        // 12
                                      "  port: 2368\n"                             // 13
                                      "  autopilot: autopilot.local:14580\n"       // 14
                                      "  component_id: 1\n"                        // 15
                                      "  frame: enu\n"                             // 16
                                      "  setpoint_rate_hz: 5\n"                    // 17
                                      "  heartbeat_timeout: 1500\n"                // 18
                                      "  command_timeout_ms: 50\n"));              // 19
  EXPECT_FALSE(r.config.flight.has_value());
  EXPECT_EQ(line_of(find_error(r, "flight.driver: `px4` is not valid: one of mavlink")), 11);
  EXPECT_EQ(line_of(find_error(r, "flight.bind: `localhost` is not an IPv4 address")), 12);
  EXPECT_EQ(line_of(find_error(r, "flight.port: 2368 is also sensors.lidar.port")), 13);
  EXPECT_EQ(line_of(find_error(r, "flight.autopilot: `autopilot.local:14580` is not IPV4:PORT")), 14);
  EXPECT_EQ(line_of(find_error(r, "flight.component_id: 1 is the autopilot's own")), 15);
  EXPECT_EQ(line_of(find_error(r, "flight.frame: `enu` is not valid: one of local_ned, body_ned")), 16);
  EXPECT_EQ(line_of(find_error(r, "flight.setpoint_rate_hz: 5 is out of range: must be in [10, 100]")), 17);
  const auto typo = find_error(r, "flight.heartbeat_timeout");
  EXPECT_EQ(line_of(typo), 18);
  EXPECT_NE(typo.find("heartbeat_timeout_ms"), std::string::npos) << typo;
  EXPECT_EQ(line_of(find_error(r, "flight.command_timeout_ms: 50 is out of range: must be in [200, 5000]")), 19);

  auto r2 = parse(hardware_drone("flight: {driver: mavlink, port: 9870, autopilot: 127.0.0.1:9870}\n"));
  find_error(r2, "flight.port: 9870 is also sensors.odometry.port");
  find_error(r2, "dvlcd would send its setpoints to itself");
  r2 = parse(hardware_drone("flight: {port: 14540}\n"));
  find_error(r2, "flight.driver: missing (required): one of mavlink");
  r2 = parse(hardware_drone("flight: mavlink\n"));
  find_error(r2, "flight: must be a mapping");
}
