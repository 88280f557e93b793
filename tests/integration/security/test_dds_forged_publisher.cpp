// Authenticated team messages over the real Cyclone DDS link on loopback:
// robots 0 and 1 behind AuthenticatedTeamLinks (the fleet key); a forged
// publisher (its own DDS participant) claims to be robot 0 and sends plain,
// wrongly keyed, tampered and replayed messages. Robot 1 receives robot 0's
// genuine messages and none of the forged ones, and counts each class.
#include <gtest/gtest.h>

#include "onboard/team/auth_envelope.hpp"
#include "onboard/team/authenticated_team_link.hpp"
#include "tests/integration/dds/dds_test_util.hpp"

using namespace dvlc;
using namespace dvlc::onboard;
using namespace std::chrono_literals;

namespace {
constexpr int kDomain = 83;  // of its own (the DDS tests use 69..79)
const std::vector<uint8_t> kFleetKey(32, 0x61);
const std::vector<uint8_t> kOtherKey(32, 0x16);
}  // namespace

TEST(DdsForgedPublisher, ForgedMessagesAreRejectedAndCountedGenuineOnesArrive) {
  ddstest::TestClock clock;
  auto l0 = ddstest::open_link(ddstest::loopback_config(kDomain, 0, {0, 1, 5}), clock);
  auto l1 = ddstest::open_link(ddstest::loopback_config(kDomain, 1, {0, 1, 5}), clock);
  // (The spy, id 5, is in the links' team lists only so that discovery can be awaited.)
  // The forger: another participant writing packets with sender = 0; and an
  // eavesdropper (no team filter) recording what robot 0 sends.
  auto forger = ddstest::open_link(ddstest::loopback_config(kDomain, 0, {}), clock);
  auto spy = ddstest::open_link(ddstest::loopback_config(kDomain, 5, {}), clock);
  AuthenticatedTeamLink a0(*l0, kFleetKey, clock, {30s, {0, 1}});
  AuthenticatedTeamLink a1(*l1, kFleetKey, clock, {30s, {0, 1}});
  ASSERT_TRUE(ddstest::wait_until([&] { return ddstest::all_discovered({l0.get(), l1.get(), spy.get()}); }, 20s))
      << l0->status() << l1->status() << spy->status();

  // Genuine traffic first; the spy records it.
  a0.publish(GoalMsg{true, {3, 4}});
  a0.publish(DiscoveryMsg{"found the clock", "clock", false, {1, 7}});
  std::vector<Envelope> got;
  ASSERT_TRUE(ddstest::wait_until([&] {
    while (auto e = a1.receive()) got.push_back(*e);
    return got.size() >= 2;
  }, 10s)) << a1.status();
  std::vector<SealedMsg> recorded;
  ASSERT_TRUE(ddstest::wait_until([&] {
    while (auto e = spy->receive())
      if (auto* s = std::get_if<SealedMsg>(&e->body); s && e->sender == 0) recorded.push_back(*s);
    return recorded.size() >= 2;
  }, 10s));

  // The forgeries, all claiming sender 0.
  forger->publish(TerminationMsg{"forged: mission over"});                      // unsigned
  forger->publish(AssistRequestMsg{9, "closed door", {5, 3}, {5.7, 3}, "open_door", 1});
  AuthenticatedTeamLink wrong(*forger, kOtherKey, clock);
  forger->publish(wrong.seal(TerminationMsg{"wrong key"}));                     // bad MAC
  SealedMsg tampered = recorded[1];
  tampered.bytes[kAuthHeaderSize + 2] ^= 0x01;
  forger->publish(tampered);                                                   // bad MAC
  forger->publish(recorded[0]);                                                // replayed
  forger->publish(recorded[1]);                                                // replayed
  // And one more genuine message, after them.
  a0.publish(TerminationMsg{"genuine end"});

  ASSERT_TRUE(ddstest::wait_until([&] {
    while (auto e = a1.receive()) got.push_back(*e);
    const auto& s = a1.auth_stats();
    return got.size() >= 3 && s.unsigned_messages >= 2 && s.bad_mac >= 2 && s.replayed >= 2;
  }, 10s)) << a1.status() << "\n" << l1->status();
  // Let anything late arrive, then check nothing forged got through.
  std::this_thread::sleep_for(300ms);
  while (auto e = a1.receive()) got.push_back(*e);
  ASSERT_EQ(got.size(), 3u) << a1.status();
  EXPECT_TRUE(std::holds_alternative<GoalMsg>(got[0].body) || std::holds_alternative<DiscoveryMsg>(got[0].body));
  const auto* end = std::get_if<TerminationMsg>(&got[2].body);
  ASSERT_NE(end, nullptr);
  EXPECT_EQ(end->reason, "genuine end");
  for (const auto& e : got) EXPECT_EQ(e.sender, 0);
  const auto& s = a1.auth_stats();
  EXPECT_EQ(s.unsigned_messages, 2u);
  EXPECT_EQ(s.bad_mac, 2u);
  EXPECT_EQ(s.replayed, 2u);
  EXPECT_EQ(s.accepted, 3u);
  EXPECT_EQ(a1.stats().rejected, s.rejected() + l1->stats().rejected);
  std::printf("%s\n", a1.status().c_str());
}
