// AuthenticatedTeamLink over a real MemoryTeamBus: what passes, and every
// class of rejected message (unsigned, bad MAC, tampered, wrong sender,
// replayed, stale), counted and never delivered.
#include <gtest/gtest.h>

#include "hal/manual_clock.hpp"
#include "onboard/team/auth_envelope.hpp"
#include "onboard/team/authenticated_team_link.hpp"
#include "onboard/team/memory_team_link.hpp"
#include "onboard/team/team_codec.hpp"

using namespace dvlc;
using namespace dvlc::onboard;
using namespace std::chrono_literals;

namespace {

std::vector<uint8_t> key_a() { return std::vector<uint8_t>(32, 0x5a); }
std::vector<uint8_t> key_b() { return std::vector<uint8_t>(32, 0xa5); }

std::vector<TeamMessage> samples() {
  MapDeltaMsg md;
  md.first_index = 10;
  md.cell_count = 6;
  md.rle = {3, 1, 3, 2};
  RobotStateMsg st;
  st.pose = {1, 2, 1.5, 0.5};
  st.mode = "explore";
  return {MissionMsg{"find the clock", 0},
          AllocationProposal{1, "{}"},
          AllocationReview{1, true, ""},
          AllocationAccepted{"{}", {"a", "b"}},
          st,
          md,
          CandidatesMsg{{{{1, 2}, true, "door"}}},
          GoalMsg{true, {3, 4}},
          SceneMsg{{1, 1}, "a kitchen", {"cup,1,1"}},
          DiscoveryMsg{"found the clock", "clock", false, {3, 4}},
          AssistRequestMsg{7, "closed door", {5, 5}, {5.5, 5}, "open_door", 2},
          AssistAcceptMsg{7, 0},
          AssistDoneMsg{7, 0, true},
          TerminationMsg{"done"}};
}

struct Rig {
  hal::ManualClock clock{hal::Time(std::chrono::seconds(100))};
  MemoryTeamBus bus{clock, 0ms, 0.0, 1};
  MemoryTeamLink raw0{bus, 0}, raw1{bus, 1}, raw2{bus, 2}, tap{bus, 9};
  AuthenticatedTeamLink a{raw0, key_a(), clock, {30s, {0, 1, 2}}};
  AuthenticatedTeamLink b{raw1, key_a(), clock, {30s, {0, 1, 2}}};
  // What robot 0 last put on the bus, as the tap (an eavesdropper) saw it.
  SealedMsg captured() {
    std::optional<SealedMsg> last;
    while (auto e = tap.receive())
      if (auto* s = std::get_if<SealedMsg>(&e->body)) last = *s;
    EXPECT_TRUE(last.has_value());
    return last.value_or(SealedMsg{});
  }
  std::vector<Envelope> drain_b() {
    std::vector<Envelope> out;
    while (auto e = b.receive()) out.push_back(*e);
    return out;
  }
};

}  // namespace

TEST(AuthenticatedTeamLink, EveryKindArrivesUnchangedWithIncreasingSequence) {
  Rig r;
  const auto msgs = samples();
  for (const auto& m : msgs) r.a.publish(m);
  const auto got = r.drain_b();
  ASSERT_EQ(got.size(), msgs.size());
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].sender, 0);
    EXPECT_EQ(encode_message(got[i].body), encode_message(msgs[i])) << message_kind(msgs[i]);
    if (i > 0) {
      EXPECT_GT(got[i].seq, got[i - 1].seq);
    }
    // The sealed size: the message, the envelope, a few CBOR bytes around it.
    EXPECT_GT(got[i].wire_bytes, encoded_size(msgs[i]) + kAuthOverhead) << message_kind(msgs[i]);
    EXPECT_LT(got[i].wire_bytes, encoded_size(msgs[i]) + kAuthOverhead + 24) << message_kind(msgs[i]);
  }
  EXPECT_EQ(r.a.auth_stats().sealed, msgs.size());
  EXPECT_EQ(r.b.auth_stats().accepted, msgs.size());
  EXPECT_EQ(r.b.auth_stats().rejected(), 0u);
  EXPECT_EQ(r.b.stats().received, msgs.size());
  EXPECT_EQ(r.a.stats().bytes_sent_by_kind.count("termination"), 1u);
  EXPECT_EQ(r.a.stats().bytes_sent_by_kind.count("sealed"), 0u);
  // The wire carries no plain message.
  while (auto e = r.tap.receive()) EXPECT_TRUE(std::holds_alternative<SealedMsg>(e->body));
}

TEST(AuthenticatedTeamLink, UnsignedMessagesFromAForgedPublisherAreRejected) {
  Rig r;
  r.raw2.publish(TerminationMsg{"forged: stop everything"});
  r.raw2.publish(AssistRequestMsg{1, "closed door", {1, 1}, {1, 2}, "open_door", 1});
  EXPECT_TRUE(r.drain_b().empty());
  EXPECT_EQ(r.b.auth_stats().unsigned_messages, 2u);
  EXPECT_EQ(r.b.stats().rejected, 2u);
  EXPECT_NE(r.b.auth_stats().last_rejection.find("robot 2 assist_request: unsigned"), std::string::npos)
      << r.b.auth_stats().last_rejection;
}

