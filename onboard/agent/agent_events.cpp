#include "onboard/agent/agent_events.hpp"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace dvlc::onboard {

const char* to_string(AgentEventKind k) {
  switch (k) {
    case AgentEventKind::Mode: return "mode";
    case AgentEventKind::Decision: return "decision";
    case AgentEventKind::Discovery: return "discovery";
    case AgentEventKind::AssistRequest: return "assist_request";
    case AgentEventKind::AssistAccept: return "assist_accept";
    case AgentEventKind::AssistDone: return "assist_done";
    case AgentEventKind::DoorOpened: return "door_opened";
    case AgentEventKind::Termination: return "termination";
    case AgentEventKind::Fallback: return "fallback";
    case AgentEventKind::TeammateLost: return "teammate_lost";
    case AgentEventKind::TeammateBack: return "teammate_back";
    case AgentEventKind::ActuatorFault: return "actuator_fault";
    case AgentEventKind::ActuatorRecovered: return "actuator_recovered";
  }
  return "?";
}

bool trace_enabled(int robot) {
  static const char* v = std::getenv("DVLC_TRACE");
  if (!v) return false;
  return std::string(v) == "all" || std::atoi(v) == robot;
}

void trace(int robot, double t_s, const char* fmt, ...) {
  if (!trace_enabled(robot)) return;
  std::fprintf(stderr, "[%7.2f r%d] ", t_s, robot);
  va_list ap;
  va_start(ap, fmt);
  std::vfprintf(stderr, fmt, ap);
  va_end(ap);
  std::fputc('\n', stderr);
}

}  // namespace dvlc::onboard
