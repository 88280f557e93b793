// The capability scenario keys (loader, validator, writer), the scorer's
// pick and time checks, and the world's pick rule.
#include <gtest/gtest.h>

#include "capability_scene.hpp"
#include "sim_hal/world/mission_scorer.hpp"
#include "hal/attribute_colours.hpp"
#include "sim_hal/world/scenario_writer.hpp"

using namespace dvlc;
using test::room_yaml;

namespace {

const char* kObjects = R"(  - {name: table, class: table, position: [3.0, 4.0], size: [1.8, 0.8], height: 0.75}
  - {name: red_cup, class: cup, position: [3.0, 3.75], size: [0.16, 0.16], height: 0.87, color: red}
  - {name: blue_cup, class: cup, position: [3.6, 3.75], size: [0.16, 0.16], height: 0.87, color: blue}
  - {name: clock, class: clock, position: [3.0, 5.85], size: [0.4, 0.1], height: 1.8, shows: "3:40"})";

sim::LoadResult load(const std::string& objects, const std::string& success) {
  return sim::load_scenario_text(room_yaml(objects, success), "cap.yaml");
}

// The first error naming `field`, or nullptr.
const sim::ScenarioError* error_on(const sim::LoadResult& r, const std::string& field) {
  for (const auto& e : r.errors)
    if (e.field == field) return &e;
  return nullptr;
}

}  // namespace

TEST(CapabilityKeys, LoadAndRoundTrip) {
  auto r = load(kObjects, "picked: [red_cup]\n    report_time: [clock]");
  ASSERT_TRUE(r.ok()) << r.error_text();
  const auto& s = r.scenario;
  EXPECT_EQ(s.find_object("red_cup")->color, "red");
  EXPECT_EQ(s.find_object("clock")->shows, "3:40");
  EXPECT_EQ(s.mission.success.picked, std::vector<std::string>{"red_cup"});
  EXPECT_EQ(s.mission.success.report_time, std::vector<std::string>{"clock"});
  auto again = sim::load_scenario_text(sim::write_scenario_yaml(s), "again.yaml");
  ASSERT_TRUE(again.ok()) << again.error_text();
  EXPECT_EQ(again.scenario.mission.success.picked, s.mission.success.picked);
  EXPECT_EQ(again.scenario.mission.success.report_time, s.mission.success.report_time);
  EXPECT_EQ(again.scenario.find_object("red_cup")->color, "red");
  // The base format (no new key) still loads, and writes no new key.
  auto base = load(kObjects, "objects: [clock]");
  ASSERT_TRUE(base.ok()) << base.error_text();
  EXPECT_EQ(sim::write_scenario_yaml(base.scenario).find("picked"), std::string::npos);
}

TEST(CapabilityKeys, ErrorsNameFileLineAndField) {
  // Objects start on line 8 of room_yaml.
  auto r = load("  - {name: cup, class: cup, position: [3.0, 3.0], color: chartreuse}", "objects: []");
  const auto* e = error_on(r, "objects[0].color");
  ASSERT_TRUE(e) << r.error_text();
  EXPECT_EQ(e->line, 8);
  EXPECT_EQ(e->file, "cap.yaml");
  EXPECT_NE(e->message.find("red"), std::string::npos) << "lists the colours it can paint";

  r = load("  - {name: clock, class: clock, position: [3.0, 5.85], size: [0.4, 0.1], shows: \"13:75\"}", "objects: []");
  ASSERT_TRUE(error_on(r, "objects[0].shows")) << r.error_text();
  EXPECT_EQ(error_on(r, "objects[0].shows")->line, 8);
  r = load("  - {name: cup, class: cup, position: [3.0, 3.0], shows: \"3:40\"}", "objects: []");
  ASSERT_TRUE(error_on(r, "objects[0].shows")) << "only clocks show a time";

  r = load(kObjects, "picked: [green_cup]");
  ASSERT_TRUE(error_on(r, "mission.success.picked[0]")) << r.error_text();
  EXPECT_GT(error_on(r, "mission.success.picked[0]")->line, 8);
  r = load(kObjects, "report_time: [red_cup]");
  ASSERT_TRUE(error_on(r, "mission.success.report_time[0]")) << "a clock that shows a time";
  r = load(kObjects, "pickd: [red_cup]");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error_text().find("pickd"), std::string::npos);
}

TEST(CapabilityKeys, ShippedTasksLoad) {
  for (const char* name : {"appearance_grasp", "relation_grasp", "clock_reading"}) {
    const std::string path = std::string(DVLC_SOURCE_DIR) + "/config/scenarios/capability/" + name + ".yaml";
    auto r = sim::load_scenario_file(path);
    EXPECT_TRUE(r.ok()) << r.error_text();
    EXPECT_EQ(r.scenario.name, name);
    EXPECT_FALSE(r.scenario.mission.success.picked.empty() && r.scenario.mission.success.report_time.empty());
  }
}

