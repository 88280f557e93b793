// The in-process bus's loss model (PacketLossModel) against the real thing:
// two DdsTeamLinks in one process on two Cyclone domains that are one domain
// on the wire (Discovery/ExternalDomainId), so their traffic goes over
// loopback UDP, the sender's with Internal/Test/XmitLossiness = 30 %.
// Reliable statements all arrive, in order, some late; best-effort state
// partly. The measured delays are printed next to the model's for the same
// send times (docs/faults.md quotes them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "dds_test_util.hpp"
#include "onboard/team/packet_loss_model.hpp"

namespace dvlc::onboard {
namespace {

using namespace std::chrono_literals;
using ddstest::loopback_config;
using ddstest::open_link;
using ddstest::wait_until;

constexpr int kWireDomain = 86;  // both links appear on domain 86
constexpr int kLossy = 30;       // per cent
constexpr int kBurst = 150;
constexpr auto kGap = 10ms;

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())))];
}

TEST(DdsPacketLoss, ReliableMessagesAllArriveInOrderAndBestEffortOnesPartly) {
  ddstest::TestClock clock;
  auto rx = open_link(loopback_config(kWireDomain, 0, {0, 1}), clock);
  const std::string lossy = "<Discovery><ExternalDomainId>" + std::to_string(kWireDomain) +
                            "</ExternalDomainId></Discovery><Internal><Test><XmitLossiness>" +
                            std::to_string(kLossy * 10) + "</XmitLossiness></Test></Internal>";
  auto tx = open_link(loopback_config(kWireDomain + 1, 1, {0, 1}, lossy), clock);
  ASSERT_TRUE(wait_until(
      [&] {
        rx->poll();
        tx->poll();
        for (size_t t = 0; t + 1 < kTeamTopicCount; ++t) {
          const auto topic = static_cast<TeamTopic>(t);
          if (rx->matched_writers(topic) < 1 || tx->matched_readers(topic) < 1) return false;
        }
        return rx->is_alive(1);
      },
      20s))
      << rx->status() << tx->status();

  std::vector<hal::Time> sent_at;
  std::vector<double> delay_s;  // by statement index
  std::vector<int> order;
  int states = 0;
  auto pump = [&] {
    while (auto e = rx->receive()) {
      if (const auto* d = std::get_if<DiscoveryMsg>(&e->body)) {
        const int i = static_cast<int>(d->position.x);
        order.push_back(i);
        delay_s.push_back(hal::to_seconds(clock.now() - e->sent));
      }
      states += std::holds_alternative<RobotStateMsg>(e->body);
    }
  };
  RobotStateMsg st;
  st.mode = "explore";
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kBurst; ++i) {
    sent_at.push_back(clock.now());
    st.steps = i;
    tx->publish(st);
    tx->publish(DiscoveryMsg{"statement " + std::to_string(i), "", false, {double(i), 0}});
    while (std::chrono::steady_clock::now() < start + (i + 1) * kGap) {
      pump();
      std::this_thread::sleep_for(200us);
    }
  }
  ASSERT_TRUE(wait_until([&] { pump(); return static_cast<int>(order.size()) >= kBurst; }, 10s))
      << order.size() << " of " << kBurst << " statements\n" << rx->status();

  // Reliable: every statement, once, in the order written.
  ASSERT_EQ(static_cast<int>(order.size()), kBurst);
  for (int i = 0; i < kBurst; ++i) EXPECT_EQ(order[i], i) << "statement " << i << " out of order";
  // Best-effort: a lost packet is a lost state message.
  EXPECT_LT(states, kBurst * 90 / 100) << "XmitLossiness had no effect";
  EXPECT_GT(states, kBurst * 45 / 100);

  // The model on the same send times (one packet each, as here).
  PacketLossConfig mc;
  mc.packet_loss = kLossy / 100.0;
  PacketLossModel model(mc, 1);
  std::vector<double> model_delay;
  int model_states = 0;
  for (hal::Time t : sent_at) {
    model_states += model.offer(1, 0, TeamTopic::State, 100, t, 0ms).delivered;
    model_delay.push_back(hal::to_seconds(model.offer(1, 0, TeamTopic::Statements, 100, t, 0ms).due - t));
  }
  auto late = [](const std::vector<double>& v, double s) {
    return 100.0 * static_cast<double>(std::count_if(v.begin(), v.end(), [s](double d) { return d > s; })) /
           static_cast<double>(v.size());
  };
  std::printf(
      "%d %% packet loss, %d statements + %d states every %lld ms\n"
      "  real  (Cyclone): states %d/%d, statement delay p50 %.3f p90 %.3f max %.3f s, late > 20 ms %.0f %%\n"
      "  model (0.1 s)  : states %d/%d, statement delay p50 %.3f p90 %.3f max %.3f s, late > 20 ms %.0f %%\n",
      kLossy, kBurst, kBurst, static_cast<long long>(kGap.count()), states, kBurst, percentile(delay_s, 0.5),
      percentile(delay_s, 0.9), percentile(delay_s, 1.0), late(delay_s, 0.02), model_states, kBurst,
      percentile(model_delay, 0.5), percentile(model_delay, 0.9), percentile(model_delay, 1.0),
      late(model_delay, 0.02));
  // Losses on a reliable topic show as delay (a statement behind a lost one waits too).
  EXPECT_GT(late(delay_s, 0.02), 10.0);
}

}  // namespace
}  // namespace dvlc::onboard
