#include <gtest/gtest.h>

#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/reply_validator.hpp"
#include "onboard/reasoning/task_language.hpp"
#include "test_helpers.hpp"

using namespace dvlc::onboard;
using dvlc::hal::Image;

namespace {
constexpr int kW = 320, kH = 240;
std::vector<Image> four_grey() { return std::vector<Image>(4, test::blank(kW, kH)); }
void door(Image& img, int u, int v, int w, int h, bool handle = true) {
  test::fill(img, u, v, u + w, v + h, dvlc::hal::kClosedDoorColour);
  if (handle) test::fill(img, u + w - 12, v + h / 2, u + w - 6, v + h / 2 + 6, dvlc::hal::kDoorHandleColour);
}
}  // namespace

TEST(BuiltinVerification, FindsTheClockInTheRightPhoto) {
  auto imgs = four_grey();
  test::fill(imgs[2], 100, 50, 120, 70, test::class_colour("clock"));  // 400 px
  test::fill(imgs[3], 10, 10, 14, 14, test::class_colour("clock"));    // 16 px: too small to be sure
  test::fill(imgs[0], 200, 100, 240, 140, test::class_colour("sofa")); // not a target
  VerificationRequest r{0, "Find the clock and the garage", {}, imgs};
  auto v = builtin_verification(r);
  EXPECT_TRUE(v.found);
  EXPECT_EQ(v.in_which_photo, (std::vector<int>{2}));
  EXPECT_EQ(v.object, "clock");
  auto q = make_request(0, r);
  EXPECT_EQ(validate_reply(q, BuiltinReasoner().answer(q).reply, {}), "");
  test::fill(imgs[1], 0, 100, 25, 130, test::class_colour("clock"));  // 750 px at the border: clear enough
  r.images = imgs;
  EXPECT_EQ(builtin_verification(r).in_which_photo, (std::vector<int>{1, 2}));
  // Found once already: a singular target is not found again.
  r.key_action_history = {{1, "found clock at (3.1, 4.0)"}};
  EXPECT_FALSE(builtin_verification(r).found);
  EXPECT_TRUE(builtin_verification(r).in_which_photo.empty());
}

TEST(BuiltinVerification, PluralTargetsMayBeFoundAgainAndSynonymsCount) {
  auto imgs = four_grey();
  test::fill(imgs[0], 50, 60, 70, 140, test::class_colour("person"));
  VerificationRequest r{0, "Search the ruins for survivors", {{2, "found person at (4.0, 5.0)"}}, imgs};
  auto v = builtin_verification(r);
  EXPECT_TRUE(v.found);
  EXPECT_EQ(v.object, "person");
  EXPECT_EQ(v.in_which_photo, (std::vector<int>{0}));
  VerificationRequest none{0, "Find the stretcher", {}, imgs};
  EXPECT_FALSE(builtin_verification(none).found);
  VerificationRequest tv{0, "Locate the television", {}, four_grey()};
  test::fill(tv.images[3], 100, 100, 160, 140, test::class_colour("tv"));
  EXPECT_EQ(builtin_verification(tv).in_which_photo, (std::vector<int>{3}));
}

TEST(BuiltinGrounding, BoxAroundTheLargestBlobOfTheClass) {
  Image img = test::blank(kW, kH);
  test::fill(img, 100, 50, 120, 70, test::class_colour("clock"));
  test::fill(img, 10, 10, 14, 14, test::class_colour("clock"));
  test::fill(img, 200, 100, 260, 200, test::class_colour("sofa"));
  GroundingRequest r{{"clock"}, 1, img};
  auto g = builtin_grounding(r);
  EXPECT_EQ(g.action_type, 0);
  EXPECT_EQ(g.box.x_min, 100);
  EXPECT_EQ(g.box.y_min, 50);
  EXPECT_EQ(g.box.x_max, 120);
  EXPECT_EQ(g.box.y_max, 70);
  auto q = make_request(0, r);
  EXPECT_EQ(validate_reply(q, BuiltinReasoner().answer(q).reply, {}), "");
  auto couch = builtin_grounding({{"pick up the couch"}, 0, img});
  EXPECT_EQ(couch.action_type, 1);
  EXPECT_EQ(couch.box.x_min, 200);
  EXPECT_EQ(couch.box.y_max, 200);
  Image d = test::blank(kW, kH);
  door(d, 130, 60, 60, 150);
  auto gd = builtin_grounding({{"closed door"}, 0, d});
  EXPECT_EQ(gd.action_type, 1);
  EXPECT_EQ(gd.box.x_min, 130);
  EXPECT_EQ(gd.box.x_max, 190);
  // Nothing of the class visible: still a valid box (the image centre).
  auto miss = builtin_grounding({{"wheelchair"}, 0, img});
  EXPECT_TRUE(parse_grounding(to_json(miss), kW, kH).ok());
}

