#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "onboard/team/team_codec.hpp"
#include "onboard/team/team_link.hpp"

using namespace dvlc::onboard;

namespace {
TeamMessage round_trip(const TeamMessage& m) {
  const auto bytes = encode_message(m);
  std::string err;
  auto back = decode_message(bytes, &err);
  EXPECT_TRUE(back.has_value()) << err;
  return back.value_or(TerminationMsg{"decode failed"});
}
}  // namespace

TEST(TeamCodec, EveryKindRoundTrips) {
  auto a = std::get<AssistRequestMsg>(round_trip(AssistRequestMsg{7, "closed door", {8.0, 6.7}, {9.0, 6.7}, "open_door", 2}));
  EXPECT_EQ(a.request_id, 7u);
  EXPECT_EQ(a.target, "closed door");
  EXPECT_DOUBLE_EQ(a.position.y, 6.7);
  EXPECT_EQ(a.preferred_robot, 2);

  RobotStateMsg s;
  s.pose = {1, 2, 1.5, 0.3};
  s.mode = "explore";
  s.has_goal = true;
  s.goal = {4, 5};
  s.steps = 3;
  auto s2 = std::get<RobotStateMsg>(round_trip(s));
  EXPECT_EQ(s2.mode, "explore");
  EXPECT_TRUE(s2.has_goal);
  EXPECT_DOUBLE_EQ(s2.goal.x, 4);
  EXPECT_DOUBLE_EQ(s2.pose.z, 1.5);

  MapDeltaMsg d;
  d.first_index = 10;
  d.cell_count = 300;
  d.rle.assign(600, 1);
  auto d2 = std::get<MapDeltaMsg>(round_trip(d));
  EXPECT_EQ(d2.rle, d.rle);
  EXPECT_EQ(d2.cell_count, 300u);
  EXPECT_LT(encoded_size(d), 100u) << "runs of equal bytes must compress";

  auto f = std::get<DiscoveryMsg>(round_trip(DiscoveryMsg{"found clock at (3.1, 4.0)", "clock", false, {3.1, 4.0}}));
  EXPECT_EQ(f.target, "clock");
  // A scene's photo bearings go along exactly; without them the encoding is
  // as it was before the field (no "b"), so older peers' bytes are unchanged.
  const SceneMsg scene{{2, 3}, "Photo 0: car.", {"car"}, {0.1, 1.6707963267948966, -3.0415926}};
  auto sc = std::get<SceneMsg>(round_trip(scene));
  EXPECT_EQ(sc.photo_bearings, scene.photo_bearings);
  EXPECT_EQ(sc.description, scene.description);
  const auto plain = encode_message(SceneMsg{{2, 3}, "Photo 0: car.", {"car"}, {}});
  EXPECT_FALSE(nlohmann::json::from_cbor(plain).contains("b"));
  EXPECT_TRUE(nlohmann::json::from_cbor(encode_message(scene)).contains("b"));
  EXPECT_TRUE(std::get<SceneMsg>(round_trip(SceneMsg{{2, 3}, "x", {}, {}})).photo_bearings.empty());
  auto c = std::get<CandidatesMsg>(round_trip(CandidatesMsg{{{{1, 2}, true, "door"}, {{3, 4}, false, ""}}}));
  ASSERT_EQ(c.candidates.size(), 2u);
  EXPECT_TRUE(c.candidates[0].semantic);
  EXPECT_EQ(std::get<AllocationReview>(round_trip(AllocationReview{2, false, "no arm"})).feedback, "no arm");
  EXPECT_EQ(std::string(message_kind(TerminationMsg{})), "termination");

  // A door opened, with and without the doorway the helper measured.
  AssistDoneMsg done{9, 1, true, true, {3.1, 7.0}, {4.0, 7.0}};
  auto d3 = std::get<AssistDoneMsg>(round_trip(done));
  EXPECT_TRUE(d3.has_doorway);
  EXPECT_DOUBLE_EQ(d3.doorway_a.x, 3.1);
  EXPECT_DOUBLE_EQ(d3.doorway_b.x, 4.0);
  EXPECT_DOUBLE_EQ(d3.doorway_b.y, 7.0);
  auto d4 = std::get<AssistDoneMsg>(round_trip(AssistDoneMsg{9, 1, false}));
  EXPECT_FALSE(d4.has_doorway);
  EXPECT_FALSE(d4.success);
}

TEST(TeamCodec, GarbageIsRejectedNotThrown) {
  std::string err;
  EXPECT_FALSE(decode_message({0xff, 0x00, 0x13}, &err).has_value());
  EXPECT_FALSE(err.empty());
  auto bytes = encode_message(GoalMsg{true, {1, 2}});
  bytes.resize(bytes.size() / 2);
  EXPECT_FALSE(decode_message(bytes).has_value());
}

// The compressed form of a map delta (the DDS link carries these zlib bytes as
// they are): the same bytes as encode_message(), and back.
TEST(TeamCodec, CompressedMapDeltaIsTheEncodedDeltaByteForByte) {
  MapDeltaMsg d;
  d.first_index = 77;
  d.cell_count = 900;
  for (int i = 0; i < 300; ++i) d.rle.insert(d.rle.end(), {static_cast<uint8_t>(1 + i % 90), static_cast<uint8_t>(1 + i % 2)});
  const CompressedMapDelta c{77, 900, zlib_compress(d.rle)};
  EXPECT_EQ(encode_compressed_map_delta(c), encode_message(d));
  auto back = decode_compressed_map_delta(encode_message(d));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->first_index, 77u);
  EXPECT_EQ(back->cell_count, 900u);
  EXPECT_EQ(back->zlib, c.zlib);
  std::string err;
  EXPECT_FALSE(decode_compressed_map_delta(encode_message(GoalMsg{}), &err));
  EXPECT_FALSE(err.empty());
  EXPECT_FALSE(decode_compressed_map_delta({0xff, 0x00}));
}
