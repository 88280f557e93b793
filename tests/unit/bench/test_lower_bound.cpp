// The known-map lower bound on hand-made scenarios whose optimum is known by
// hand. Paths are on a 0.1 m raster from cell centres, hence the tolerances.
#include <gtest/gtest.h>

#include "onboard/daemon/team_config.hpp"
#include "sim_hal/world/scenario_loader.hpp"
#include "tools/bench/lower_bound.hpp"

using namespace dvlc;

namespace {

const char* kTeam = R"(leader: 0
robots:
  - id: 0
    robot_type: drone
    description: "drone"
    function: [search, fly]
    max_speed: 2.0
    radius: 0.3
    altitude: 1.5
  - id: 1
    robot_type: drone
    description: "drone"
    function: [search, fly]
    max_speed: 2.0
    radius: 0.3
    altitude: 1.5
  - id: 2
    robot_type: mobile_manipulator
    description: "manipulator"
    function: [search, navigate, open_door, pick_up, place]
    max_speed: 0.8
    radius: 0.35
    altitude: 0.0
)";

onboard::TeamConfig team() {
  auto r = onboard::parse_team_config(kTeam, "team.yaml");
  EXPECT_TRUE(r.ok()) << (r.errors.empty() ? "" : r.errors.front());
  return r.team;
}

sim::Scenario load(const std::string& yaml) {
  auto r = sim::load_scenario_text(yaml, "test.yaml");
  EXPECT_TRUE(r.ok()) << r.error_text();
  return r.scenario;
}

// A 24 x 4 m hall; `robots` and `success` are spliced in.
std::string hall(const std::string& objects, const std::string& robots, const std::string& success) {
  return "name: hall\nsize: [24.0, 4.0]\nwalls:\n  - [[0,0],[24,0],[24,4],[0,4],[0,0]]\n"
         "rooms:\n  - {name: hall, type: Corridor, polygon: [[0,0],[24,0],[24,4],[0,4]]}\n"
         "objects:\n" + objects + "robots:\n" + robots +
         "mission:\n  instruction: \"find it\"\n  success:\n" + success + "  budget_s: 300\n";
}

}  // namespace

TEST(LowerBound, OneDroneOneTarget) {
  // The clock is 11.5 m ahead; it is seen from 1.5 m: 10 m at 2 m/s = 5 s.
  const auto s = load(hall("  - {name: clock, class: clock, position: [13.5, 2.0], size: [0.4, 0.1], height: 1.8}\n",
                           "  - {id: 0, start: [2.0, 2.0, 0.0]}\n", "    objects: [clock]\n"));
  const auto lb = tools::known_map_lower_bound(s, team());
  ASSERT_TRUE(lb.time_s) << lb.note;
  EXPECT_NEAR(*lb.time_s, 5.0, 0.1);
  EXPECT_EQ(lb.tasks, 1);
}

TEST(LowerBound, TwoDronesWorkInParallel) {
  // Targets on opposite ends, both 9 m from the drones: each drone takes
  // one, 7.5 m at 2 m/s = 3.75 s (one drone doing both: 3.75 + 9 s).
  const auto s = load(hall("  - {name: clock, class: clock, position: [2.7, 2.0], size: [0.4, 0.1], height: 1.8}\n"
                           "  - {name: plant, class: plant, position: [21.3, 2.0], size: [0.5, 0.5], height: 1.2}\n",
                           "  - {id: 0, start: [11.7, 2.0, 0.0]}\n  - {id: 1, start: [12.3, 2.0, 0.0]}\n",
                           "    objects: [clock, plant]\n"));
  const auto lb = tools::known_map_lower_bound(s, team());
  ASSERT_TRUE(lb.time_s) << lb.note;
  EXPECT_NEAR(*lb.time_s, 3.75, 0.15);
}

