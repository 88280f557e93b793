#include <gtest/gtest.h>

#include "hal/object_vocabulary.hpp"
#include "sim_hal/world/geometry.hpp"
#include "sim_hal/world/occupancy_raster.hpp"
#include "sim_hal/world/scenario_loader.hpp"
#include "sim_hal/world/scenario_validator.hpp"

using namespace dvlc::sim;

namespace {

Scenario load_shipped(const std::string& name) {
  const auto path = resolve_scenario(name);
  EXPECT_TRUE(path) << name;
  const LoadResult r = load_scenario_file(path.value_or(name));
  EXPECT_TRUE(r.ok()) << r.error_text();
  return r.scenario;
}

// Every room and every success object can be reached by the ground robot once doors are open.
void expect_all_reachable(const Scenario& s) {
  const OccupancyRaster raster(s, {.resolution = 0.1});
  ASSERT_FALSE(s.robots.empty());
  const Vec2 start{s.robots.back().x, s.robots.back().y};
  const auto field = raster.distances_from(start, kRobotRadius, true);
  for (const auto& room : s.rooms) {
    double best = 1e9;
    for (int j = 0; j < raster.height(); ++j)
      for (int i = 0; i < raster.width(); ++i)
        if (point_in_polygon(raster.centre({i, j}), room.polygon)) best = std::min(best, field.at(Cell{i, j}));
    EXPECT_LT(best, 1e8) << s.name << ": room " << room.name << " unreachable";
  }
  for (const auto& name : s.mission.success.objects) {
    const Object* o = s.find_object(name);
    ASSERT_NE(o, nullptr);
    const auto fp = object_footprint(*o);
    EXPECT_LT(field.nearest_to(fp, 1.0), 1e8) << s.name << ": target " << name << " unreachable";
  }
  for (const auto& name : s.mission.success.rooms) EXPECT_NE(s.find_room(name), nullptr);
  EXPECT_EQ(s.robots.size(), 3u);
}

}  // namespace

TEST(ShippedScenarios, HomeLoadsAndIsConnected) {
  const Scenario s = load_shipped("home");
  EXPECT_GE(s.size.x, 20);
  EXPECT_GE(s.size.y, 14);
  expect_all_reachable(s);
  ASSERT_NE(s.find_door("garage_door"), nullptr);
  EXPECT_EQ(s.find_door("garage_door")->state, DoorState::Closed);
  ASSERT_NE(s.find_object("clock"), nullptr);
  EXPECT_EQ(s.find_object("clock")->cls, "clock");
  EXPECT_NE(s.find_object("car"), nullptr);
  EXPECT_NE(s.find_object("toolbox"), nullptr);
  // Behind its closed door the garage is out of reach.
  const OccupancyRaster raster(s);
  const Vec2 start{s.robots[2].x, s.robots[2].y};
  EXPECT_FALSE(raster.shortest_path_length(start, {6.5, 5.5}, kRobotRadius, false));
  EXPECT_TRUE(raster.shortest_path_length(start, {6.5, 5.5}, kRobotRadius, true));
  EXPECT_EQ(s.mission.success.doors_opened, std::vector<std::string>{"garage_door"});
}

TEST(ShippedScenarios, HospitalLoadsAndIsConnected) {
  const Scenario s = load_shipped("hospital");
  EXPECT_GE(s.size.x, 40);
  EXPECT_GE(s.size.y, 20);
  expect_all_reachable(s);
  ASSERT_EQ(s.mission.success.objects.size(), 1u);
  EXPECT_EQ(s.find_object(s.mission.success.objects[0])->cls, "toilet");
  EXPECT_GE(s.rooms.size(), 8u);
}

TEST(ShippedScenarios, RuinsLoadsAndIsConnected) {
  const Scenario s = load_shipped("ruins");
  EXPECT_GE(s.size.x, 30);
  EXPECT_GE(s.size.y, 30);
  expect_all_reachable(s);
  int persons = 0;
  for (const auto& o : s.objects) persons += o.cls == "person";
  EXPECT_GE(persons, 2);
  const OccupancyRaster raster(s, {.resolution = 0.1});
  const auto field = raster.distances_from({s.robots[2].x, s.robots[2].y}, kRobotRadius, true);
  EXPECT_GT(field.reached_count(), raster.free_count(kRobotRadius, true) * 95 / 100);
}
