#include <gtest/gtest.h>

#include "onboard/mapping/minimap_legend.hpp"
#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/reply_validator.hpp"
#include "onboard/reasoning/task_language.hpp"
#include "test_helpers.hpp"

using namespace dvlc::onboard;
namespace mm = dvlc::onboard::minimap;

namespace {

size_t words(const std::string& s) { return test::word_count(s); }

// A mini-map drawn with the legend: room A (pink) holds the robot; room B
// above it is explored but walled off from A; white elsewhere.
struct Minimap {
  dvlc::hal::Image img = test::blank(mm::kWidth, mm::kHeight, mm::kUnknown);
  Minimap() {
    test::fill(img, 100, 150, 300, 300, mm::kExplored);  // room A
    test::fill(img, 100, 60, 300, 140, mm::kExplored);   // room B
    test::fill(img, 95, 140, 305, 150, mm::kWall);       // wall between them
  }
  void square(int id, int u, int v) {
    const int h = mm::kCandidateHalfSize;
    test::fill(img, u - h, v - h, u + h + 1, v + h + 1, mm::candidate_colour(id));
  }
  void cross(int u, int v, dvlc::hal::Rgb c) {
    test::fill(img, u - 6, v - 1, u + 7, v + 2, c);
    test::fill(img, u - 1, v - 6, u + 2, v + 7, c);
  }
};

}  // namespace

TEST(BuiltinExploration, NearestReachableNonTeammateCandidate) {
  Minimap m;
  m.cross(150, 200, mm::kSelf);
  m.square(1, 260, 260);  // reachable, ~125 px away
  m.square(2, 175, 215);  // nearest, but a teammate's target
  m.square(3, 150, 115);  // nearer in a straight line, behind the wall
  m.cross(240, 100, mm::kTeammate);
  ExplorationRequest r;
  r.candidate_ids = {1, 2, 3};
  r.teammate_ids = {2, 9};
  r.minimap = m.img;
  const auto scores = score_candidates(r);
  ASSERT_EQ(scores.size(), 3u);
  EXPECT_TRUE(scores[0].visible && scores[0].reachable);
  EXPECT_TRUE(scores[1].teammate);
  EXPECT_TRUE(scores[2].visible);
  EXPECT_FALSE(scores[2].reachable);
  EXPECT_EQ(builtin_exploration(r).explore_area_id, 1);
  // The same request through the ImmediateAnswerer gives a valid reply.
  BuiltinReasoner b;
  auto q = make_request(0, r);
  auto reply = b.answer(q);
  EXPECT_EQ(validate_reply(q, reply.reply, {}), "");
  EXPECT_EQ(reply.reply["explore_area_id"], 1);
}

TEST(BuiltinExploration, TeammateIdOnlyWhenNothingElse) {
  Minimap m;
  m.cross(150, 200, mm::kSelf);
  m.square(2, 175, 215);
  ExplorationRequest r;
  r.candidate_ids = {2};
  r.teammate_ids = {2};
  r.minimap = m.img;
  EXPECT_EQ(builtin_exploration(r).explore_area_id, 2);
}

TEST(BuiltinExploration, PrefersExpansionIntoUnknownAndTaskRooms) {
  // Room A widened so that both squares' rings (kUnknownRingPx) lie in
  // explored space: distance alone decides.
  static_assert(kUnknownRingPx <= 120, "the squares' rings must fit in the widened room");
  Minimap t;
  test::fill(t.img, 20, 150, 380, 300, mm::kExplored);
  t.cross(200, 225, mm::kSelf);
  t.square(4, 140, 225);
  t.square(5, 260, 225);
  ExplorationRequest tie;
  tie.candidate_ids = {5, 4};
  tie.minimap = t.img;
  EXPECT_EQ(builtin_exploration(tie).explore_area_id, 4) << "a tie goes to the smaller id";

  Minimap m;
  test::fill(m.img, 20, 150, 380, 300, mm::kExplored);
  m.cross(200, 225, mm::kSelf);
  m.square(4, 140, 225);  // 60 px west
  m.square(5, 250, 225);  // 50 px east: nearer
  ExplorationRequest r;
  r.candidate_ids = {4, 5};
  r.minimap = m.img;
  EXPECT_EQ(builtin_exploration(r).explore_area_id, 5);
  r.overall_task = "Find the clock and the garage";
  r.room_descriptions = {{0, "A rectangular area containing a car and a toolbox. It looks like a garage."},
                         {1, "A square-shaped area containing a bed."}};
  r.candidate_rooms = {{4, 0}, {5, 1}};
  EXPECT_EQ(builtin_exploration(r).explore_area_id, 4) << "the garage side relates to the task";
  r.overall_task = "Find the clock";
  r.room_descriptions = {{0, "A bedroom."}, {1, "A garage with no clock, nothing relevant left."}};
  EXPECT_EQ(builtin_exploration(r).explore_area_id, 4) << "a room said to lack the targets is avoided";
  r.room_descriptions = {{0, "A bedroom."}, {1, "A garage."}};
  EXPECT_EQ(builtin_exploration(r).explore_area_id, 5) << "an unrelated description changes nothing";
  r.room_descriptions = {{0, "Still to do: clock. Robot 1: found clock at (3.5, 4.0). Photo 0: bed."},
                         {1, "Photo 0: sofa."}};
  EXPECT_EQ(builtin_exploration(r).explore_area_id, 5)
      << "the task's progress and a teammate's report do not say the clock is in room 0";
  r.room_descriptions = {{0, "Photo 0: bed, clock. Photo 1: nothing notable."}, {1, "Photo 0: sofa."}};
  EXPECT_EQ(builtin_exploration(r).explore_area_id, 4) << "a clock in view; the empty photo does not negate it";
  // Expansion: a candidate at the room's edge next to white pixels wins over an inner one.
  Minimap e;
  e.cross(200, 225, mm::kSelf);
  e.square(6, 150, 225);   // 50 px, all pink around
  e.square(7, 200, 292);   // 67 px, at the room's lower edge
  ExplorationRequest x;
  x.candidate_ids = {6, 7};
  x.minimap = e.img;
  const auto s = score_candidates(x);
  EXPECT_GT(s[1].unknown_fraction, 0.2);
  EXPECT_EQ(builtin_exploration(x).explore_area_id, 7);
}

