#pragma once
// What an agent reports to whoever runs it (runner, daemon): the timeline of
// a mission, for the report and for scoring. Nothing here feeds back into the
// agent's decisions.
#include <functional>
#include <string>

#include "hal/types.hpp"

namespace dvlc::onboard {

enum class AgentEventKind {
  Mode,          // mode change (detail: new mode)
  Decision,      // a high-level action step (detail: explore/execute/request/assist)
  Discovery,     // a target found (detail: class or room type)
  AssistRequest, // asked a teammate (detail: capability)
  AssistAccept,  // accepted a teammate's request
  AssistDone,
  DoorOpened,    // this robot opened a door
  Termination,   // declared the mission over (detail: reason)
  Fallback,      // a reasoner reply was replaced or a stage failed (detail: why)
  TeammateLost,  // a teammate went silent and is presumed lost (detail: "robot N")
  TeammateBack,  // a teammate presumed lost is heard again (detail: "robot N")
  ActuatorFault,      // this robot's base or arm faulted: stopped, job given up (detail: the statement)
  ActuatorRecovered,  // its actuators are usable again
};

struct AgentEvent {
  AgentEventKind kind = AgentEventKind::Mode;
  int robot = 0;
  hal::Time time{0};
  std::string detail;
  hal::Vec2 position;
  bool is_room = false;
};

using AgentEventSink = std::function<void(const AgentEvent&)>;

const char* to_string(AgentEventKind k);

// Developer trace on stderr when DVLC_TRACE is set (robot id filter: DVLC_TRACE=1 for robot 1, 'all').
bool trace_enabled(int robot);
void trace(int robot, double t_s, const char* fmt, ...) __attribute__((format(printf, 3, 4)));
// The map around `centre` (half_m each way) as text on the trace: '#'
// occupied, '.' free, ' ' unknown, '@' the centre cell; north up.
class GridMap;
void trace_map_window(int robot, const GridMap& map, hal::Vec2 centre, double half_m);

}  // namespace dvlc::onboard
