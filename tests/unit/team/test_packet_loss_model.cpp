// PacketLossModel: packet loss as Cyclone DDS turns it into delay (reliable
// topics: retransmitted after an interval, in order per sender and topic) or
// loss (best-effort), message drop on every topic, and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "onboard/team/packet_loss_model.hpp"

using namespace dvlc;
using namespace dvlc::onboard;
using namespace std::chrono_literals;

namespace {

PacketLossConfig config(double loss, double drop = 0) {
  PacketLossConfig c;
  c.packet_loss = loss;
  c.message_drop = drop;
  c.retransmit_interval = 100ms;
  return c;
}

constexpr uint32_t kSmall = 200;  // one packet

}  // namespace

TEST(PacketLossModel, WithoutLossEverythingArrivesAfterTheLatency) {
  PacketLossModel m(config(0.0), 1);
  for (int i = 0; i < 100; ++i) {
    const hal::Time t = i * 10ms;
    for (TeamTopic topic : {TeamTopic::State, TeamTopic::Map, TeamTopic::Statements}) {
      const auto o = m.offer(0, 1, topic, 5000, t, 50ms);
      ASSERT_TRUE(o.delivered);
      EXPECT_EQ(o.due, t + 50ms);
      EXPECT_EQ(o.rounds, 0);
    }
  }
  EXPECT_EQ(m.stats().dropped(), 0u);
  EXPECT_EQ(m.stats().packets_lost, 0u);
  EXPECT_EQ(m.stats().delayed, 0u);
}

TEST(PacketLossModel, BestEffortStateIsLostAtThePacketRateAndNeverRetransmitted) {
  PacketLossModel m(config(0.3), 7);
  constexpr int kN = 6000;
  int got = 0;
  for (int i = 0; i < kN; ++i) {
    const auto o = m.offer(0, 1, TeamTopic::State, kSmall, i * 1s, 0ms);
    if (o.delivered) {
      ++got;
      EXPECT_EQ(o.due, i * 1s) << "a best-effort message arrives on time or not at all";
    }
  }
  EXPECT_NEAR(got / double(kN), 0.7, 0.025);
  EXPECT_EQ(m.stats().best_effort_lost, static_cast<uint64_t>(kN - got));
  EXPECT_EQ(m.stats().retransmissions, 0u);
  EXPECT_EQ(m.stats().dropped(), static_cast<uint64_t>(kN - got));
}

TEST(PacketLossModel, ReliableMessagesAllArriveLateByGeometricRounds) {
  constexpr double p = 0.3;
  PacketLossModel m(config(p), 11);
  constexpr int kN = 8000;
  std::map<int, int> rounds;
  for (int i = 0; i < kN; ++i) {
    // 100 s apart: no message waits behind another.
    const hal::Time t = i * 100s;
    const auto o = m.offer(0, 1, TeamTopic::Statements, kSmall, t, 20ms);
    ASSERT_TRUE(o.delivered);
    EXPECT_EQ(o.due, t + 20ms + o.rounds * 100ms);
    ++rounds[o.rounds];
  }
  // P(k rounds) = (1 - p) p^k for a one-packet message.
  for (int k = 0; k <= 3; ++k)
    EXPECT_NEAR(rounds[k] / double(kN), (1 - p) * std::pow(p, k), 0.02) << k << " rounds";
  const auto& s = m.stats();
  EXPECT_EQ(s.dropped(), 0u);
  EXPECT_EQ(s.messages_retransmitted, static_cast<uint64_t>(kN - rounds[0]));
  EXPECT_EQ(s.delayed, s.messages_retransmitted);
  // Mean rounds of all messages: p / (1 - p); extra delay is rounds x 100 ms.
  EXPECT_NEAR(s.extra_delay_s / kN, 0.1 * p / (1 - p), 0.006);
  EXPECT_EQ(s.retransmissions, s.packets_lost) << "every lost packet is sent again";
}

TEST(PacketLossModel, ReliableStreamStaysInOrderAndALossHoldsBackWhatFollows) {
  PacketLossModel m(config(0.3), 3);
  hal::Time last_statements{0}, last_map{0};
  int held_back = 0, map_on_time = 0, map_rounds0 = 0;
  for (int i = 0; i < 3000; ++i) {
    const hal::Time t = i * 20ms;  // faster than the retransmission interval
    const auto a = m.offer(0, 1, TeamTopic::Statements, kSmall, t, 0ms);
    ASSERT_TRUE(a.delivered);
    EXPECT_GE(a.due, last_statements) << "out of order at " << i;
    if (a.rounds == 0 && a.due > t) ++held_back;
    last_statements = a.due;
    const auto b = m.offer(0, 1, TeamTopic::Map, kSmall, t, 0ms);
    ASSERT_TRUE(b.delivered);
    EXPECT_GE(b.due, last_map);
    last_map = b.due;
    map_rounds0 += b.rounds == 0;
    map_on_time += b.due == t;
  }
  EXPECT_GT(held_back, 100) << "messages through at once still wait for an earlier lost one";
  // Another sender's stream, or another receiver's, is not held back by this one.
  const auto other_sender = m.offer(2, 1, TeamTopic::Statements, kSmall, 1ms, 0ms);
  const auto other_receiver = m.offer(0, 2, TeamTopic::Statements, kSmall, 1ms, 0ms);
  EXPECT_LT(other_sender.due, last_statements);
  EXPECT_LT(other_receiver.due, last_statements);
  EXPECT_LT(map_on_time, map_rounds0);
}

