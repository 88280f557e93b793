#include <gtest/gtest.h>

#include "onboard/reasoning/contracts.hpp"
#include "onboard/reasoning/request_reader.hpp"
#include "test_helpers.hpp"

using namespace dvlc::onboard;
using test::keys;
using S = std::set<std::string>;

TEST(Contracts, RoomClassificationFieldNames) {
  RoomClassificationRequest r;
  r.areas.push_back({"3", 4.0, 2.5, {"sofa,1.0,2.0", "tv,3.0,0.5"}});
  auto q = make_request(1, r);
  EXPECT_EQ(q.type, PromptType::RoomClassification);
  EXPECT_EQ(keys(q.user), S({"areas"}));
  const Json& a = q.user["areas"][0];
  EXPECT_EQ(keys(a), S({"id", "dimensions", "objects"}));
  EXPECT_EQ(keys(a["dimensions"]), S({"width", "height", "unit"}));
  EXPECT_EQ(a["id"], "3");
  EXPECT_DOUBLE_EQ(a["dimensions"]["width"].get<double>(), 4.0);
  EXPECT_EQ(a["objects"][1], "tv,3.0,0.5");
  auto back = read_room_classification(q);
  ASSERT_EQ(back.areas.size(), 1u);
  EXPECT_DOUBLE_EQ(back.areas[0].height, 2.5);
}

TEST(Contracts, PlaceSelectionFieldNames) {
  PlaceSelectionRequest r{"Find the garage", {{0, "a garage with a car"}}, {{5, "clock"}}};
  auto q = make_request(0, r);
  EXPECT_EQ(keys(q.user), S({"overall_task", "explored_rooms", "detected_objects"}));
  EXPECT_EQ(keys(q.user["explored_rooms"][0]), S({"room_id", "room_description"}));
  EXPECT_EQ(keys(q.user["detected_objects"][0]), S({"object_id", "object_description"}));
  EXPECT_TRUE(q.user["explored_rooms"][0]["room_id"].is_number_integer());
}

TEST(Contracts, AllocationFieldNames) {
  AllocationRequest r{1, "Find the clock", test::home_team(), {"Find the clock"}};
  auto leader = make_leader_request(r);
  auto follower = make_follower_request(r, true);
  EXPECT_EQ(leader.type, PromptType::LeaderDecomposition);
  EXPECT_EQ(follower.type, PromptType::FollowerReview);
  EXPECT_TRUE(follower.manipulator_variant);
  for (const auto* q : {&leader, &follower}) {
    EXPECT_EQ(keys(q->user), S({"my_id", "overall_task", "swarm_situations", "task_assign_chat"}));
    EXPECT_EQ(keys(q->user["swarm_situations"][2]), S({"id", "robot_type", "description", "function"}));
    EXPECT_EQ(q->user["swarm_situations"][2]["function"][2], "open_door");
  }
  auto back = read_allocation(follower);
  EXPECT_EQ(back.my_id, 1);
  ASSERT_EQ(back.swarm.size(), 3u);
  EXPECT_TRUE(back.swarm[2].can("pick_up"));
  EXPECT_FALSE(back.swarm[0].can("pick_up"));
}

TEST(Contracts, ExplorationFieldNamesRequiredAndOptional) {
  ExplorationRequest r;
  r.candidate_ids = {1, 2};
  r.teammate_ids = {2};
  auto q = make_request(0, r);
  EXPECT_EQ(keys(q.user), S({"candidate_ids", "teammate_ids"}));
  EXPECT_TRUE(q.images.empty());
  r.overall_task = "Find the clock";
  r.pending_subtasks = {"find the clock"};
  r.room_descriptions = {{4, "a kitchen"}};
  r.candidate_rooms = {{1, 4}};
  r.minimap = test::blank(640, 480);
  q = make_request(0, r);
  EXPECT_EQ(keys(q.user), S({"candidate_ids", "teammate_ids", "overall_task", "pending_subtasks", "room_descriptions",
                             "candidate_rooms"}));
  EXPECT_EQ(keys(q.user["room_descriptions"][0]), S({"room_id", "description"}));
  EXPECT_EQ(keys(q.user["candidate_rooms"][0]), S({"id", "room_id"}));
  EXPECT_EQ(q.images.size(), 1u);
  auto back = read_exploration(q);
  EXPECT_EQ(back.candidate_ids, (std::vector<int>{1, 2}));
  EXPECT_EQ(back.candidate_rooms[0], (std::pair<int, int>{1, 4}));
}