TEST(CapabilityScorer, PicksMustBeTheRightItem) {
  auto r = load(kObjects, "picked: [red_cup]");
  ASSERT_TRUE(r.ok()) << r.error_text();
  sim::MissionEvidence ev;
  ev.termination_s = 50;
  auto s = sim::score_mission(r.scenario, ev);
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.missing, std::vector<std::string>{"red_cup"});
  ev.picks.push_back({"red_cup", 2, 40});
  s = sim::score_mission(r.scenario, ev);
  EXPECT_TRUE(s.success);
  ASSERT_EQ(s.picked.size(), 1u);
  EXPECT_EQ(s.picked[0].by, 2);
  EXPECT_DOUBLE_EQ(*s.completion_time_s, 50);
  ev.picks.push_back({"blue_cup", 2, 45});  // and the wrong one as well
  s = sim::score_mission(r.scenario, ev);
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.failure_stage, "bad_grounding");
  ev.picks = {{"blue_cup", 2, 45}};  // only the wrong one
  s = sim::score_mission(r.scenario, ev);
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.failure_stage, "bad_grounding");
}

TEST(CapabilityScorer, ReportedTimeWithinFiveMinutes) {
  auto r = load(kObjects, "report_time: [clock]");
  ASSERT_TRUE(r.ok()) << r.error_text();
  sim::MissionEvidence ev;
  ev.termination_s = 50;  // within the 60 s budget
  auto with = [&](const std::string& label, sim::Vec2 at = {3.0, 5.6}) {
    ev.reports = {{0, 40, label, at, false}};
    return sim::score_mission(r.scenario, ev);
  };
  EXPECT_TRUE(with("clock showing 3:42").success);
  EXPECT_TRUE(with("clock showing 3:36").success);
  EXPECT_FALSE(with("clock").success);                       // found, not read
  EXPECT_EQ(with("clock showing 3:50").failure_stage, "bad_grounding");
  EXPECT_FALSE(with("clock showing 9:40").success);
  EXPECT_FALSE(with("clock showing 3:40", {1.0, 1.0}).success);  // not where the clock is
  EXPECT_FALSE(with("sofa showing 3:40").success);
  EXPECT_EQ(sim::time_in_text("clock showing 12:05 at (1.0, 2.0)"), "12:05");
  EXPECT_EQ(sim::time_in_text("at 9:5"), std::nullopt);
  EXPECT_EQ(sim::time_in_text("123:45 no"), std::nullopt);
  EXPECT_EQ(hal::dial_difference({12, 58}, {1, 2}), 4);
}

namespace {
// A bare hand: an end effector and a gripper the test moves.
class Hand final : public sim::Body {
 public:
  Hand() : Body(7) {}
  sim::BodyType type() const override { return sim::BodyType::MobileManipulator; }
  hal::Pose pose() const override { return {1, 1, 0, 0}; }
  void set_pose(const hal::Pose&) override {}
  double radius() const override { return 0.3; }
  sim::Vec2 velocity() const override { return {}; }
  void step(double, sim::World&) override {}
  std::optional<sim::Vec3> end_effector() const override { return ee; }
  bool gripper_closed() const override { return closed; }
  sim::Vec3 ee{};
  bool closed = false;
};
}  // namespace

TEST(PickRule, ClosingTheGripperAtAnItemPicksIt) {
  auto r = load(kObjects, "picked: [red_cup]");
  ASSERT_TRUE(r.ok());
  sim::World world(r.scenario);
  auto& hand = static_cast<Hand&>(world.add_body(std::make_unique<Hand>()));
  auto picks = [&] {
    std::vector<std::string> v;
    for (const auto& e : world.events())
      if (e.kind == sim::WorldEvent::Kind::Picked) v.push_back(e.what);
    return v;
  };
  // Closing in the air or on the table (furniture, not an item) picks nothing.
  hand.ee = {3.0, 3.3, 0.8};
  hand.closed = true;
  world.step();
  hand.ee = {2.2, 4.0, 0.74};
  hand.closed = false;
  world.step();
  hand.closed = true;
  world.step();
  EXPECT_TRUE(picks().empty());
  // Held closed while moving onto the cup: no closing edge, no pick.
  hand.ee = {3.0, 3.75, 0.82};
  world.step();
  EXPECT_TRUE(picks().empty());
  // Open, then close at the cup: picked, once.
  hand.closed = false;
  world.step();
  hand.closed = true;
  world.step();
  EXPECT_EQ(picks(), std::vector<std::string>{"red_cup"});
  EXPECT_TRUE(world.picked(1));
  hand.closed = false;
  world.step();
  hand.closed = true;
  world.step();
  EXPECT_EQ(picks().size(), 1u);
}