TEST(PacketLossModel, FragmentedMessagesNeedEveryPacket) {
  constexpr double p = 0.1;
  PacketLossModel m(config(p), 5);
  constexpr int kN = 6000;
  constexpr uint32_t kBytes = 8 * 1344;  // 8 packets
  int state_got = 0, map_rounds0 = 0;
  for (int i = 0; i < kN; ++i) {
    state_got += m.offer(0, 1, TeamTopic::State, kBytes, i * 100s, 0ms).delivered;
    const auto o = m.offer(0, 1, TeamTopic::Map, kBytes, i * 100s, 0ms);
    ASSERT_TRUE(o.delivered);
    map_rounds0 += o.rounds == 0;
  }
  const double all_through = std::pow(1 - p, 8);  // 0.43
  EXPECT_NEAR(state_got / double(kN), all_through, 0.025);
  EXPECT_NEAR(map_rounds0 / double(kN), all_through, 0.025);
  EXPECT_EQ(m.stats().packets - m.stats().retransmissions, 2u * kN * 8);
}

TEST(PacketLossModel, MessageDropLosesEveryTopicAlikeAndRetransmitsNothing) {
  PacketLossModel m(config(0.0, 0.3), 9);
  constexpr int kN = 6000;
  std::map<TeamTopic, int> got;
  for (int i = 0; i < kN; ++i)
    for (TeamTopic topic : {TeamTopic::Mission, TeamTopic::Assistance, TeamTopic::State}) {
      const auto o = m.offer(0, 1, topic, kSmall, i * 1s, 0ms);
      got[topic] += o.delivered;
      if (o.delivered) {
        EXPECT_EQ(o.due, i * 1s);
      }
    }
  for (const auto& [topic, n] : got) EXPECT_NEAR(n / double(kN), 0.7, 0.025) << topic_name(topic);
  EXPECT_EQ(m.stats().drops, 3u * kN - got[TeamTopic::Mission] - got[TeamTopic::Assistance] - got[TeamTopic::State]);
  EXPECT_EQ(m.stats().retransmissions, 0u);
  EXPECT_EQ(m.stats().best_effort_lost, 0u);
}

TEST(PacketLossModel, AReliableMessageIsGivenUpAfterTheLastRoundAndCounted) {
  auto c = config(1.0);
  c.max_retransmits = 5;
  PacketLossModel m(c, 1);
  const auto o = m.offer(0, 1, TeamTopic::Assistance, kSmall, 0ms, 0ms);
  EXPECT_FALSE(o.delivered);
  EXPECT_EQ(o.rounds, 5);
  EXPECT_EQ(m.stats().gave_up, 1u);
  EXPECT_EQ(m.stats().retransmissions, 5u);
  EXPECT_EQ(m.stats().dropped(), 1u);
}

TEST(PacketLossModel, SameSeedSameOutcomesOtherSeedOthers) {
  auto run = [](uint64_t seed) {
    PacketLossModel m(config(0.3, 0.1), seed);
    std::vector<std::pair<bool, int64_t>> v;
    for (int i = 0; i < 500; ++i) {
      const auto topic = static_cast<TeamTopic>(i % 8);
      const auto o = m.offer(i % 3, (i + 1) % 3, topic, 100 + 37 * (i % 90), i * 30ms, 50ms);
      v.emplace_back(o.delivered, o.due.count());
    }
    return v;
  };
  EXPECT_EQ(run(42), run(42));
  EXPECT_NE(run(42), run(43));
}

TEST(PacketLossModel, ARestartedRobotsStreamsStartAfresh) {
  auto c = config(0.9);
  c.max_retransmits = 1000;
  PacketLossModel m(c, 1);
  // A message that took several rounds holds the stream back...
  hal::Time held{0};
  for (int i = 0; i < 100 && held == hal::Time{0}; ++i) {
    const auto o = m.offer(0, 1, TeamTopic::Goal, kSmall, 0ms, 0ms);
    if (o.rounds >= 3) held = o.due;
  }
  ASSERT_GE(held, 300ms);
  m.set_packet_loss(0.0);
  EXPECT_EQ(m.offer(0, 1, TeamTopic::Goal, kSmall, 1ms, 0ms).due, held);
  // ... until the sender goes down: its new writer's messages are on time.
  m.forget(0);
  EXPECT_EQ(m.offer(0, 1, TeamTopic::Goal, kSmall, 2ms, 0ms).due, 2ms);
}
