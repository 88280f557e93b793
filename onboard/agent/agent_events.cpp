#include "onboard/agent/agent_events.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "onboard/mapping/grid_map.hpp"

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

void trace_map_window(int robot, const GridMap& map, hal::Vec2 centre, double half_m) {
  if (!trace_enabled(robot)) return;
  const CellIndex c = map.to_cell(centre.x, centre.y);
  const int r = static_cast<int>(std::lround(half_m / map.resolution()));
  for (int y = c.y + r; y >= c.y - r; --y) {
    std::string row;
    for (int x = c.x - r; x <= c.x + r; ++x) {
      const Cell v = map.at({x, y});
      row += x == c.x && y == c.y ? '@' : v == Cell::Occupied ? '#' : v == Cell::Free ? '.' : ' ';
    }
    std::fprintf(stderr, "        |%s|\n", row.c_str());
  }
}

}  // namespace dvlc::onboard