TEST(BuiltinBlockedDoor, ClosedPanelGoesToTheManipulator) {
  Image img = test::blank(kW, kH);
  door(img, 130, 60, 60, 150);
  BlockedDoorRequest r{0, test::home_team(), 0, img};
  auto b = builtin_blocked_door(r);
  ASSERT_TRUE(b.need_operate);
  EXPECT_EQ(b.operation_robot_id, 2);
  EXPECT_EQ(b.box.x_min, 130);
  EXPECT_EQ(b.box.y_min, 60);
  EXPECT_EQ(b.box.x_max, 190);
  EXPECT_EQ(b.box.y_max, 210);
  EXPECT_LT(test::word_count(b.message), 15u);
  auto q = make_request(0, r);
  EXPECT_EQ(validate_reply(q, BuiltinReasoner().answer(q).reply, {}), "");
  r.my_id = 2;
  EXPECT_EQ(builtin_blocked_door(r).operation_robot_id, 2) << "my_id first when it can";
  // No door, or a small panel far away, or nobody able to open it: false.
  BlockedDoorRequest open{0, test::home_team(), 0, test::blank(kW, kH)};
  auto n = builtin_blocked_door(open);
  EXPECT_FALSE(n.need_operate);
  EXPECT_FALSE(n.operation_robot_id.has_value());
  EXPECT_TRUE(parse_blocked_door(to_json(n), {0, 1, 2}, kW, kH).ok());
  Image far = test::blank(kW, kH);
  door(far, 150, 100, 14, 40, false);
  EXPECT_FALSE(builtin_blocked_door({0, test::home_team(), 0, far}).need_operate);
  std::vector<RobotDescription> drones{test::home_team()[0], test::home_team()[1]};
  EXPECT_FALSE(builtin_blocked_door({0, drones, 0, img}).need_operate);
}

TEST(BuiltinSummary, MentionsWhatThePhotosShow) {
  auto imgs = four_grey();
  test::fill(imgs[1], 100, 50, 120, 70, test::class_colour("clock"));
  TaskSummaryRequest r{0, "Find the clock", {}, imgs};
  auto s = builtin_task_summary(r);
  EXPECT_FALSE(s.completed);
  EXPECT_NE(s.statement.find("Photo 1: clock"), std::string::npos) << s.statement;
  EXPECT_LE(test::word_count(s.statement), 60u);
}

// An open doorway: two jambs standing on the floor at row `foot` and a
// lintel across them, in the open door's colour.
void open_doorway(Image& img, int u0, int u1, int top, int foot) {
  test::fill(img, u0, top, u1, top + 8, dvlc::hal::kOpenDoorColour);
  test::fill(img, u0, top, u0 + 6, foot, dvlc::hal::kOpenDoorColour);
  test::fill(img, u1 - 6, top, u1, foot, dvlc::hal::kOpenDoorColour);
}

TEST(BuiltinSummary, WhatIsSeenThroughAnOpenDoorwayIsNotWhatTheRoomHolds) {
  // Photo 0: a doorway (columns u0..u1, lintel at `top`, foot at row `foot`)
  // and a fridge in the box given; the statement of the summary.
  auto summary = [](int u0, int u1, int top, int foot, int fu0, int fv0, int fu1, int fv1, bool washer) {
    auto imgs = four_grey();
    open_doorway(imgs[0], u0, u1, top, foot);
    test::fill(imgs[0], fu0, fv0, fu1, fv1, test::class_colour("refrigerator"));
    if (washer) test::fill(imgs[0], 200, 120, 260, 210, test::class_colour("washing_machine"));
    return builtin_task_summary(TaskSummaryRequest{0, "Check the kitchen", {}, imgs}).statement;
  };
  // Under the lintel, its foot higher than the doorway's: in the next room.
  // The washer beside the doorway, on this side: in the room.
  std::string s = summary(100, 180, 40, 200, 115, 90, 165, 170, true);
  EXPECT_NE(s.find("washer"), std::string::npos) << s;
  EXPECT_NE(s.find("open door"), std::string::npos) << s;
  EXPECT_EQ(s.find("fridge"), std::string::npos) << s;
  // The same fridge standing in front of the doorway (its foot below the
  // doorway's) is in the room.
  s = summary(100, 180, 40, 200, 115, 120, 165, 215, false);
  EXPECT_NE(s.find("fridge"), std::string::npos) << s;
  // In front of a jamb (the frame shows below it too): in the room.
  s = summary(100, 180, 40, 200, 90, 90, 140, 170, false);
  EXPECT_NE(s.find("fridge"), std::string::npos) << s;
  // A doorway so near that its foot is below the picture: any foot that
  // shows is farther off.
  s = summary(60, 260, 10, kH, 115, 90, 165, 170, false);
  EXPECT_EQ(s.find("fridge"), std::string::npos) << s;
}
