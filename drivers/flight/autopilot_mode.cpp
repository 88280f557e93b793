#include "drivers/flight/autopilot_mode.hpp"

#include <iterator>

namespace dvlc::drivers::mavlink {

namespace {

std::string px4_mode(uint32_t custom_mode) {
  const uint8_t main = static_cast<uint8_t>(custom_mode >> 16);
  const uint8_t sub = static_cast<uint8_t>(custom_mode >> 24);
  static const char* const kMain[] = {nullptr, "MANUAL", "ALTCTL", "POSCTL", "AUTO", "ACRO", "OFFBOARD", "STABILIZED", "RATTITUDE"};
  static const char* const kAuto[] = {nullptr, "READY", "TAKEOFF", "LOITER", "MISSION", "RTL", "LAND"};
  if (main == 0 || main >= std::size(kMain)) return "mode " + std::to_string(main);
  std::string s = kMain[main];
  if (main == kPx4MainModeAuto && sub) s += "." + (sub < std::size(kAuto) ? std::string(kAuto[sub]) : std::to_string(sub));
  return s;
}

std::string copter_mode(uint32_t m) {
  static const char* const kModes[] = {"STABILIZE", "ACRO",     "ALT_HOLD", "AUTO",       "GUIDED",      "LOITER",
                                       "RTL",       "CIRCLE",   nullptr,    "LAND",       nullptr,       "DRIFT",
                                       nullptr,     "SPORT",    "FLIP",     "AUTOTUNE",   "POSHOLD",     "BRAKE",
                                       "THROW",     "AVOID_ADSB", "GUIDED_NOGPS", "SMART_RTL"};
  if (m < std::size(kModes) && kModes[m]) return kModes[m];
  return "mode " + std::to_string(m);
}

}  // namespace

bool is_flight_controller(const Heartbeat& hb) {
  return hb.autopilot != kMavAutopilotInvalid && hb.type != kMavTypeGcs && hb.type != kMavTypeOnboardController;
}

AutopilotMode describe(const Heartbeat& hb) {
  AutopilotMode m;
  m.armed = (hb.base_mode & kModeFlagSafetyArmed) != 0;
  const bool custom = (hb.base_mode & kModeFlagCustomModeEnabled) != 0;
  if (hb.autopilot == kMavAutopilotPx4) {
    m.autopilot = "PX4";
    m.mode = custom ? px4_mode(hb.custom_mode) : "base mode " + std::to_string(hb.base_mode);
    m.takes_setpoints = custom && static_cast<uint8_t>(hb.custom_mode >> 16) == kPx4MainModeOffboard;
  } else if (hb.autopilot == kMavAutopilotArdupilotmega) {
    m.autopilot = "ArduPilot";
    m.mode = copter_mode(hb.custom_mode);
    m.takes_setpoints = hb.custom_mode == kCopterModeGuided;
  } else {
    m.autopilot = "autopilot type " + std::to_string(hb.autopilot);
    m.mode = "mode " + std::to_string(hb.custom_mode);
  }
  return m;
}

std::string summary(const AutopilotMode& m) {
  return m.autopilot + (m.armed ? " armed " : " disarmed ") + m.mode;
}

std::string handover_hint(const AutopilotMode& m) {
  if (m.takes_setpoints) return "";
  if (m.autopilot == "PX4") return "switch to OFFBOARD (RC switch or ground station) to hand control to dvlcd";
  if (m.autopilot == "ArduPilot") return "switch to GUIDED (RC switch or ground station) to hand control to dvlcd";
  return "put the autopilot in its offboard/guided mode to hand control to dvlcd";
}

}  // namespace dvlc::drivers::mavlink