TEST(Contracts, GroundingFieldNamesAndCamera) {
  GroundingRequest r{{"clock"}, 2, test::blank(32, 24)};
  auto q = make_request(0, r);
  EXPECT_EQ(keys(q.user), S({"object_need"}));
  EXPECT_EQ(q.camera, 2);
  EXPECT_EQ(q.images.size(), 1u);
}

TEST(Contracts, VerificationSummaryTerminationFieldNames) {
  std::vector<HistoryEntry> h{{0, "found clock at (3.1, 4.0)"}};
  std::vector<dvlc::hal::Image> imgs(5, test::blank(8, 8));
  auto v = make_request(0, VerificationRequest{0, "Find the clock", h, {imgs.begin(), imgs.begin() + 3}});
  EXPECT_EQ(keys(v.user), S({"my_id", "overall_task", "key_action_history"}));
  EXPECT_EQ(keys(v.user["key_action_history"][0]), S({"action_robot_id", "statement"}));
  EXPECT_EQ(v.images.size(), 3u);
  auto s = make_request(0, TaskSummaryRequest{0, "Find the clock", h, imgs});
  EXPECT_EQ(keys(s.user), S({"my_id", "overall_task", "key_action_history"}));
  EXPECT_EQ(s.images.size(), 4u) << "at most four images";
  auto t = make_request(0, TerminationRequest{0, "Find the clock", h, "no candidates left"});
  EXPECT_EQ(keys(t.user), S({"my_id", "overall_task", "key_action_history", "my_current_observation"}));
  EXPECT_EQ(read_termination(t).key_action_history[0].statement, "found clock at (3.1, 4.0)");
}

TEST(Contracts, BlockedDoorFieldNames) {
  auto q = make_request(1, BlockedDoorRequest{1, test::home_team(), 3, test::blank(8, 8)});
  EXPECT_EQ(keys(q.user), S({"my_id", "swarm_situations"}));
  EXPECT_EQ(q.camera, 3);
  EXPECT_EQ(swarm_ids(q), (std::set<int>{0, 1, 2}));
}

TEST(Contracts, ReplyJsonUsesContractNames) {
  EXPECT_EQ(keys(to_json(RoomClassificationReply{{{"1", "d", "Office"}}})["results"][0]), S({"id", "description", "areaType"}));
  EXPECT_EQ(keys(to_json(PlaceSelectionReply{-1, -1})), S({"action"}));
  EXPECT_EQ(keys(to_json(PlaceSelectionReply{1, 3})), S({"action", "id"}));
  EXPECT_EQ(keys(to_json(FollowerReply{true, ""})), S({"task_done", "task_assign_feedback"}));
  EXPECT_EQ(keys(to_json(GroundingReply{1, {1, 2, 3, 4}})), S({"action_type", "bounding_box"}));
  EXPECT_EQ(keys(to_json(VerificationReply{})), S({"found", "in_which_photo", "object"}));
  EXPECT_EQ(keys(to_json(BlockedDoorReply{})), S({"need_operate", "operation_robot_id", "bounding_box", "message"}));
  EXPECT_TRUE(to_json(BlockedDoorReply{})["operation_robot_id"].is_null());
  EXPECT_EQ(keys(to_json(TaskSummaryReply{})), S({"completed", "statement"}));
  EXPECT_EQ(keys(to_json(TerminationReply{})), S({"task_over", "task_over_reason"}));
}
