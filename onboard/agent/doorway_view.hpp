#pragma once
// What one LiDAR sweep says about a doorway: closed (the rays that reach the
// door's line stop on it all along), open (a gap a robot fits through, where
// rays cross the line and return beyond it), or unknown (too few rays near
// the line). The door-opening job's check: a door reported opened must be
// open to the LiDAR too, not only absent from an image (a base that stood at
// the wrong end of a door and looked at the wall saw no closed door, and
// reported a door opened that teammates then planned through).
//
// The door's line passes through `door` with normal `normal` (pointing to the
// sensor's side); its position along the line is known to within `half_span`
// (a requester's fix may be either end of a wide door). Pure.
#include "hal/types.hpp"

namespace dvlc::onboard {

enum class DoorwayState { Unknown, Closed, Open };
const char* to_string(DoorwayState s);

struct DoorwayViewConfig {
  double half_span = 1.5;     // m along the line on either side of `door`
  double plane_band = 0.12;   // m: a return this close to the line is on it
  double bin = 0.1;           // m along the line
  double min_gap = 0.6;       // m: the narrowest opening that counts as open
  double min_z = 0.15;        // world height band of the returns used (no floor)
  double max_z = 1.9;         // (no ceiling, no lintel above a doorway)
  int min_blocked_bins = 5;   // on-line bins that make a closed verdict
};

struct DoorwayView {
  DoorwayState state = DoorwayState::Unknown;
  double gap_m = 0;        // the widest run of bins rays crossed and nothing stopped on
  hal::Vec2 gap_a, gap_b;  // that run's ends on the door's line (world; equal when there is none)
  int blocked_bins = 0;    // bins with returns on the line
  int through_bins = 0;    // bins crossed by rays that returned beyond the line
};

// `scan` in the sensor frame (x forward), the sensor at `sensor` (world, its
// yaw the body's), as the mapper takes it.
DoorwayView view_doorway(const hal::LidarScan& scan, const hal::Pose& sensor, hal::Vec2 door, hal::Vec2 normal,
                         const DoorwayViewConfig& cfg = {});

}  // namespace dvlc::onboard
