// The team messages <-> IDL C samples mapping (onboard/team/dds_message_mapping.hpp),
// without DDS entities: every kind round trips (also empty and at the limits),
// sealed messages come back as the exact envelope, bad samples are refused.
#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "onboard/team/auth_envelope.hpp"
#include "onboard/team/dds_message_mapping.hpp"
#include "onboard/team/team_codec.hpp"

namespace dvlc::onboard {
namespace {

const std::vector<uint8_t> kKey(32, 0x5a);

std::vector<TeamMessage> every_kind() {
  std::vector<TeamMessage> v;
  v.push_back(MissionMsg{"Find the clock and check the garage.", 2});
  v.push_back(AllocationProposal{3, "{\"0\":\"search the west\",\"1\":\"garage\"}"});
  v.push_back(AllocationReview{1, false, "robot 1 cannot open doors"});
  v.push_back(AllocationAccepted{"{\"0\":\"west\"}", {"search the west wing", "open the garage door"}});
  RobotStateMsg st;
  st.pose = {3.5, -1.25, 1.2, 0.75};
  st.mode = "explore";
  st.has_goal = true;
  st.goal = {7.0, 8.5};
  st.steps = 4;
  v.push_back(st);
  MapDeltaMsg md;
  md.first_index = 1200;
  md.cell_count = 4000;
  for (int i = 0; i < 400; ++i) {
    md.rle.push_back(static_cast<uint8_t>(1 + (i * 7) % 100));
    md.rle.push_back(static_cast<uint8_t>(1 + i % 2));
  }
  v.push_back(md);
  v.push_back(CandidatesMsg{{{{1.0, 2.0}, false, ""}, {{4.5, 6.0}, true, "closed door"}}});
  v.push_back(GoalMsg{true, {9.25, 3.5}});
  v.push_back(SceneMsg{{2.0, 2.0}, "a garage with a workbench", {"clock,3.2,4.1", "car,2.0,2.5"}, {0.25, 1.8207963, -2.9}});
  v.push_back(DiscoveryMsg{"found the clock on the garage wall", "clock", false, {3.2, 4.1}});
  v.push_back(AssistRequestMsg{42, "closed door", {8.0, 6.7}, {8.6, 6.7}, "open_door", -1});
  v.push_back(AssistAcceptMsg{42, 1});
  v.push_back(AssistDoneMsg{42, 1, false, true, {3.1, 7.0}, {-4.0, 7.0}});
  v.push_back(TerminationMsg{"all targets found"});
  return v;
}

std::vector<TeamMessage> empty_ones() {
  return {MissionMsg{}, AllocationProposal{}, AllocationReview{}, AllocationAccepted{}, RobotStateMsg{},
          MapDeltaMsg{},  CandidatesMsg{},     GoalMsg{},         SceneMsg{},         DiscoveryMsg{},
          AssistRequestMsg{}, AssistAcceptMsg{}, AssistDoneMsg{}, TerminationMsg{}};
}

bool same(const TeamMessage& a, const TeamMessage& b) { return encode_message(a) == encode_message(b); }

// Through the C sample and back, as plain messages.
TeamMessage round_trip(const TeamMessage& m, SampleHeader h = {123456789, 42, 3}) {
  OutgoingSample s;
  const std::string err = to_sample(m, h, s);
  EXPECT_EQ(err, "") << message_kind(m);
  EXPECT_EQ(s.topic(), topic_of(m)) << message_kind(m);
  const SampleHeader back = sample_header(s.topic(), s.data());
  EXPECT_EQ(back.sent_ns, h.sent_ns);
  EXPECT_EQ(back.seq, h.seq);
  EXPECT_EQ(back.sender, h.sender);
  std::string rerr;
  auto got = from_sample(s.topic(), s.data(), &rerr);
  EXPECT_TRUE(got.has_value()) << message_kind(m) << ": " << rerr;
  return got.value_or(SealedMsg{});
}

SealedMsg seal(const TeamMessage& m, uint64_t seq = 77) {
  AuthHeader h{3, seq, 5'000'000'000, static_cast<uint8_t>(m.index())};
  return SealedMsg{h.kind, seal_envelope(kKey, h, encode_message(m))};
}

template <class S>
S& mutable_sample(OutgoingSample& s) {
  return *static_cast<S*>(const_cast<void*>(s.data()));
}

TEST(DdsMessageMapping, EveryKindRoundTripsOnItsTopic) {
  for (const auto& m : every_kind()) {
    const TeamMessage back = round_trip(m);
    EXPECT_EQ(back.index(), m.index()) << message_kind(m);
    EXPECT_TRUE(same(back, m)) << message_kind(m);
  }
  // Field by field where the codec's bytes hide a difference.
  const auto st = std::get<RobotStateMsg>(round_trip(every_kind()[4]));
  EXPECT_DOUBLE_EQ(st.pose.yaw, 0.75);
  EXPECT_DOUBLE_EQ(st.goal.y, 8.5);
  EXPECT_EQ(st.mode, "explore");
  const auto md = std::get<MapDeltaMsg>(round_trip(every_kind()[5]));
  EXPECT_EQ(md.rle, std::get<MapDeltaMsg>(every_kind()[5]).rle);
  EXPECT_EQ(md.first_index, 1200u);
  EXPECT_EQ(md.cell_count, 4000u);
  const auto done = std::get<AssistDoneMsg>(round_trip(every_kind()[12]));
  EXPECT_FALSE(done.success);
  EXPECT_TRUE(done.has_doorway);
  EXPECT_DOUBLE_EQ(done.doorway_b.x, -4.0);
  EXPECT_EQ(std::get<AssistRequestMsg>(round_trip(every_kind()[10])).preferred_robot, -1);
  EXPECT_EQ(std::get<MissionMsg>(round_trip(every_kind()[0])).leader, 2);
}

TEST(DdsMessageMapping, EmptyStringsAndSequencesRoundTrip) {
  for (const auto& m : empty_ones()) {
    const TeamMessage back = round_trip(m);
    EXPECT_EQ(back.index(), m.index()) << message_kind(m);
    EXPECT_TRUE(same(back, m)) << message_kind(m);
  }
  EXPECT_TRUE(std::get<MapDeltaMsg>(round_trip(MapDeltaMsg{})).rle.empty());
  // Absent goal and doorway travel as zeros and come back absent, as from the codec.
  RobotStateMsg st;
  st.goal = {5, 6};
  const auto back = std::get<RobotStateMsg>(round_trip(st));
  EXPECT_FALSE(back.has_goal);
  EXPECT_DOUBLE_EQ(back.goal.x, 0);
}

TEST(DdsMessageMapping, TheLargestAllowedSizesRoundTripAndOneMoreIsRefused) {
  const std::string longest(kMaxStringBytes, 'x');
  EXPECT_EQ(std::get<MissionMsg>(round_trip(MissionMsg{longest, 0})).instruction, longest);
  const std::vector<std::string> most(kMaxSequenceItems, "a,1,2");
  EXPECT_EQ(std::get<SceneMsg>(round_trip(SceneMsg{{1, 1}, "room", most})).objects.size(), kMaxSequenceItems);
  CandidatesMsg cands;
  cands.candidates.assign(kMaxSequenceItems, CandidateInfo{{1, 2}, true, "door"});
  EXPECT_EQ(std::get<CandidatesMsg>(round_trip(cands)).candidates.size(), kMaxSequenceItems);
  MapDeltaMsg big;
  big.rle.resize(kMaxMapDeltaRleBytes);
  for (size_t i = 0; i < big.rle.size(); ++i) big.rle[i] = static_cast<uint8_t>((i * 2654435761u) >> 13);
  EXPECT_EQ(std::get<MapDeltaMsg>(round_trip(big)).rle, big.rle);

  OutgoingSample s;
  EXPECT_NE(to_sample(MissionMsg{longest + "x", 0}, {}, s).find("instruction"), std::string::npos);
  auto too_many = most;
  too_many.push_back("b,1,2");
  EXPECT_NE(to_sample(SceneMsg{{1, 1}, "room", too_many}, {}, s).find("objects"), std::string::npos);
  cands.candidates.push_back({});
  EXPECT_NE(to_sample(cands, {}, s).find("candidates"), std::string::npos);
  big.rle.push_back(1);
  EXPECT_NE(to_sample(big, {}, s).find("map delta"), std::string::npos);
  EXPECT_NE(to_sample(AllocationAccepted{"x", {"a", longest + "y"}}, {}, s).find("subtasks"), std::string::npos);
}

TEST(DdsMessageMapping, StringsWithANulByteAreNotSent) {
  OutgoingSample s;
  EXPECT_NE(to_sample(TerminationMsg{std::string("over\0forged", 11)}, {}, s).find("NUL"), std::string::npos);
  EXPECT_NE(to_sample(CandidatesMsg{{{{0, 0}, true, std::string("a\0b", 3)}}}, {}, s), "");
}

TEST(DdsMessageMapping, SealedMessagesComeBackAsTheExactEnvelope) {
  for (auto list : {every_kind(), empty_ones()}) {
    for (const auto& m : list) {
      const SealedMsg sealed = seal(m);
      OutgoingSample s;
      ASSERT_EQ(to_sample(sealed, {1, 2, 3}, s), "") << message_kind(m);
      EXPECT_EQ(s.topic(), topic_of(m));
      std::string err;
      auto back = from_sample(s.topic(), s.data(), &err);
      ASSERT_TRUE(back.has_value()) << err;
      const auto* got = std::get_if<SealedMsg>(&*back);
      ASSERT_NE(got, nullptr) << message_kind(m);
      EXPECT_EQ(got->kind, sealed.kind);
      EXPECT_EQ(got->bytes, sealed.bytes) << message_kind(m);
      auto opened = open_envelope(kKey, got->bytes);
      ASSERT_TRUE(opened.has_value()) << message_kind(m);
      EXPECT_TRUE(same(*decode_message(opened->payload), m));
    }
  }
}

TEST(DdsMessageMapping, SealedAuthIsTheEnvelopeWithoutItsPayload) {
  const SealedMsg sealed = seal(GoalMsg{true, {1, 2}});
  OutgoingSample s;
  ASSERT_EQ(to_sample(sealed, {}, s), "");
  const auto& g = *static_cast<const dvlc_team_GoalSample*>(s.data());
  ASSERT_EQ(g.auth._length, kAuthOverhead);
  EXPECT_TRUE(std::equal(g.auth._buffer, g.auth._buffer + kAuthHeaderSize, sealed.bytes.begin()));
  EXPECT_TRUE(std::equal(g.auth._buffer + kAuthHeaderSize, g.auth._buffer + kAuthOverhead,
                         sealed.bytes.end() - kAuthMacSize));
  EXPECT_DOUBLE_EQ(g.goal.goal.y, 2.0);
  // A plain message has no auth.
  OutgoingSample p;
  ASSERT_EQ(to_sample(GoalMsg{true, {1, 2}}, {}, p), "");
  EXPECT_EQ(static_cast<const dvlc_team_GoalSample*>(p.data())->auth._length, 0u);
}

TEST(DdsMessageMapping, ATamperedTypedFieldFailsTheMac) {
  OutgoingSample s;
  ASSERT_EQ(to_sample(seal(GoalMsg{true, {1, 2}}), {}, s), "");
  mutable_sample<dvlc_team_GoalSample>(s).goal.goal.x = 1.5;
  auto back = from_sample(s.topic(), s.data());
  ASSERT_TRUE(back.has_value());
  EnvelopeError e = EnvelopeError::None;
  EXPECT_FALSE(open_envelope(kKey, std::get<SealedMsg>(*back).bytes, &e));
  EXPECT_EQ(e, EnvelopeError::BadMac);

  OutgoingSample d;
  ASSERT_EQ(to_sample(seal(std::get<MapDeltaMsg>(every_kind()[5])), {}, d), "");
  mutable_sample<dvlc_team_MapSample>(d).delta.cell_count += 1;
  back = from_sample(d.topic(), d.data());
  ASSERT_TRUE(back.has_value());
  EXPECT_FALSE(open_envelope(kKey, std::get<SealedMsg>(*back).bytes, &e));
  EXPECT_EQ(e, EnvelopeError::BadMac);
}

TEST(DdsMessageMapping, SealedMessagesThatWouldNotArriveIntactAreNotSent) {
  OutgoingSample s;
  EXPECT_NE(to_sample(SealedMsg{7, {1, 2, 3}}, {}, s), "");  // no envelope
  SealedMsg wrong_kind = seal(GoalMsg{});
  wrong_kind.kind = 9;
  EXPECT_NE(to_sample(wrong_kind, {}, s), "");
  // A payload that decodes but does not re-encode to itself (an extra key).
  const auto odd = nlohmann::json::to_cbor(nlohmann::json{{"k", "over"}, {"r", "x"}, {"extra", 1}});
  AuthHeader h{3, 1, 1, static_cast<uint8_t>(TeamMessage(TerminationMsg{}).index())};
  EXPECT_NE(to_sample(SealedMsg{h.kind, seal_envelope(kKey, h, odd)}, {}, s).find("re-encode"), std::string::npos);
  // An inner string with a NUL byte.
  EXPECT_NE(to_sample(seal(TerminationMsg{std::string("a\0b", 3)}), {}, s), "");
}

TEST(DdsMessageMapping, BadReceivedSamplesAreRefused) {
  std::string err;
  dvlc_team_MissionSample m{};
  m.body._d = 99;  // no such kind
  EXPECT_FALSE(from_sample(TeamTopic::Mission, &m, &err));
  EXPECT_NE(err.find("kind 99"), std::string::npos) << err;
  m.body._d = 7;  // a GoalMsg's kind, not one of the mission topic's
  EXPECT_FALSE(from_sample(TeamTopic::Mission, &m, &err));
  dvlc_team_AllocationSample a{};
  a.body._d = 0;
  EXPECT_FALSE(from_sample(TeamTopic::Allocation, &a, &err));

  std::string longest(kMaxStringBytes + 1, 'y');
  m.body._d = 13;
  m.body._u.termination.reason = longest.data();
  EXPECT_FALSE(from_sample(TeamTopic::Mission, &m, &err));
  EXPECT_NE(err.find("reason"), std::string::npos) << err;
  longest.pop_back();
  EXPECT_TRUE(from_sample(TeamTopic::Mission, &m, &err)) << err;
  m.body._u.termination.reason = nullptr;  // read as ""
  EXPECT_TRUE(from_sample(TeamTopic::Mission, &m, &err)) << err;

  std::vector<char*> items(kMaxSequenceItems + 1, const_cast<char*>("x"));
  dvlc_team_StatementSample sc{};
  sc.body._d = 8;
  sc.body._u.scene.objects._length = static_cast<uint32_t>(items.size());
  sc.body._u.scene.objects._buffer = items.data();
  EXPECT_FALSE(from_sample(TeamTopic::Statements, &sc, &err));
  EXPECT_NE(err.find("objects"), std::string::npos) << err;
  sc.body._u.scene.objects._length = kMaxSequenceItems;
  EXPECT_TRUE(from_sample(TeamTopic::Statements, &sc, &err)) << err;
  sc.body._u.scene.objects._buffer = nullptr;  // a length without a buffer
  EXPECT_FALSE(from_sample(TeamTopic::Statements, &sc, &err));

  dvlc_team_CandidatesSample c{};
  std::vector<dvlc_team_CandidateInfo> cands(kMaxSequenceItems + 1);
  c.candidates.candidates._length = static_cast<uint32_t>(cands.size());
  c.candidates.candidates._buffer = cands.data();
  EXPECT_FALSE(from_sample(TeamTopic::Candidates, &c, &err));

  dvlc_team_MapSample md{};
  std::vector<uint8_t> junk(16, 0xab);
  md.delta.rle_zlib._length = static_cast<uint32_t>(junk.size());
  md.delta.rle_zlib._buffer = junk.data();
  EXPECT_FALSE(from_sample(TeamTopic::Map, &md, &err));
  EXPECT_NE(err.find("zlib"), std::string::npos) << err;
  std::vector<uint8_t> huge(kMaxMapDeltaZlibBytes + 1);
  md.delta.rle_zlib._length = static_cast<uint32_t>(huge.size());
  md.delta.rle_zlib._buffer = huge.data();
  EXPECT_FALSE(from_sample(TeamTopic::Map, &md, &err));
  // A zlib stream that inflates past the limit.
  const auto bomb = zlib_compress(std::vector<uint8_t>(kMaxMapDeltaRleBytes + 1, 0));
  md.delta.rle_zlib._length = static_cast<uint32_t>(bomb.size());
  md.delta.rle_zlib._buffer = const_cast<uint8_t*>(bomb.data());
  EXPECT_FALSE(from_sample(TeamTopic::Map, &md, &err));

  dvlc_team_GoalSample g{};
  uint8_t five[5] = {};
  g.auth._length = 5;  // neither empty nor an envelope's header and MAC
  g.auth._buffer = five;
  EXPECT_FALSE(from_sample(TeamTopic::Goal, &g, &err));
  EXPECT_NE(err.find("auth"), std::string::npos) << err;
  g.auth = {};
  std::memset(&g.goal.active, 2, 1);  // a boolean byte that is neither 0 nor 1: true
  auto goal = from_sample(TeamTopic::Goal, &g, &err);
  ASSERT_TRUE(goal.has_value());
  EXPECT_TRUE(std::get<GoalMsg>(*goal).active);

  dvlc_team_PresenceSample p{};
  EXPECT_FALSE(from_sample(TeamTopic::Presence, &p, &err));
}

TEST(DdsMessageMapping, PresenceCarriesTheIncarnation) {
  OutgoingSample s;
  ASSERT_EQ(presence_sample({9, 1, 4}, 0x0123456789abcdefULL, s), "");
  EXPECT_EQ(s.topic(), TeamTopic::Presence);
  EXPECT_EQ(sample_header(TeamTopic::Presence, s.data()).sender, 4);
  EXPECT_EQ(presence_incarnation(s.data()), 0x0123456789abcdefULL);
  // 4 encapsulation + 24 header (auth length included) + 8 incarnation.
  EXPECT_EQ(serialized_size(TeamTopic::Presence, s.data()), 36u);
}

// XCDR1 by hand, offsets after the 4 encapsulation bytes: sent_ns 0, seq 8,
// sender 16, auth length 20, auth bytes from 24; 8-byte members aligned to 8.
TEST(DdsMessageMapping, SerializedSizeIsXcdr1WithItsHeader) {
  // The discriminator at 24, padding, string length at 28, "bye\0" at 32.
  OutgoingSample s;
  ASSERT_EQ(to_sample(TerminationMsg{"bye"}, {}, s), "");
  EXPECT_EQ(serialized_size(s.topic(), s.data()), 4u + 24 + 1 + 3 + 4 + 4);
  // "by\0" ends the data at 35: padded to 36.
  OutgoingSample by;
  ASSERT_EQ(to_sample(TerminationMsg{"by"}, {}, by), "");
  EXPECT_EQ(serialized_size(by.topic(), by.data()), 4u + 36);
  // Sealed: the 61 auth bytes from 24, the discriminator at 85, the string at 88.
  OutgoingSample t;
  ASSERT_EQ(to_sample(seal(TerminationMsg{"bye"}), {}, t), "");
  EXPECT_EQ(serialized_size(t.topic(), t.data()), 4u + 24 + 61 + 1 + 2 + 4 + 4);
  // A goal: active at 24, the Vec2 at 32.
  OutgoingSample g;
  ASSERT_EQ(to_sample(GoalMsg{true, {1, 2}}, {}, g), "");
  EXPECT_EQ(serialized_size(g.topic(), g.data()), 4u + 24 + 1 + 7 + 16);
}

}  // namespace
}  // namespace dvlc::onboard
