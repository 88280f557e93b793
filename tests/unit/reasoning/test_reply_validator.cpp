#include <gtest/gtest.h>

#include "onboard/reasoning/reply_validator.hpp"
#include "test_helpers.hpp"

using namespace dvlc::onboard;
using J = Json;

namespace {
Json P(const char* s) { return Json::parse(s); }
}  // namespace

TEST(ExtractJson, PlainFencedAndProse) {
  EXPECT_TRUE(extract_json_object(R"({"a": 1})").ok());
  auto f = extract_json_object("```json\n{\"explore_area_id\": 3}\n```");
  ASSERT_TRUE(f.ok()) << f.error;
  EXPECT_EQ((*f.value)["explore_area_id"], 3);
  auto p = extract_json_object("Sure! Here is my answer: {\"found\": true, \"object\": \"a {brace}\"} Hope it helps.");
  ASSERT_TRUE(p.ok()) << p.error;
  EXPECT_EQ((*p.value)["object"], "a {brace}");
  EXPECT_FALSE(extract_json_object("no json here").ok());
  EXPECT_FALSE(extract_json_object("[1,2,3]").ok());
  EXPECT_FALSE(extract_json_object("{\"a\": ").ok());
  EXPECT_FALSE(extract_json_object("").ok());
}

TEST(Validator, RoomClassification) {
  RoomClassificationRequest req;
  req.areas = {{"0", 3, 3, {}}, {"1", 3, 3, {}}};
  auto good = P(R"({"results":[{"id":"0","description":"a room","areaType":"Office"},
                               {"id":"1","description":"another","areaType":"Unknown"}]})");
  EXPECT_TRUE(parse_room_classification(good, req).ok()) << parse_room_classification(good, req).error;
  auto bad_type = good;
  bad_type["results"][0]["areaType"] = "Dungeon";
  EXPECT_FALSE(parse_room_classification(bad_type, req).ok());
  auto bad_id = good;
  bad_id["results"][1]["id"] = "7";
  EXPECT_FALSE(parse_room_classification(bad_id, req).ok());
  auto int_id = good;
  int_id["results"][0]["id"] = 0;
  EXPECT_FALSE(parse_room_classification(int_id, req).ok());
  auto missing = good;
  missing["results"].erase(1);
  EXPECT_FALSE(parse_room_classification(missing, req).ok());
  auto dup = good;
  dup["results"][1]["id"] = "0";
  EXPECT_FALSE(parse_room_classification(dup, req).ok());
  auto longdesc = good;
  longdesc["results"][0]["description"] = std::string(kMaxStatementChars + 1, 'x');
  EXPECT_FALSE(parse_room_classification(longdesc, req).ok());
  EXPECT_FALSE(parse_room_classification(P("[]"), req).ok());
}

TEST(Validator, PlaceSelection) {
  PlaceSelectionRequest req{"t", {{0, "r"}, {4, "r"}}, {{9, "clock"}}};
  EXPECT_TRUE(parse_place_selection(P(R"({"action":1,"id":4})"), req).ok());
  EXPECT_TRUE(parse_place_selection(P(R"({"action":2,"id":9})"), req).ok());
  EXPECT_TRUE(parse_place_selection(P(R"({"action":-1})"), req).ok());
  EXPECT_FALSE(parse_place_selection(P(R"({"action":1,"id":9})"), req).ok()) << "object id offered as room";
  EXPECT_FALSE(parse_place_selection(P(R"({"action":2,"id":4})"), req).ok());
  EXPECT_FALSE(parse_place_selection(P(R"({"action":1,"id":"4"})"), req).ok()) << "string id";
  EXPECT_FALSE(parse_place_selection(P(R"({"action":3,"id":4})"), req).ok());
  EXPECT_FALSE(parse_place_selection(P(R"({"action":"1","id":4})"), req).ok());
  EXPECT_FALSE(parse_place_selection(P(R"({"action":1})"), req).ok());
  EXPECT_FALSE(parse_place_selection(P(R"({"action":-1,"id":4})"), req).ok());
}

TEST(Validator, LeaderAndFollower) {
  EXPECT_TRUE(parse_leader(P(R"({"task_assign":"Find the clock"})")).ok());
  EXPECT_FALSE(parse_leader(P(R"({"task_assign":""})")).ok());
  EXPECT_FALSE(parse_leader(P(R"({"task_assign":["Find"]})")).ok());
  EXPECT_FALSE(parse_leader(Json{{"task_assign", std::string(kMaxStatementChars + 1, 'a')}}).ok());
  EXPECT_TRUE(parse_follower(P(R"({"task_done":true,"task_assign_feedback":""})")).ok());
  EXPECT_TRUE(parse_follower(P(R"({"task_done":false,"task_assign_feedback":"Missing target: garage."})")).ok());
  EXPECT_FALSE(parse_follower(P(R"({"task_done":"true","task_assign_feedback":""})")).ok()) << "string boolean";
  EXPECT_FALSE(parse_follower(P(R"({"task_done":1,"task_assign_feedback":""})")).ok());
  EXPECT_FALSE(parse_follower(P(R"({"task_done":false,"task_assign_feedback":""})")).ok());
  EXPECT_FALSE(parse_follower(P(R"({"task_done":true})")).ok());
  EXPECT_FALSE(parse_follower(Json{{"task_done", false}, {"task_assign_feedback", std::string(kMaxShortChars + 1, 'a')}}).ok());
}