TEST(LowerBound, OneDroneDoesBothInTheBestOrder) {
  // Alone from x = 9, clock at 6, vase at 21, both seen from 1.5 m. Clock
  // first: 1.5 m, then 7.5 -> 19.5: 12 m, 13.5 m = 6.75 s. Vase first:
  // 10.5 m + 12 m = 22.5 m = 11.25 s. The best order wins: 6.75 s.
  const auto s = load(hall("  - {name: clock, class: clock, position: [6.0, 2.0], size: [0.4, 0.1], height: 1.8}\n"
                           "  - {name: plant, class: plant, position: [21.0, 2.0], size: [0.5, 0.5], height: 1.2}\n",
                           "  - {id: 0, start: [9.0, 2.0, 0.0]}\n", "    objects: [clock, plant]\n"));
  const auto lb = tools::known_map_lower_bound(s, team());
  ASSERT_TRUE(lb.time_s) << lb.note;
  EXPECT_NEAR(*lb.time_s, 6.75, 0.2);  // two sightings on the 0.1 m grid
}

TEST(LowerBound, RoomBehindAClosedDoorWaitsForTheManipulator) {
  // Hall x in [0,10], store x in [10,14] behind a closed 1 m door at x = 10.
  // The manipulator (0.8 m/s) reaches 1 m before the door: 2 -> 9 m, 8.75 s,
  // opens it (5 s); the drone, waiting there, enters the store 1 m further at
  // 2 m/s: 0.5 s. Total 14.25 s; no robot can enter before the door opens.
  const std::string yaml =
      "name: store\nsize: [14.0, 4.0]\nwalls:\n  - [[0,0],[14,0],[14,4],[0,4],[0,0]]\n"
      "  - [[10,0],[10,1.5]]\n  - [[10,2.5],[10,4]]\n"
      "doors:\n  - {id: store_door, segment: [[10,1.5],[10,2.5]], state: closed}\n"
      "rooms:\n  - {name: hall, type: Corridor, polygon: [[0,0],[10,0],[10,4],[0,4]]}\n"
      "  - {name: store, type: Storage, polygon: [[10,0],[14,0],[14,4],[10,4]]}\n"
      "objects: []\nrobots:\n  - {id: 0, start: [3.0, 2.0, 0.0]}\n  - {id: 2, start: [2.0, 2.0, 0.0]}\n"
      "mission:\n  instruction: \"check the store\"\n  success:\n    rooms: [store]\n    doors_opened: [store_door]\n"
      "  budget_s: 300\n";
  const auto s = load(yaml);
  const auto lb = tools::known_map_lower_bound(s, team());
  ASSERT_TRUE(lb.time_s) << lb.note;
  EXPECT_NEAR(*lb.time_s, 8.75 + tools::kDoorOpenTime + 0.5, 0.3);
  EXPECT_EQ(lb.tasks, 2);
}

TEST(LowerBound, LowFurnitureStopsOnlyTheGroundRobot) {
  // A 0.8 m high sofa fills the hall's width (0.1 m gaps: too narrow for
  // the ground robot): the drone flies over it.
  const auto s = load(hall("  - {name: sofa, class: sofa, position: [8.0, 2.0], size: [0.8, 3.8], height: 0.8}\n"
                           "  - {name: clock, class: clock, position: [13.5, 2.0], size: [0.4, 0.1], height: 1.8}\n",
                           "  - {id: 0, start: [2.0, 2.0, 0.0]}\n  - {id: 2, start: [2.5, 2.5, 0.0]}\n",
                           "    objects: [clock]\n"));
  const auto lb = tools::known_map_lower_bound(s, team());
  ASSERT_TRUE(lb.time_s) << lb.note;
  EXPECT_NEAR(*lb.time_s, 5.0, 0.1);
}

TEST(LowerBound, NoTasksIsZeroAndUnreachableHasNoBound) {
  auto s = load(hall("  - {name: clock, class: clock, position: [13.5, 2.0], size: [0.4, 0.1], height: 1.8}\n",
                     "  - {id: 0, start: [2.0, 2.0, 0.0]}\n", "    objects: [clock]\n"));
  s.mission.success.objects.clear();
  auto lb = tools::known_map_lower_bound(s, team());
  ASSERT_TRUE(lb.time_s);
  EXPECT_EQ(*lb.time_s, 0.0);
  // A full-height wall between the drone and the clock.
  s.walls.push_back({{{10, 0}, {10, 4}}, {}});
  s.mission.success.objects = {"clock"};
  lb = tools::known_map_lower_bound(s, team());
  EXPECT_FALSE(lb.time_s);
}
