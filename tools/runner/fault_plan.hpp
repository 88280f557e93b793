#pragma once
// What goes wrong in a mission (issue 9, fault matrix): one FaultPlan per run,
// parsed from NAME[:ARG] (`dvlc run --fault`, `dvlc faults`). Times are sim
// seconds from the start of the mission; robot ids are the team file's.
//
//   loss:P              team packets lost with probability P, as Cyclone DDS sees it:
//                       reliable topics retransmitted (late, in order), state lost
//   drop:P              team messages dropped with probability P on every topic
//                       (application level: harsher than any reliable transport)
//   latency:S           S seconds of extra team-link latency
//   kill:R[@T]          robot R's agent halted and its link silenced at T
//   restart:R[@T[+D]]   robot R down at T for D seconds, then a fresh agent
//   vlm_malformed:P     a fraction P of model replies are not JSON
//   vlm_timeout:P       a fraction P of model calls never answer (timed out)
//   vlm_outage:S[@T]    the model unreachable for S seconds from T
//   lidar_dropout:S[@T][/R]  robot R's LiDAR silent for S seconds from T
//   black_camera[:R]    every camera of robot R delivers black images
//   door_retry[:N]      a door needs N pulls to open (the first N-1 fail)
//   can_bus_off[@T]     the manipulator's CAN bus goes bus-off at T
//   drive_fault[@T]     a drive of the manipulator faults mid-motion at T
#include <optional>
#include <string>
#include <vector>

namespace dvlc::tools {

enum class FaultKind {
  None,
  Loss,
  Drop,
  Latency,
  Kill,
  Restart,
  VlmMalformed,
  VlmTimeout,
  VlmOutage,
  LidarDropout,
  BlackCamera,
  DoorRetry,
  CanBusOff,
  DriveFault,
};

struct FaultPlan {
  FaultKind kind = FaultKind::None;
  std::string spec;         // as given, e.g. "loss:0.3"
  double probability = 0;   // loss, drop, vlm_malformed, vlm_timeout
  double seconds = 0;       // latency, outage and dropout length, restart downtime
  double at_s = -1;         // when the fault strikes (< 0: the kind's default)
  int robot = -1;           // victim (< 0: the kind's default)
  int count = 0;            // door_retry: pulls needed
  double vlm_timeout_s = 20.0;    // how long a timed-out call keeps the robot waiting
  double vlm_connect_s = 5.0;     // how long an unreachable endpoint keeps a call (HTTP connect timeout)

  // The time it strikes, with the kind's default when none was given.
  double strike_s() const;
  std::string name() const;  // the NAME part
};

// Parses NAME[:ARG]; nullopt with a message (naming the accepted forms) in *err.
std::optional<FaultPlan> parse_fault(const std::string& spec, std::string* err);

// The default matrix of `dvlc faults`, in table order.
std::vector<std::string> default_fault_matrix();

// What the robots are expected to do under the fault (docs/faults.md, the table).
std::string expected_behaviour(const FaultPlan& f);

// One line listing the accepted forms (for --help and errors).
std::string fault_forms();

}  // namespace dvlc::tools