TEST(Validator, Exploration) {
  ExplorationRequest req;
  req.candidate_ids = {3, 5};
  EXPECT_TRUE(parse_exploration(P(R"({"explore_area_id":5})"), req).ok());
  EXPECT_FALSE(parse_exploration(P(R"({"explore_area_id":4})"), req).ok());
  EXPECT_FALSE(parse_exploration(P(R"({"explore_area_id":"5"})"), req).ok());
  EXPECT_FALSE(parse_exploration(P(R"({"explore_area_id":5.0})"), req).ok());
  EXPECT_FALSE(parse_exploration(P(R"({"explore_area_id":null})"), req).ok());
  EXPECT_FALSE(parse_exploration(P(R"({})"), req).ok());
  EXPECT_TRUE(parse_exploration(P(R"({"explore_area_id":3,"why":"closest"})"), req).ok()) << "extra fields tolerated";
}

TEST(Validator, Grounding) {
  EXPECT_TRUE(parse_grounding(P(R"({"action_type":0,"bounding_box":[10,10,20,30]})"), 320, 240).ok());
  EXPECT_TRUE(parse_grounding(P(R"({"action_type":1,"bounding_box":[0,0,320,240]})"), 320, 240).ok());
  EXPECT_FALSE(parse_grounding(P(R"({"action_type":2,"bounding_box":[10,10,20,30]})"), 320, 240).ok());
  EXPECT_FALSE(parse_grounding(P(R"({"action_type":0,"bounding_box":[10,10,10,30]})"), 320, 240).ok()) << "empty";
  EXPECT_FALSE(parse_grounding(P(R"({"action_type":0,"bounding_box":[30,10,20,30]})"), 320, 240).ok()) << "inverted";
  EXPECT_FALSE(parse_grounding(P(R"({"action_type":0,"bounding_box":[10,10,321,30]})"), 320, 240).ok()) << "outside";
  EXPECT_FALSE(parse_grounding(P(R"({"action_type":0,"bounding_box":[-1,10,20,30]})"), 320, 240).ok());
  EXPECT_FALSE(parse_grounding(P(R"({"action_type":0,"bounding_box":[10,10,20]})"), 320, 240).ok());
  EXPECT_FALSE(parse_grounding(P(R"({"action_type":0,"bounding_box":[10.5,10,20,30]})"), 320, 240).ok());
  EXPECT_FALSE(parse_grounding(P(R"({"action_type":0})"), 320, 240).ok());
  EXPECT_FALSE(parse_grounding(P(R"({"action_type":0,"bounding_box":[1,1,5,5]})"), 0, 0).ok()) << "no image";
}

TEST(Validator, Verification) {
  EXPECT_TRUE(parse_verification(P(R"({"found":true,"in_which_photo":[0,2],"object":"clock"})"), 3).ok());
  EXPECT_TRUE(parse_verification(P(R"({"found":false,"in_which_photo":[],"object":""})"), 3).ok());
  EXPECT_FALSE(parse_verification(P(R"({"found":true,"in_which_photo":[3],"object":"clock"})"), 3).ok());
  EXPECT_FALSE(parse_verification(P(R"({"found":true,"in_which_photo":[-1],"object":"clock"})"), 3).ok());
  EXPECT_FALSE(parse_verification(P(R"({"found":true,"in_which_photo":[],"object":"clock"})"), 3).ok());
  EXPECT_FALSE(parse_verification(P(R"({"found":true,"in_which_photo":[1,1],"object":"clock"})"), 3).ok());
  EXPECT_FALSE(parse_verification(P(R"({"found":true,"in_which_photo":[1],"object":""})"), 3).ok());
  EXPECT_FALSE(parse_verification(P(R"({"found":"true","in_which_photo":[1],"object":"clock"})"), 3).ok());
  EXPECT_FALSE(parse_verification(P(R"({"found":false,"in_which_photo":[1],"object":""})"), 3).ok());
  EXPECT_FALSE(parse_verification(P(R"({"found":true,"in_which_photo":["1"],"object":"clock"})"), 3).ok());
  EXPECT_FALSE(parse_verification(P(R"({"found":true,"in_which_photo":1,"object":"clock"})"), 3).ok());
}

