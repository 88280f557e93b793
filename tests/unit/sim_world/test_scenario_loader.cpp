#include <gtest/gtest.h>

#include <string>

#include "sim_hal/world/scenario_loader.hpp"
#include "sim_hal/world/scenario_writer.hpp"

using namespace dvlc::sim;

namespace {

// A small valid scenario; the line numbers in the comments are what the tests
// below expect in the messages.
const std::string kBase = R"(name: t
size: [10, 8]
walls:
  - [[0,0],[10,0],[10,8],[0,8],[0,0]]
  - [[5,0],[5,3]]
  - [[5,4],[5,8]]
doors:
  - {id: d1, segment: [[5,3],[5,4]], state: closed}
rooms:
  - {name: left, type: Bedroom, polygon: [[0,0],[5,0],[5,8],[0,8]]}
  - {name: right, type: Kitchen, polygon: [[5,0],[10,0],[10,8],[5,8]]}
objects:
  - {name: clock, class: clock, position: [2, 7.8], size: [0.4, 0.1], height: 1.8}
  - {name: bed, class: bed, position: [2, 2], size: [2, 1.6]}
robots:
  - {id: 0, start: [8, 4, 0]}
  - {id: 1, start: [8, 5, 0]}
  - {id: 2, start: [8, 6, 0.5]}
mission:
  instruction: "Find the clock."
  success:
    objects: [clock]
    rooms: [left]
    doors_opened: [d1]
  budget_s: 900
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Loads `text` and expects an error at `line` for `field` whose message has `words`.
void expect_error(const std::string& text, int line, const std::string& field, const std::string& words) {
  const LoadResult r = load_scenario_text(text, "t.yaml");
  const std::string prefix = "t.yaml:" + std::to_string(line) + ": " + field + ": ";
  bool found = false;
  for (const auto& e : r.errors) {
    const std::string s = e.str();
    if (s.rfind(prefix, 0) == 0 && s.find(words) != std::string::npos) found = true;
  }
  EXPECT_TRUE(found) << "wanted \"" << prefix << "..." << words << "\" in:\n" << r.error_text();
}

}  // namespace

TEST(ScenarioLoader, BaseLoadsClean) {
  const LoadResult r = load_scenario_text(kBase, "t.yaml");
  ASSERT_TRUE(r.ok()) << r.error_text();
  const Scenario& s = r.scenario;
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.walls.size(), 3u);
  ASSERT_EQ(s.doors.size(), 1u);
  EXPECT_EQ(s.doors[0].state, DoorState::Closed);
  EXPECT_EQ(s.doors[0].src.line, 8);
  EXPECT_EQ(s.objects[1].height, 0.6);  // the bed's class default
  EXPECT_EQ(s.robots[2].yaw, 0.5);
  EXPECT_EQ(s.mission.success.doors_opened[0], "d1");
  EXPECT_EQ(s.mission.budget_s, 900);
}

TEST(ScenarioLoader, UnknownKeysAtAnyLevel) {
  expect_error(kBase + "colour: red\n", 26, "colour", "unknown key 'colour'");
  expect_error(replace(kBase, "state: closed}", "state: closed, width: 1}"), 8, "doors[0].width", "unknown key");
  expect_error(replace(kBase, "    rooms: [left]", "    room: [left]"), 23, "mission.success.room", "unknown key");
  expect_error(replace(kBase, "  budget_s: 900", "  budget: 900"), 25, "mission.budget", "allowed here");
  expect_error(replace(kBase, "{id: 1, start", "{id: 1, yaw: 2, start"), 17, "robots[1].yaw", "unknown key");
}

TEST(ScenarioLoader, WrongTypesAndShapes) {
  expect_error(replace(kBase, "size: [10, 8]", "size: [10, abc]"), 2, "size[1]", "expected a number");
  expect_error(replace(kBase, "segment: [[5,3],[5,4]]", "segment: [[5,3],[5,4],[5,5]]"), 8, "doors[0].segment",
               "exactly two points");
  expect_error(replace(kBase, "start: [8, 4, 0]", "start: [8]"), 16, "robots[0].start", "[x, y, yaw]");
  expect_error(replace(kBase, "{id: 0,", "{id: zero,"), 16, "robots[0].id", "whole number");
  expect_error(replace(kBase, "state: closed", "state: ajar"), 8, "doors[0].state", "closed or open");
  expect_error(replace(kBase, "  - [[5,0],[5,3]]", "  - [5, 0]"), 5, "walls[1][0]", "expected a point");
  expect_error(replace(kBase, "doors:\n  - {id: d1, segment: [[5,3],[5,4]], state: closed}", "doors: 3\n"), 7, "doors",
               "expected a list");
}