TEST(BuiltinExploration, NoMinimapStillAnswersFromTheOfferedSet) {
  ExplorationRequest r;
  r.candidate_ids = {8, 3};
  r.teammate_ids = {3};
  EXPECT_EQ(builtin_exploration(r).explore_area_id, 8);
}

TEST(BuiltinPlace, RoomObjectOrNothing) {
  PlaceSelectionRequest r{"Find the clock and the garage",
                          {{0, "A square area containing a bed."}, {3, "A rectangular area containing a car and a toolbox."}},
                          {{7, "sofa"}, {9, "clock"}}};
  auto a = builtin_place_selection(r);
  EXPECT_EQ(a.action, 1);
  EXPECT_EQ(a.id, 3);
  r.explored_rooms.pop_back();
  a = builtin_place_selection(r);
  EXPECT_EQ(a.action, 2);
  EXPECT_EQ(a.id, 9);
  r.detected_objects.pop_back();
  EXPECT_EQ(builtin_place_selection(r).action, -1);
  PlaceSelectionRequest wc{"Check the restroom", {{2, "It looks like a toilet."}}, {}};
  EXPECT_EQ(builtin_place_selection(wc).id, 2);
}

TEST(BuiltinRooms, AnswersEveryArea) {
  RoomClassificationRequest r{{{"0", 12, 2, {}}, {"1", 4, 4, {"toilet,1,1"}}}};
  auto q = make_request(0, r);
  auto reply = BuiltinReasoner().answer(q);
  EXPECT_EQ(validate_reply(q, reply.reply, {}), "");
  EXPECT_EQ(reply.reply["results"][0]["areaType"], "Corridor");
  EXPECT_EQ(reply.reply["results"][1]["areaType"], "Toilet");
}

TEST(BuiltinAllocation, LeaderUsesOnlyTeamOperations) {
  AllocationRequest r{0, "Find the clock and check the garage", test::home_team(), {}};
  auto l = builtin_leader(r);
  EXPECT_LE(words(l.task_assign), 25u);
  auto spec = parse_instruction(l.task_assign);
  bool clock = false, garage = false;
  for (const auto& t : spec.targets) {
    clock |= t.object_class == "clock";
    garage |= t.room_type == "Garage";
  }
  EXPECT_TRUE(clock && garage) << l.task_assign;
  r.overall_task = "Pick up the cup";
  EXPECT_NE(builtin_leader(r).task_assign.find("pick"), std::string::npos);
  r.swarm.pop_back();  // drones only: nobody can pick up or open doors
  l = builtin_leader(r);
  EXPECT_EQ(l.task_assign.find("pick"), std::string::npos) << l.task_assign;
  EXPECT_EQ(l.task_assign.find("open"), std::string::npos) << l.task_assign;
  EXPECT_NE(l.task_assign.find("cup"), std::string::npos);
  // Feedback about a missing target is honoured.
  r.overall_task = "Find the clock";
  r.task_assign_chat = {"Find the clock", "Missing target: stretcher."};
  EXPECT_NE(builtin_leader(r).task_assign.find("stretcher"), std::string::npos);
}

