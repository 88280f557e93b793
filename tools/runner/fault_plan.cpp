#include "tools/runner/fault_plan.hpp"

#include <cstdlib>
#include <map>

namespace dvlc::tools {

namespace {

constexpr double kDefaultStrikeS = 40.0;     // mid-mission for the small buildings
constexpr double kDefaultOutageAtS = 20.0;   // the model goes away early, while exploring
constexpr double kDefaultRestartDownS = 10.0;
constexpr int kDefaultVictim = 1;            // a drone: the team can finish without it
constexpr int kDefaultSensorVictim = 0;

const std::map<std::string, FaultKind>& kinds() {
  static const std::map<std::string, FaultKind> k = {
      {"none", FaultKind::None},           {"loss", FaultKind::Loss},           {"drop", FaultKind::Drop},
      {"latency", FaultKind::Latency},     {"kill", FaultKind::Kill},
      {"restart", FaultKind::Restart},     {"vlm_malformed", FaultKind::VlmMalformed},
      {"vlm_timeout", FaultKind::VlmTimeout}, {"vlm_outage", FaultKind::VlmOutage},
      {"lidar_dropout", FaultKind::LidarDropout}, {"black_camera", FaultKind::BlackCamera},
      {"door_retry", FaultKind::DoorRetry}, {"can_bus_off", FaultKind::CanBusOff},
      {"drive_fault", FaultKind::DriveFault}};
  return k;
}

bool number(const std::string& s, double* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return end && *end == '\0';
}

// Splits "A@B+C/D" into its parts (each optional but A).
struct Parts {
  std::string main, at, plus, robot;
};
Parts split(const std::string& arg) {
  Parts p;
  std::string* cur = &p.main;
  for (char c : arg) {
    if (c == '@') cur = &p.at;
    else if (c == '+') cur = &p.plus;
    else if (c == '/') cur = &p.robot;
    else *cur += c;
  }
  return p;
}

}  // namespace

std::string fault_forms() {
  return "none, loss:P, drop:P, latency:S, kill:R[@T], restart:R[@T[+D]], vlm_malformed:P, vlm_timeout:P, "
         "vlm_outage:S[@T], lidar_dropout:S[@T][/R], black_camera[:R], door_retry[:N], can_bus_off[@T], "
         "drive_fault[@T]";
}

std::string FaultPlan::name() const {
  for (const auto& [n, k] : kinds())
    if (k == kind) return n;
  return "?";
}

double FaultPlan::strike_s() const {
  if (at_s >= 0) return at_s;
  return kind == FaultKind::VlmOutage ? kDefaultOutageAtS : kDefaultStrikeS;
}

std::optional<FaultPlan> parse_fault(const std::string& spec, std::string* err) {
  auto fail = [&](const std::string& why) -> std::optional<FaultPlan> {
    if (err) *err = "fault '" + spec + "': " + why + " (forms: " + fault_forms() + ")";
    return std::nullopt;
  };
  const auto colon = spec.find(':');
  std::string name = spec.substr(0, colon), arg = colon == std::string::npos ? "" : spec.substr(colon + 1);
  // can_bus_off@T / drive_fault@T without a colon.
  if (const auto at = name.find('@'); at != std::string::npos) {
    arg = name.substr(at) + arg;
    name = name.substr(0, at);
  }
  auto it = kinds().find(name);
  if (it == kinds().end()) return fail("unknown fault name '" + name + "'");
  FaultPlan f;
  f.kind = it->second;
  f.spec = spec;
  const Parts p = split(arg);
  double v = 0;
  if (!p.at.empty()) {
    if (!number(p.at, &v) || v < 0) return fail("@T must be a time in sim seconds >= 0");
    f.at_s = v;
  }
  if (!p.robot.empty()) {
    if (!number(p.robot, &v) || v < 0) return fail("/R must be a robot id");
    f.robot = static_cast<int>(v);
  }
  const bool has_main = !p.main.empty();
  if (has_main && !number(p.main, &v)) return fail("'" + p.main + "' is not a number");
  switch (f.kind) {
    case FaultKind::None:
    case FaultKind::CanBusOff:
    case FaultKind::DriveFault:
      if (has_main) return fail("takes no argument but @T");
      break;
    case FaultKind::Loss:
    case FaultKind::Drop:
    case FaultKind::VlmMalformed:
    case FaultKind::VlmTimeout:
      if (!has_main || v < 0 || v > 1) return fail("needs a probability in [0, 1]");
      f.probability = v;
      break;
    case FaultKind::Latency:
      if (!has_main || v < 0) return fail("needs extra latency in seconds >= 0");
      f.seconds = v;
      break;
    case FaultKind::VlmOutage:
    case FaultKind::LidarDropout:
      if (!has_main || v <= 0) return fail("needs a duration in seconds > 0");
      f.seconds = v;
      if (f.robot < 0 && f.kind == FaultKind::LidarDropout) f.robot = kDefaultSensorVictim;
      break;
    case FaultKind::Kill:
    case FaultKind::Restart:
      f.robot = has_main ? static_cast<int>(v) : kDefaultVictim;
      if (has_main && v < 0) return fail("needs a robot id");
      f.seconds = kDefaultRestartDownS;
      if (!p.plus.empty()) {
        if (f.kind != FaultKind::Restart || !number(p.plus, &v) || v < 0)
          return fail("+D is the downtime of restart, in seconds");
        f.seconds = v;
      }
      break;
    case FaultKind::BlackCamera:
      f.robot = has_main ? static_cast<int>(v) : kDefaultSensorVictim;
      break;
    case FaultKind::DoorRetry:
      f.count = has_main ? static_cast<int>(v) : 2;
      if (f.count < 1) return fail("needs the number of pulls, >= 1");
      break;
  }
  return f;
}

std::vector<std::string> default_fault_matrix() {
  return {"none",        "loss:0.1",          "loss:0.3",        "loss:0.5",           "drop:0.3", "latency:0.5",
          "kill:1",      "restart:1",         "vlm_malformed:0.2", "vlm_timeout:0.1",  "vlm_outage:60",
          "lidar_dropout:5", "black_camera:0", "door_retry:2",    "can_bus_off",        "drive_fault"};
}

std::string expected_behaviour(const FaultPlan& f) {
  switch (f.kind) {
    case FaultKind::None: return "the reference run";
    case FaultKind::Loss:
      return "success; reliable messages arrive late (retransmitted, in order), only state messages are lost; "
             "any message heard keeps a teammate alive, so one is seldom presumed lost (a still one, whose only "
             "traffic is state) and then heard again within a second";
    case FaultKind::Drop:
      return "success, slower: state and candidates are periodic so the team converges; a teammate presumed "
             "lost is caught up when heard again and reclaims its door job; a discovery whose every copy vanished "
             "can stay unknown to a robot";
    case FaultKind::Latency: return "success; goal conflicts resolved a little later, times close to the reference";
    case FaultKind::Kill:
      return "teammates mark it lost within 3 s of sim time (teammate_silence_s), drop its goal, re-request work it "
             "had accepted; the mission succeeds without it when it was not the only robot with a capability";
    case FaultKind::Restart:
      return "marked lost while down; the fresh agent gets the mission, the plan, the map and the discoveries again "
             "when its teammates hear it, and rejoins the mission";
    case FaultKind::VlmMalformed:
      return "each malformed reply is retried once with the error, then answered by the built-in reasoner; success";
    case FaultKind::VlmTimeout:
      return "a timed-out call is answered by the built-in reasoner after the timeout; success, slower";
    case FaultKind::VlmOutage:
      return "each call fails after the connect timeout (5 s); with no built-in fallback the agent explores on the "
             "geometric choice meanwhile, and its calls reach the model again after the outage";
    case FaultKind::LidarDropout:
      return "no sweep enters the map while none is fresh; the robot slows 0.6 s and holds 1.2 s after the last fresh "
             "sweep, resumes at the next one; no collision";
    case FaultKind::BlackCamera:
      return "no false detections by the robot with the black camera; its teammates find the targets";
    case FaultKind::DoorRetry: return "the first pull fails; the manipulator checks the door, pulls again, opens it";
    case FaultKind::CanBusOff:
      return "the drives quick-stop on the lost master heartbeat, the master reports Fault; the manipulator stops, "
             "gives its job back (failed AssistDone), tells the team (statement, mode fault) and takes no job while "
             "faulted; the requester asks again; it rejoins if the bus recovers";
    case FaultKind::DriveFault:
      return "the left wheel drive faults at its first motion after T (EMCY, CiA 402 Fault); the manipulator "
             "quick-stops everything, gives its job back and reports it; it rejoins when a probe (fault reset) "
             "brings the drive back";
  }
  return "";
}

}  // namespace dvlc::tools
