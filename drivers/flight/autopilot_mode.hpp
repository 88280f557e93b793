#pragma once
// What an autopilot's HEARTBEAT says: which autopilot, armed or not, and its
// flight mode by name, in particular whether it takes our setpoints (PX4:
// main mode OFFBOARD; ArduPilot Copter: GUIDED). PX4 packs its mode into
// custom_mode as main_mode << 16 | sub_mode << 24; ArduPilot sends the mode
// number itself.
#include <string>

#include "drivers/flight/mavlink_codec.hpp"

namespace dvlc::drivers::mavlink {

// PX4 main modes and the AUTO sub-modes (px4_custom_mode.h).
constexpr uint8_t kPx4MainModeAuto = 4;
constexpr uint8_t kPx4MainModeOffboard = 6;
// ArduCopter flight modes (ardupilotmega.xml COPTER_MODE).
constexpr uint32_t kCopterModeGuided = 4;

struct AutopilotMode {
  std::string autopilot;  // "PX4", "ArduPilot", "autopilot type N"
  std::string mode;       // "OFFBOARD", "POSCTL", "AUTO.LOITER", "GUIDED", "mode 42"
  bool armed = false;
  bool takes_setpoints = false;  // in the mode that follows SET_POSITION_TARGET_LOCAL_NED
};

// A vehicle's flight controller, not a ground station, a companion computer
// or a peripheral (those send MAV_AUTOPILOT_INVALID or a GCS / onboard type).
bool is_flight_controller(const Heartbeat& hb);

AutopilotMode describe(const Heartbeat& hb);

// "PX4 armed OFFBOARD" and the like.
std::string summary(const AutopilotMode& m);
// What a person does to hand control to dvlcd ("switch to OFFBOARD ..."), or "".
std::string handover_hint(const AutopilotMode& m);

}  // namespace dvlc::drivers::mavlink