TEST(BuiltinAllocation, FollowerRejectsOnceThenAccepts) {
  std::vector<RobotDescription> drones{test::home_team()[0], test::home_team()[1]};
  AllocationRequest r{1, "Find the cup and pick it up", drones, {"Find the cup and pick it up"}};
  auto f = builtin_follower(r);
  EXPECT_FALSE(f.task_done);
  EXPECT_FALSE(f.feedback.empty());
  EXPECT_LE(words(f.feedback), 25u);
  r.task_assign_chat.push_back(f.feedback);
  r.task_assign_chat.push_back("Find the cup and pick it up");  // leader insists
  EXPECT_TRUE(builtin_follower(r).task_done) << "never repeat a feedback already in the chat";

  AllocationRequest m{2, "Find the clock and the garage", test::home_team(), {"Find the clock"}};
  f = builtin_follower(m);
  EXPECT_FALSE(f.task_done);
  EXPECT_NE(f.feedback.find("garage"), std::string::npos);
  m.task_assign_chat = {"Find the clock", f.feedback, "Find the clock, find the garage"};
  EXPECT_TRUE(builtin_follower(m).task_done);
  m.task_assign_chat = {"Find the clock, find the garage, open blocked doors"};
  EXPECT_TRUE(builtin_follower(m).task_done);
}

TEST(BuiltinMission, TerminationSingularAndPlural) {
  TerminationRequest t{0, "Find the clock and the garage", {{0, "found clock at (3.1, 4.0)"}}, ""};
  auto r = builtin_termination(t);
  EXPECT_FALSE(r.task_over);
  EXPECT_NE(r.reason.find("garage"), std::string::npos) << r.reason;
  t.key_action_history.push_back({1, "found room Garage at (2.0, 3.0)"});
  r = builtin_termination(t);
  EXPECT_TRUE(r.task_over);
  EXPECT_LT(words(r.reason), 10u);
  TerminationRequest p{0, "Search the ruins for victims", {{0, "found person at (1.0, 2.0)"}}, "3 candidates left"};
  EXPECT_FALSE(builtin_termination(p).task_over) << "more survivors may remain";
  p.my_current_observation = "In the corridor; no candidates left.";
  EXPECT_TRUE(builtin_termination(p).task_over);
  p.key_action_history.clear();
  EXPECT_FALSE(builtin_termination(p).task_over) << "none found yet";
  TerminationRequest d{0, "Find the clock and open the door", {{0, "found clock at (1, 1)"}, {2, "requested open_door at (8.0, 6.7)"}}, ""};
  EXPECT_FALSE(builtin_termination(d).task_over);
  d.key_action_history.push_back({2, "opened door at (8.0, 6.7)"});
  EXPECT_TRUE(builtin_termination(d).task_over);
}

// "all 2 victims": the instruction says how many; one found is not all, even
// with nothing left to explore (gen ruins_54: one survivor found, the other
// only glimpsed at an image edge, and the mission was declared over).
TEST(BuiltinMission, TerminationWaitsForTheNumberTheTaskNames) {
  TerminationRequest p{0, "Search for all 2 victims", {{0, "found person at (18.7, 13.4)"}},
                       "In the corridor; no candidates left."};
  auto r = builtin_termination(p);
  EXPECT_FALSE(r.task_over);
  EXPECT_NE(r.reason.find("victim"), std::string::npos) << r.reason;
  p.key_action_history.push_back({1, "found person at (16.9, 6.1)"});
  EXPECT_TRUE(builtin_termination(p).task_over);
  TerminationRequest b{0, "Find both chairs", {{0, "found chair at (1.0, 1.0)"}}, "no candidates left"};
  EXPECT_FALSE(builtin_termination(b).task_over);
  b.key_action_history.push_back({0, "found chair at (4.0, 1.0)"});
  EXPECT_TRUE(builtin_termination(b).task_over);
}

TEST(BuiltinMission, SummaryStatesCompletion) {
  TaskSummaryRequest s{0, "Find the clock and the garage", {{0, "found clock at (3.1, 4.0)"}}, {}};
  auto r = builtin_task_summary(s);
  EXPECT_FALSE(r.completed);
  EXPECT_LE(words(r.statement), 60u);
  EXPECT_NE(r.statement.find("found clock"), std::string::npos) << r.statement;
  EXPECT_NE(r.statement.find("garage"), std::string::npos) << r.statement;
  s.key_action_history.push_back({1, "the garage was found"});
  for (int i = 0; i < 40; ++i) s.key_action_history.push_back({2, "explored a room and saw a plant"});
  r = builtin_task_summary(s);
  EXPECT_TRUE(r.completed);
  EXPECT_LE(words(r.statement), 60u);
  EXPECT_TRUE(parse_task_summary(to_json(r)).ok());
}
