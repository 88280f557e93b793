#pragma once
// The velocity setpoint a hal::Flight command becomes on the wire: our world
// frame is ENU (x east, y north, z up; yaw counter-clockwise from +x seen
// from above), MAVLink's local frame is NED (x north, y east, z down; yaw
// clockwise from north seen from above). SET_POSITION_TARGET_LOCAL_NED with
// velocity and yaw rate only (kTypeMaskVelocityYawRate), in one of:
//
//   LocalNed (MAV_FRAME_LOCAL_NED = 1): the autopilot's own local frame.
//       vx_ned (north) =  vy,  vy_ned (east) = vx,  vz_ned (down) = -vz
//     Correct only when the world frame's axes are the autopilot's east and
//     north (its EKF fed with the same odometry, or the site surveyed in
//     east/north); otherwise the drone flies rotated by the misalignment.
//   BodyNed (MAV_FRAME_BODY_NED = 8): forward, right, down of the vehicle,
//     rotated by the autopilot's own heading. With the robot's heading psi
//     in the world frame (the pose's yaw):
//       forward =  vx cos(psi) + vy sin(psi)
//       right   =  vx sin(psi) - vy cos(psi)
//       down    = -vz
//     Independent of how the world frame sits against north; needs a fresh
//     heading (none: the caller sends zero velocity).
//
// In both, a yaw rate counter-clockwise about up is a negative rate about
// down: yaw_rate_ned = -yaw_rate.
#include <cstdint>

#include "drivers/flight/mavlink_codec.hpp"

namespace dvlc::drivers::mavlink {

enum class SetpointFrame { LocalNed, BodyNed };
const char* setpoint_frame_name(SetpointFrame f);

// A world-frame (ENU) velocity command: m/s and rad/s.
struct WorldVelocity {
  double vx = 0, vy = 0, vz = 0, yaw_rate = 0;
};

struct SetpointTarget {
  uint8_t system = 1, component = kCompIdAutopilot1;
};

// `heading` is used by BodyNed only.
SetPositionTargetLocalNed velocity_setpoint(const WorldVelocity& v, SetpointFrame frame, double heading,
                                            const SetpointTarget& target, uint32_t time_boot_ms);

}  // namespace dvlc::drivers::mavlink