TEST(ScenarioLoader, MissingRequiredFields) {
  expect_error(replace(kBase, "name: t\n", ""), 1, "name", "missing required field");
  expect_error(replace(kBase, "class: clock, ", ""), 13, "objects[0].class", "missing required field 'class'");
  expect_error(replace(kBase, "  instruction: \"Find the clock.\"\n", ""), 20, "mission.instruction", "missing");
}

TEST(ScenarioLoader, WallOutsideSize) {
  expect_error(replace(kBase, "  - [[5,0],[5,3]]", "  - [[5,-1],[5,3]]"), 5, "walls[1][0]", "outside the map size");
}

TEST(ScenarioLoader, DoorNotInAGap) {
  expect_error(replace(kBase, "segment: [[5,3],[5,4]]", "segment: [[5,2],[5,3]]"), 8, "doors[0].segment", "covered by walls[1]");
  expect_error(replace(kBase, "segment: [[5,3],[5,4]]", "segment: [[7,3],[7,4]]"), 8, "doors[0].segment",
               "from the nearest wall");
}

TEST(ScenarioLoader, ObjectInsideWall) {
  expect_error(replace(kBase, "position: [2, 7.8]", "position: [2, 7.95]"), 13, "objects[0].position", "overlaps walls[0]");
  expect_error(replace(kBase, "position: [2, 2], size: [2, 1.6]", "position: [5, 6], size: [1, 1]"), 14,
               "objects[1].position", "overlaps walls[2]");
}

TEST(ScenarioLoader, RobotStartInsideAnObstacle) {
  expect_error(replace(kBase, "start: [8, 4, 0]", "start: [5.2, 1, 0]"), 16, "robots[0].start", "walls[1]");
  expect_error(replace(kBase, "start: [8, 4, 0]", "start: [2.5, 2.2, 0]"), 16, "robots[0].start", "object 'bed'");
  const std::string at_door = replace(kBase, "start: [8, 4, 0]", "start: [5.2, 3.5, 0]");
  expect_error(at_door, 16, "robots[0].start", "closed door 'd1'");
  EXPECT_TRUE(load_scenario_text(replace(at_door, "state: closed", "state: open"), "t.yaml").ok());
  expect_error(replace(kBase, "start: [8, 5, 0]", "start: [8, 4.2, 0]"), 17, "robots[1].start", "robot 0");
}

TEST(ScenarioLoader, UnknownObjectClass) {
  expect_error(replace(kBase, "class: clock", "class: clok"), 13, "objects[0].class", "did you mean 'clock'");
}

TEST(ScenarioLoader, DuplicateNamesAndIds) {
  expect_error(replace(kBase, "{name: bed,", "{name: clock,"), 14, "objects[1]", "duplicate object name 'clock'");
  expect_error(replace(kBase, "{id: 1,", "{id: 0,"), 17, "robots[1]", "duplicate robot id 0");
  expect_error(replace(kBase, "{name: right,", "{name: left,"), 11, "rooms[1]", "duplicate room name");
}

TEST(ScenarioLoader, SuccessTargetsMustExist) {
  expect_error(replace(kBase, "objects: [clock]", "objects: [clok]"), 22, "mission.success.objects[0]", "'clok'");
  expect_error(replace(kBase, "rooms: [left]", "rooms: [left, garage]"), 23, "mission.success.rooms[1]", "'garage'");
  expect_error(replace(kBase, "doors_opened: [d1]", "doors_opened: [d2]"), 24, "mission.success.doors_opened[0]", "'d2'");
}

TEST(ScenarioLoader, BudgetMustBePositive) {
  expect_error(replace(kBase, "budget_s: 900", "budget_s: 0"), 25, "mission.budget_s", "more than 0");
  expect_error(replace(kBase, "budget_s: 900", "budget_s: -5"), 25, "mission.budget_s", "more than 0");
}

