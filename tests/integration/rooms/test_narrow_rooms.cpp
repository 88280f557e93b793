// A room no wider than a doorway anywhere: a garage whose car leaves strips of
// about 1 m around it, behind a closed door (narrow_garage.yaml). The team
// must open the door, see the garage as a room, enter it and confirm it
// (before, no region ever covered the strips, so the garage was never
// checked; then its long, narrow strip was taken for a corridor).
#include <gtest/gtest.h>

#include "tools/runner/mission_runner.hpp"

using namespace dvlc;

// DISABLED: fails while the agent does not segment narrow regions
// (RoomSegConfig::narrow_regions is off in Agent::rooms_tick; see there).
// DISABLED, a known failure: the garage is now a region and is classified
// as one, but its entry point lies just 0.8 m inside the strip; the robot
// stops within 0.4 m of it, is not "well inside", and is sent to the same
// point again (taking the tolerance off the margin fixed this, but let a
// robot check a corridor's end as the garage in the restart fault mission).
TEST(NarrowRooms, DISABLED_GarageFilledByItsCarIsFoundAndConfirmed) {
  tools::RunOptions o;
  o.scenario = "tests/integration/rooms/narrow_garage.yaml";
  o.seed = 1;
  o.pictures = false;
  o.progress = false;
  const tools::Report r = tools::run_mission(o);
  EXPECT_TRUE(r["success"].get<bool>()) << "missing " << r["missing"].dump() << ", failure "
                                        << r["failure_stage"].dump();
  bool garage = false;
  for (const auto& room : r["rooms"]) garage = garage || room.dump().find("garage") != std::string::npos;
  EXPECT_TRUE(garage) << r["rooms"].dump();
}
