#include <gtest/gtest.h>

#include "onboard/reasoning/bbox_format.hpp"
#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/json_schemas.hpp"
#include "onboard/reasoning/reply_validator.hpp"
#include "tests/unit/backends/backend_test_helpers.hpp"

using namespace dvlc::onboard;
namespace bt = dvlc::onboard::backend_test;

TEST(BboxFormat, Names) {
  for (auto f : {BboxFormat::Pixels, BboxFormat::PixelsResized, BboxFormat::Norm1000})
    EXPECT_EQ(bbox_format_from_name(bbox_format_name(f)), f);
  EXPECT_FALSE(bbox_format_from_name("percent"));
}

TEST(BboxFormat, QwenSmartResize) {
  const ResizePolicy p;
  auto s = resized_input_size(640, 480, p);
  EXPECT_EQ(s.width, 644);  // 23 x 28
  EXPECT_EQ(s.height, 476);  // 17 x 28
  s = resized_input_size(20, 10, p);  // below min_pixels: scaled up
  EXPECT_GE(static_cast<int64_t>(s.width) * s.height, p.min_pixels);
  EXPECT_EQ(s.width % 28, 0);
  ResizePolicy small;
  small.max_pixels = 320 * 240;
  s = resized_input_size(640, 480, small);  // above max_pixels: scaled down
  EXPECT_LE(static_cast<int64_t>(s.width) * s.height, small.max_pixels);
  EXPECT_EQ(s.height % 28, 0);
  ResizePolicy fixed;
  fixed.fixed_width = 1000;
  fixed.fixed_height = 500;
  s = resized_input_size(640, 480, fixed);
  EXPECT_EQ(s.width, 1000);
  EXPECT_EQ(s.height, 500);
}

TEST(BboxFormat, ConvertsToPixelsOfOurImage) {
  const ResizePolicy p;
  Json g{{"action_type", 0}, {"bounding_box", {322, 238, 644, 476}}};
  Json r = convert_reply_boxes(PromptType::Grounding, g, 640, 480, BboxFormat::PixelsResized, p);
  EXPECT_EQ(r["bounding_box"], (Json{320, 240, 640, 480}));
  r = convert_reply_boxes(PromptType::Grounding, Json{{"bounding_box", {500, 500, 1000, 1000}}}, 640, 480,
                          BboxFormat::Norm1000, p);
  EXPECT_EQ(r["bounding_box"], (Json{320, 240, 640, 480}));
  r = convert_reply_boxes(PromptType::Grounding, Json{{"bounding_box", {10.4, 20.6, 30, 40}}}, 640, 480,
                          BboxFormat::Pixels, p);
  EXPECT_EQ(r["bounding_box"], (Json{10, 21, 30, 40}));  // numbers rounded to integers
  Json door{{"need_operate", false}, {"operation_robot_id", nullptr}, {"bounding_box", {0, 0, 0, 0}}, {"message", ""}};
  EXPECT_EQ(convert_reply_boxes(PromptType::BlockedDoor, door, 640, 480, BboxFormat::Norm1000, p), door);
  Json bad{{"bounding_box", {"a", 1, 2, 3}}};
  EXPECT_EQ(convert_reply_boxes(PromptType::Grounding, bad, 640, 480, BboxFormat::Norm1000, p), bad);
  Json other{{"explore_area_id", 500}};
  EXPECT_EQ(convert_reply_boxes(PromptType::ExplorationSelection, other, 640, 480, BboxFormat::Norm1000, p), other);
}

TEST(BboxFormat, ConvertedBoxesPassValidation) {
  const auto q = bt::sample_requests()[6];
  ASSERT_EQ(q.type, PromptType::Grounding);
  const Json norm{{"action_type", 0}, {"bounding_box", {468, 416, 531, 521}}};
  EXPECT_NE(validate_reply(q, Json{{"action_type", 0}, {"bounding_box", {468, 416, 931, 921}}}, {}), "");
  const Json px = convert_reply_boxes(q.type, norm, 640, 480, BboxFormat::Norm1000, {});
  EXPECT_EQ(validate_reply(q, px, {}), "") << px.dump();
  EXPECT_EQ(px["bounding_box"], (Json{300, 200, 340, 250}));
}

// Every schema describes exactly the fields of the contract: the built-in
// reasoner's answers have the schema's properties, all of them required.
TEST(JsonSchemas, MatchTheContractFieldsOfEveryPromptType) {
  BuiltinReasoner b;
  for (const auto& q : bt::sample_requests()) {
    const Json s = response_schema(q);
    const Json reply = b.answer(q).reply;
    ASSERT_EQ(s["type"], "object");
    EXPECT_EQ(s["additionalProperties"], false);
    std::set<std::string> props, required;
    for (auto it = s["properties"].begin(); it != s["properties"].end(); ++it) props.insert(it.key());
    for (const auto& r : s["required"]) required.insert(r.get<std::string>());
    EXPECT_EQ(props, required) << prompt_type_name(q.type);
    for (auto it = reply.begin(); it != reply.end(); ++it)
      EXPECT_TRUE(props.count(it.key())) << prompt_type_name(q.type) << ": " << it.key();
    EXPECT_EQ(response_schema_name(q.type).rfind("dvlc_", 0), 0u);
  }
}

TEST(JsonSchemas, OfferedSetsBecomeEnums) {
  const auto reqs = bt::sample_requests();
  const Json ex = response_schema(reqs[5]);
  EXPECT_EQ(ex["properties"]["explore_area_id"]["enum"], (Json{3, 4}));
  const Json room = response_schema(reqs[0]);
  EXPECT_EQ(room["properties"]["results"]["items"]["properties"]["id"]["enum"], (Json{"1", "2"}));
  EXPECT_EQ(room["properties"]["results"]["minItems"], 2);
  const Json ver = response_schema(reqs[7]);
  EXPECT_EQ(ver["properties"]["in_which_photo"]["items"]["enum"], (Json{0, 1}));
  const Json door = response_schema(reqs[8]);
  EXPECT_EQ(door["properties"]["operation_robot_id"]["anyOf"][0]["enum"], (Json{2}));  // only the one with open_door
  EXPECT_EQ(door["properties"]["operation_robot_id"]["anyOf"][1]["type"], "null");
}
