// A room no wider than a doorway anywhere: a garage whose car leaves strips of
// about 1 m around it, behind a closed door (narrow_garage.yaml). The team
// must open the door, see the garage as a room, enter it and confirm it
// (before, no region ever covered the strips, so the garage was never
// checked; then its long, narrow strip was taken for a corridor).
#include <gtest/gtest.h>

#include "tools/runner/mission_runner.hpp"

using namespace dvlc;

TEST(NarrowRooms, GarageFilledByItsCarIsFoundAndConfirmed) {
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