TEST(ScenarioLoader, CollectsEveryError) {
  std::string t = replace(kBase, "class: clock", "class: clok");
  t = replace(t, "budget_s: 900", "budget_s: 0");
  t = replace(t, "state: closed}", "state: closed, x: 1}");
  t = replace(t, "  - [[5,0],[5,3]]", "  - [[5,-1],[5,3]]");
  const LoadResult r = load_scenario_text(t, "t.yaml");
  EXPECT_GE(r.errors.size(), 4u) << r.error_text();
  for (size_t i = 1; i < r.errors.size(); ++i) EXPECT_LE(r.errors[i - 1].line, r.errors[i].line);
}

TEST(ScenarioLoader, SyntaxErrorsDuplicateKeysAndMissingFiles) {
  expect_error(replace(kBase, "rooms:\n", "rooms: [\n"), 10, "document", "not valid YAML");
  expect_error(replace(kBase, "size: [10, 8]\n", "size: [10, 8]\nsize: [10, 8]\n"), 3, "size", "given twice");
  const LoadResult r = load_scenario_file("/nonexistent/dir/x.yaml");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].str().find("cannot open"), std::string::npos);
}

TEST(ScenarioLoader, OptionalObjectExtras) {
  const LoadResult r = load_scenario_text(
      replace(kBase, "size: [0.4, 0.1], height: 1.8}", "size: [0.4, 0.1], height: 1.8, yaw: 0.1, color: red, shows: \"10:10\"}"));
  ASSERT_TRUE(r.ok()) << r.error_text();
  EXPECT_EQ(r.scenario.objects[0].color, "red");
  EXPECT_EQ(r.scenario.objects[0].shows, "10:10");
  EXPECT_EQ(r.scenario.objects[0].yaw, 0.1);
}

TEST(ScenarioWriter, RoundTrip) {
  const LoadResult a = load_scenario_text(
      replace(kBase, "height: 1.8}", "height: 1.8, yaw: 0.25, color: \"dark red\", shows: \"3:45\"}"), "a.yaml");
  ASSERT_TRUE(a.ok()) << a.error_text();
  const std::string y1 = write_scenario_yaml(a.scenario);
  const LoadResult b = load_scenario_text(y1, "b.yaml");
  ASSERT_TRUE(b.ok()) << b.error_text() << y1;
  EXPECT_EQ(write_scenario_yaml(b.scenario), y1);
  const Scenario &s = a.scenario, &t = b.scenario;
  EXPECT_EQ(t.name, s.name);
  ASSERT_EQ(t.walls.size(), s.walls.size());
  for (size_t i = 0; i < s.walls.size(); ++i)
    for (size_t k = 0; k < s.walls[i].points.size(); ++k) {
      EXPECT_EQ(t.walls[i].points[k].x, s.walls[i].points[k].x);
      EXPECT_EQ(t.walls[i].points[k].y, s.walls[i].points[k].y);
    }
  EXPECT_EQ(t.doors[0].id, s.doors[0].id);
  EXPECT_EQ(t.doors[0].b.y, s.doors[0].b.y);
  EXPECT_EQ(t.rooms[1].type, s.rooms[1].type);
  EXPECT_EQ(t.objects[0].yaw, 0.25);
  EXPECT_EQ(t.objects[0].color, "dark red");
  EXPECT_EQ(t.objects[0].shows, "3:45");
  EXPECT_EQ(t.objects[1].height, s.objects[1].height);
  EXPECT_EQ(t.robots[2].yaw, s.robots[2].yaw);
  EXPECT_EQ(t.mission.instruction, s.mission.instruction);
  EXPECT_EQ(t.mission.success.rooms, s.mission.success.rooms);
  EXPECT_EQ(t.mission.budget_s, s.mission.budget_s);
}

TEST(ScenarioLoader, ResolvesNamesInSearchDirs) {
  EXPECT_FALSE(resolve_scenario("no_such_scenario_xyz", {"/nonexistent"}));
  auto p = resolve_scenario("home", {"/nonexistent", "config/scenarios"});
  ASSERT_TRUE(p);
  EXPECT_EQ(*p, "config/scenarios/home.yaml");
}