TEST(AuthenticatedTeamLink, WrongKeyAndTamperedBytesAreRejectedAsBadMac) {
  Rig r;
  AuthenticatedTeamLink intruder(r.raw2, key_b(), r.clock);
  intruder.publish(TerminationMsg{"forged with another key"});
  r.a.publish(DiscoveryMsg{"found the clock", "clock", false, {3, 4}});
  SealedMsg s = r.captured();
  ASSERT_EQ(r.drain_b().size(), 1u) << "the genuine discovery";
  // Change the discovery's payload (one byte) and the timestamp, resend as robot 0.
  for (size_t at : {kAuthHeaderSize + 3, size_t{20}, s.bytes.size() - 1}) {
    SealedMsg t = s;
    t.bytes[at] ^= 0x01;
    r.raw0.publish(t);
  }
  EXPECT_TRUE(r.drain_b().empty());
  EXPECT_EQ(r.b.auth_stats().bad_mac, 4u);
  EXPECT_EQ(r.b.auth_stats().accepted, 1u);
}

TEST(AuthenticatedTeamLink, MalformedEnvelopesAndMismatchedKindsAreRejected) {
  Rig r;
  r.raw0.publish(SealedMsg{13, {1, 2, 3}});
  r.a.publish(GoalMsg{true, {1, 1}});
  SealedMsg s = r.captured();
  r.drain_b();
  s.kind = 13;  // routing kind says termination, the sealed kind says goal
  r.raw0.publish(s);
  EXPECT_TRUE(r.drain_b().empty());
  EXPECT_EQ(r.b.auth_stats().malformed, 2u);
}

TEST(AuthenticatedTeamLink, ReplayedMessagesAreRejected) {
  Rig r;
  r.a.publish(TerminationMsg{"all found"});
  const SealedMsg s = r.captured();
  ASSERT_EQ(r.drain_b().size(), 1u);
  r.clock.advance(2s);
  r.raw0.publish(s);  // the same bytes again, from robot 0's own transport slot
  r.raw0.publish(s);
  EXPECT_TRUE(r.drain_b().empty());
  EXPECT_EQ(r.b.auth_stats().replayed, 2u);
  // Robot 0 goes on: its next messages still pass.
  r.a.publish(TerminationMsg{"again"});
  EXPECT_EQ(r.drain_b().size(), 1u);
}

TEST(AuthenticatedTeamLink, WrongSenderIsRejected) {
  Rig r;
  r.a.publish(GoalMsg{true, {2, 2}});
  const SealedMsg s = r.captured();
  r.drain_b();
  r.raw2.publish(s);  // robot 2 (holding the key or not) re-sends robot 0's message
  AuthenticatedTeamLink stranger_sealer(r.tap, key_a(), r.clock);  // id 9 is not in the team
  r.tap.publish(stranger_sealer.seal(GoalMsg{true, {1, 1}}));
  EXPECT_TRUE(r.drain_b().empty());
  EXPECT_EQ(r.b.auth_stats().wrong_sender, 2u);
}

TEST(AuthenticatedTeamLink, StaleAndFutureMessagesAreRejected) {
  Rig r;
  AuthenticatedTeamLink sealer(r.raw0, key_a(), r.clock);  // robot 0 sealing without sending
  const SealedMsg old_msg = sealer.seal(TerminationMsg{"sealed at t=100 s, held back"});
  r.clock.advance(31s);
  r.raw0.publish(old_msg);
  hal::ManualClock ahead(r.clock.now() + 40s);
  AuthenticatedTeamLink future(r.raw0, key_a(), ahead);
  r.raw0.publish(future.seal(AssistDoneMsg{1, 0, true}));
  EXPECT_TRUE(r.drain_b().empty());
  EXPECT_EQ(r.b.auth_stats().stale, 2u);
  // Within the window a delayed message is fine.
  const SealedMsg recent = sealer.seal(AssistAcceptMsg{1, 0});
  r.clock.advance(29s);
  r.raw0.publish(recent);
  EXPECT_EQ(r.drain_b().size(), 1u);
}

TEST(AuthenticatedTeamLink, ARestartedSenderIsAcceptedAgain) {
  Rig r;
  for (int i = 0; i < 50; ++i) r.a.publish(GoalMsg{true, {1.0 * i, 0}});
  EXPECT_EQ(r.drain_b().size(), 50u);
  r.clock.advance(5s);
  AuthenticatedTeamLink restarted(r.raw0, key_a(), r.clock, {30s, {0, 1, 2}});  // fresh state, same robot
  restarted.publish(GoalMsg{true, {9, 9}});
  const auto got = r.drain_b();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(std::get<GoalMsg>(got[0].body).goal.x, 9);
}

TEST(AuthenticatedTeamLink, KeysShorterThan32BytesAreRefused) {
  hal::ManualClock clock;
  MemoryTeamBus bus(clock, 0ms, 0.0, 1);
  MemoryTeamLink raw(bus, 0);
  EXPECT_THROW(AuthenticatedTeamLink(raw, std::vector<uint8_t>(16, 1), clock), std::invalid_argument);
  std::string err;
  EXPECT_EQ(AuthenticatedTeamLink::open(raw, "/nonexistent/fleet.key", clock, {}, &err), nullptr);
  EXPECT_NE(err.find("does not exist"), std::string::npos) << err;
}

TEST(AuthenticatedTeamLink, StatusShowsCountsAndFingerprintButNotTheKey) {
  Rig r;
  r.raw2.publish(TerminationMsg{"x"});
  r.drain_b();
  const std::string s = r.b.status();
  EXPECT_NE(s.find("unsigned 1"), std::string::npos) << s;
  EXPECT_NE(s.find(key_fingerprint(key_a())), std::string::npos) << s;
  EXPECT_EQ(s.find("5a5a5a5a"), std::string::npos) << s;
}