TEST(Validator, BlockedDoor) {
  const std::set<int> team{0, 1, 2};
  EXPECT_TRUE(parse_blocked_door(P(R"({"need_operate":true,"operation_robot_id":2,"bounding_box":[10,10,50,200],"message":"open it"})"), team, 320, 240).ok());
  EXPECT_TRUE(parse_blocked_door(P(R"({"need_operate":false,"operation_robot_id":null,"bounding_box":[0,0,0,0],"message":""})"), team, 320, 240).ok());
  EXPECT_FALSE(parse_blocked_door(P(R"({"need_operate":true,"operation_robot_id":7,"bounding_box":[10,10,50,200],"message":""})"), team, 320, 240).ok()) << "not in team";
  EXPECT_FALSE(parse_blocked_door(P(R"({"need_operate":true,"operation_robot_id":null,"bounding_box":[10,10,50,200],"message":""})"), team, 320, 240).ok());
  EXPECT_FALSE(parse_blocked_door(P(R"({"need_operate":true,"operation_robot_id":"2","bounding_box":[10,10,50,200],"message":""})"), team, 320, 240).ok());
  EXPECT_FALSE(parse_blocked_door(P(R"({"need_operate":true,"operation_robot_id":2,"bounding_box":[10,10,50,300],"message":""})"), team, 320, 240).ok()) << "box outside";
  EXPECT_FALSE(parse_blocked_door(P(R"({"need_operate":true,"operation_robot_id":2,"bounding_box":[0,0,0,0],"message":""})"), team, 320, 240).ok()) << "empty box";
  EXPECT_FALSE(parse_blocked_door(P(R"({"need_operate":false,"operation_robot_id":2,"bounding_box":[0,0,0,0],"message":""})"), team, 320, 240).ok());
  EXPECT_FALSE(parse_blocked_door(P(R"({"need_operate":false,"operation_robot_id":null,"bounding_box":[1,1,5,5],"message":""})"), team, 320, 240).ok());
  EXPECT_FALSE(parse_blocked_door(P(R"({"need_operate":"false","operation_robot_id":null,"bounding_box":[0,0,0,0],"message":""})"), team, 320, 240).ok());
  EXPECT_FALSE(parse_blocked_door(P(R"({"need_operate":false,"bounding_box":[0,0,0,0],"message":""})"), team, 320, 240).ok());
  EXPECT_FALSE(parse_blocked_door(Json{{"need_operate", false}, {"operation_robot_id", nullptr}, {"bounding_box", {0, 0, 0, 0}},
                                       {"message", std::string(kMaxShortChars + 1, 'm')}},
                                  team, 320, 240).ok());
}

TEST(Validator, SummaryAndTermination) {
  EXPECT_TRUE(parse_task_summary(P(R"({"completed":false,"statement":"robot 0 found clock"})")).ok());
  EXPECT_FALSE(parse_task_summary(P(R"({"completed":"no","statement":"x"})")).ok());
  EXPECT_FALSE(parse_task_summary(Json{{"completed", true}, {"statement", std::string(kMaxStatementChars + 1, 's')}}).ok());
  EXPECT_TRUE(parse_termination(P(R"({"task_over":true,"task_over_reason":"all found"})")).ok());
  EXPECT_FALSE(parse_termination(P(R"({"task_over":true,"reason":"all found"})")).ok()) << "wrong field name";
  EXPECT_FALSE(parse_termination(P(R"({"task_over":"true","task_over_reason":""})")).ok());
}

TEST(Validator, ValidateReplyDispatchesOnTheRequest) {
  ExplorationRequest ex;
  ex.candidate_ids = {1, 2};
  auto q = make_request(0, ex);
  EXPECT_EQ(validate_reply(q, P(R"({"explore_area_id":2})"), {}), "");
  EXPECT_NE(validate_reply(q, P(R"({"explore_area_id":9})"), {}), "");
  auto g = make_request(0, GroundingRequest{{"clock"}, 0, test::blank(64, 48)});
  EXPECT_EQ(validate_reply(g, P(R"({"action_type":0,"bounding_box":[1,1,64,48]})"), {}), "");
  EXPECT_NE(validate_reply(g, P(R"({"action_type":0,"bounding_box":[1,1,65,48]})"), {}), "");
  auto b = make_request(0, BlockedDoorRequest{0, test::home_team(), 0, test::blank(64, 48)});
  const char* door = R"({"need_operate":true,"operation_robot_id":2,"bounding_box":[1,1,20,40],"message":""})";
  EXPECT_EQ(validate_reply(b, P(door), {}), "") << "team read from swarm_situations";
  EXPECT_NE(validate_reply(b, P(door), {0, 1}), "") << "explicit team wins";
  std::vector<dvlc::hal::Image> two(2, test::blank(8, 8));
  auto v = make_request(0, VerificationRequest{0, "Find the clock", {}, two});
  EXPECT_EQ(validate_reply(v, P(R"({"found":true,"in_which_photo":[1],"object":"clock"})"), {}), "");
  EXPECT_NE(validate_reply(v, P(R"({"found":true,"in_which_photo":[2],"object":"clock"})"), {}), "");
  auto p = make_request(0, PlaceSelectionRequest{"t", {{3, "x"}}, {}});
  EXPECT_NE(validate_reply(p, P(R"({"action":1,"id":4})"), {}), "");
  EXPECT_NE(validate_reply(p, P("17"), {}), "") << "not an object";
}
