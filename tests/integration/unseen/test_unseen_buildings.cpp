// Generated buildings on which the agent failed when it first ran on them
// (numbers 31-60 of each kind, seed 1). Each file here is that building as
// `dvlc-world generate` wrote it; each test runs the whole mission and checks
// what had gone wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tools/runner/mission_runner.hpp"

using namespace dvlc;

namespace {

tools::Report run(const std::string& file) {
  tools::RunOptions o;
  o.scenario = "tests/integration/unseen/" + file;
  o.seed = 1;
  o.pictures = false;
  o.progress = false;
  return tools::run_mission(o);
}

// The distance from a reported target to where it stands.
double off(const tools::Report& r, const std::string& target, double x, double y) {
  double best = 1e9;
  for (const auto& f : r["found"])
    if (f.value("target", "") == target)
      best = std::min(best, std::hypot(f["position"][0].get<double>() - x, f["position"][1].get<double>() - y));
  return best;
}

}  // namespace

// The kitchen was checked from in line with its door: the fridge only in the
// photos that show a door (left out), the rest a table and a chair, so
// "Unknown"; and it was checked from the same place every 90 s until the
// budget ran out (1150 s). A check that tells nothing now sends the robot to
// look from elsewhere in the room.
TEST(UnseenBuildings, KitchenCheckedAgainFromElsewhere) {
  const auto r = run("home_53.yaml");
  EXPECT_TRUE(r["success"].get<bool>()) << r["failure_stage"].dump() << " missing " << r["missing"].dump();
  EXPECT_LT(r["completion_time_s"].get<double>(), 300.0);
}

// The drone stood in the restroom's doorway beside the open leaf: the map
// ray along the toilet's box stopped at the leaf 0.28 m away and the toilet
// was reported 2.1 m from where it stands.
TEST(UnseenBuildings, AMapRayStoppedByTheLeafBesideTheDroneIsNoRange) {
  const auto r = run("hospital_56.yaml");
  EXPECT_TRUE(r["success"].get<bool>()) << r["failure_stage"].dump() << " missing " << r["missing"].dump();
  EXPECT_LT(off(r, "toilet", 8.0, 12.86), 1.0);
}

// A stretcher behind a hospital bed, seen over and beside it: the bed's
// returns (1.9 m nearer, none on the stretcher's colour) were taken for it.
TEST(UnseenBuildings, StretcherBehindABedIsNotPlacedOnTheBed) {
  const auto r = run("hospital_59.yaml");
  EXPECT_TRUE(r["success"].get<bool>()) << r["failure_stage"].dump() << " missing " << r["missing"].dump();
  EXPECT_LT(off(r, "stretcher", 8.9, 2.2), 1.0);
}

// "Search for all 2 victims": the mission ended with one found; the other
// had only been seen cut off at image edges, under a drone passing by. Now
// the team goes on until two are reported. (Offering such a glimpse as a
// cue to look again found this one at 132 s instead of 757 s, but made the
// other ruins 2-4 % longer: not kept.)
TEST(UnseenBuildings, AllTwoVictimsMeansTwo) {
  const auto r = run("ruins_54.yaml");
  EXPECT_TRUE(r["success"].get<bool>()) << r["failure_stage"].dump() << " missing " << r["missing"].dump();
  EXPECT_LT(off(r, "survivor_1", 16.9, 6.12), 1.0);
  EXPECT_LT(off(r, "survivor_2", 18.83, 13.22), 1.0);
}

// "Look for the rucksack and check the dining room": a dining room 3.2 x
// 8.8 m, a table and its two chairs, a plant. A photo names a class once, so
// every view of it read "table, chair" (and the plant): one chair at a
// table made no dining room, and no region was ever labelled one (failed,
// no_valid_target, at 1150 s). One chair at a table now reads as a dining
// room, and a check that sees a kitchen or a living room instead looks
// again from elsewhere. (Found, but late: 922 s on the final code of
// session 16, 222 s with the room fix alone; the time is not checked.)
TEST(UnseenBuildings, ADiningRoomWhosePhotosShowOneChairAtATable) {
  const auto r = run("home_57.yaml");
  EXPECT_TRUE(r["success"].get<bool>()) << r["failure_stage"].dump() << " missing " << r["missing"].dump();
  bool dining = false;
  for (const auto& f : r["rooms"]) dining = dining || f.dump().find("dining_room") != std::string::npos;
  EXPECT_TRUE(dining) << r["rooms"].dump();
}
