#pragma once
// The known-map lower bound of a mission: the shortest time in which the team
// could meet the scenario's success criteria if it knew the map.
//   - each success object must be seen: some robot comes within
//     kSightRange of it (path length on the raster, the body's radius);
//   - each success room must be entered (a cell inside its polygon);
//   - each door of doors_opened must be opened by a robot whose team entry
//     has `open_door`: reach within kDoorReach of its midpoint, then
//     kDoorOpenTime. A leg that is only possible with the required doors
//     open starts no earlier than the opening, from the door.
// Bodies: drones fly over objects lower than kDroneClearsBelow; ground
// robots are blocked by every object footprint. Travel at max_speed.
// Search: brute force over assignments of tasks to robots and each robot's
// order; team time = the latest robot's finish. Legs chain from the point
// where the previous task was first met (from the robot's start), so the
// figure is exact for one task per robot and a tight estimate otherwise.
// More than kMaxBruteForceTasks tasks: the weaker but valid bound "the
// hardest single task for the best robot".
#include <optional>
#include <string>

#include "onboard/daemon/team_config.hpp"
#include "sim_hal/world/scenario.hpp"

namespace dvlc::tools {

constexpr double kSightRange = 1.5;        // m
constexpr double kDoorReach = 1.0;         // m from the door's midpoint
constexpr double kDoorOpenTime = 5.0;      // s
constexpr double kDroneClearsBelow = 1.1;  // m, objects lower are no obstacle to a drone
constexpr int kMaxBruteForceTasks = 7;

struct LowerBoundOptions {
  double resolution = 0.1;  // raster cell (m)
};

struct LowerBound {
  std::optional<double> time_s;  // nullopt: the criteria cannot be met on the known map
  int tasks = 0;
  bool brute_force = true;  // false: the single-task fallback was used
  std::string note;         // why there is no bound, when there is none
};

LowerBound known_map_lower_bound(const sim::Scenario& s, const onboard::TeamConfig& team,
                                 const LowerBoundOptions& opt = {});

}  // namespace dvlc::tools
