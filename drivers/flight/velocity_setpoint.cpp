#include "drivers/flight/velocity_setpoint.hpp"

#include <cmath>

namespace dvlc::drivers::mavlink {

namespace {

// -v, without a negative zero on the wire.
float neg(double v) { return v == 0 ? 0.0f : static_cast<float>(-v); }

}  // namespace

const char* setpoint_frame_name(SetpointFrame f) { return f == SetpointFrame::BodyNed ? "body_ned" : "local_ned"; }

SetPositionTargetLocalNed velocity_setpoint(const WorldVelocity& v, SetpointFrame frame, double heading,
                                            const SetpointTarget& target, uint32_t time_boot_ms) {
  SetPositionTargetLocalNed m;
  m.time_boot_ms = time_boot_ms;
  m.type_mask = kTypeMaskVelocityYawRate;
  m.target_system = target.system;
  m.target_component = target.component;
  if (frame == SetpointFrame::LocalNed) {
    m.coordinate_frame = kMavFrameLocalNed;
    m.vx = static_cast<float>(v.vy);  // north
    m.vy = static_cast<float>(v.vx);  // east
  } else {
    m.coordinate_frame = kMavFrameBodyNed;
    const double c = std::cos(heading), s = std::sin(heading);
    m.vx = static_cast<float>(v.vx * c + v.vy * s);  // forward
    m.vy = static_cast<float>(v.vx * s - v.vy * c);  // right
  }
  m.vz = neg(v.vz);  // down
  m.yaw_rate = neg(v.yaw_rate);
  return m;
}

}  // namespace dvlc::drivers::mavlink
