// DdsTeamLinks in one process over real Cyclone DDS on loopback
// (config/cyclonedds.xml), one domain id per test so that tests run in
// parallel without cross-talk.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include "dds_test_util.hpp"
#include "onboard/team/auth_envelope.hpp"
#include "onboard/team/authenticated_team_link.hpp"
#include "onboard/team/dds_message_mapping.hpp"
#include "onboard/team/lossy_team_link.hpp"

namespace dvlc::onboard {
namespace {

using namespace std::chrono_literals;
using ddstest::drain;
using ddstest::loopback_config;
using ddstest::open_link;
using ddstest::wait_until;

ddstest::TestClock g_clock;

std::vector<std::unique_ptr<DdsTeamLink>> open_team(int domain, std::vector<int> ids) {
  std::vector<std::unique_ptr<DdsTeamLink>> links;
  for (int id : ids) links.push_back(open_link(loopback_config(domain, id, ids), g_clock));
  std::vector<DdsTeamLink*> raw;
  for (auto& l : links) raw.push_back(l.get());
  EXPECT_TRUE(wait_until([&] { return ddstest::all_discovered(raw); }, 10s)) << links[0]->status();
  return links;
}

// Receives on `link` until `n` messages arrived or `timeout`.
std::vector<Envelope> receive_n(TeamLink& link, size_t n, std::chrono::milliseconds timeout) {
  std::vector<Envelope> got;
  wait_until(
      [&] {
        for (auto& e : drain(link)) got.push_back(std::move(e));
        return got.size() >= n;
      },
      timeout);
  return got;
}

TEST(DdsTeamLink, OpenFailsWithAMessageOnAMissingConfigFile) {
  auto c = loopback_config(71, 0, {0, 1});
  c.cyclone_config = "/nonexistent/cyclonedds.xml";
  std::string err;
  EXPECT_EQ(DdsTeamLink::open(c, g_clock, &err), nullptr);
  EXPECT_NE(err.find("/nonexistent/cyclonedds.xml"), std::string::npos) << err;
}

TEST(DdsTeamLink, EveryMessageKindArrivesEqualAtEveryTeammate) {
  auto links = open_team(71, {0, 1, 2});
  const auto sent0 = ddstest::one_of_each(0);
  const auto sent1 = ddstest::one_of_each(1);
  for (const auto& m : sent0) links[0]->publish(m);
  for (const auto& m : sent1) links[1]->publish(m);
  for (int r = 0; r < 3; ++r) {
    const size_t expect = r == 2 ? 28 : 14;
    auto got = receive_n(*links[r], expect, 5s);
    ASSERT_EQ(got.size(), expect) << links[r]->status();
    std::map<int, std::vector<const Envelope*>> by_sender;
    for (const auto& e : got) by_sender[e.sender].push_back(&e);
    EXPECT_EQ(by_sender.count(r), 0u) << "own messages are filtered out";
    for (auto& [sender, envs] : by_sender) {
      const auto& sent = sender == 0 ? sent0 : sent1;
      ASSERT_EQ(envs.size(), sent.size());
      std::vector<bool> matched(sent.size(), false);
      for (const Envelope* e : envs) {
        const size_t k = e->body.index();
        ASSERT_LT(k, sent.size());
        EXPECT_FALSE(matched[k]) << "duplicate kind " << message_kind(e->body);
        matched[k] = true;
        EXPECT_TRUE(ddstest::same_message(e->body, sent[k])) << message_kind(e->body);
        EXPECT_EQ(e->wire_bytes, sample_wire_size(sent[k]));
        EXPECT_GT(e->seq, 0u);
        EXPECT_GT(e->sent.count(), 0);
      }
    }
  }
  EXPECT_EQ(links[0]->stats().sent, 14u);
  EXPECT_EQ(links[0]->stats().rejected, 0u);
  EXPECT_EQ(links[2]->stats().received, 28u);
  std::printf("%s", links[2]->status().c_str());
}

// A sealed message crosses as typed fields plus its envelope's header and
// MAC, and arrives as the very envelope it was.
TEST(DdsTeamLink, SealedMessagesArriveAsTheirExactEnvelope) {
  auto links = open_team(91, {0, 1});
  std::vector<SealedMsg> sent;
  uint64_t seq = 100;
  for (const auto& m : ddstest::one_of_each(0)) {
    if (topic_of(m) == TeamTopic::State) continue;  // best-effort keep-last 1: may be overwritten
    AuthHeader h{0, ++seq, 1000, static_cast<uint8_t>(m.index())};
    sent.push_back(SealedMsg{h.kind, seal_envelope(std::vector<uint8_t>(32, 7), h, encode_message(m))});
    links[0]->publish(sent.back());
  }
  auto got = receive_n(*links[1], sent.size(), 5s);
  ASSERT_EQ(got.size(), sent.size()) << links[1]->status();
  size_t matched = 0;
  for (const auto& e : got) {
    const auto* s = std::get_if<SealedMsg>(&e.body);
    ASSERT_NE(s, nullptr) << message_kind(e.body);
    for (const auto& want : sent)
      if (want.kind == s->kind && want.bytes == s->bytes) ++matched;
    EXPECT_EQ(e.wire_bytes, sample_wire_size(*s));
  }
  EXPECT_EQ(matched, sent.size());
  EXPECT_EQ(links[1]->stats().rejected, 0u);
  // Behind an AuthenticatedTeamLink: its bytes by kind are the DDS link's.
  AuthenticatedTeamLink auth(*links[0], std::vector<uint8_t>(32, 7), g_clock);
  const uint64_t before = links[0]->stats().bytes_sent;
  auth.publish(GoalMsg{true, {1, 2}});
  EXPECT_EQ(auth.stats().bytes_sent_by_kind.at("goal"), links[0]->stats().bytes_sent - before);
  EXPECT_GT(links[0]->stats().bytes_sent - before, kSampleHeaderBytes + kAuthOverhead);
}

// Over a limit of the mapping: not written, counted, and the link goes on.
TEST(DdsTeamLink, AMessageOverALimitIsNotSentButCounted) {
  auto links = open_team(92, {0, 1});
  links[0]->publish(TerminationMsg{std::string(kMaxStringBytes + 1, 'x')});
  links[0]->publish(SealedMsg{13, {1, 2, 3}});  // not an envelope
  links[0]->publish(TerminationMsg{"fine"});
  EXPECT_EQ(links[0]->dds_stats().write_errors, 2u);
  EXPECT_EQ(links[0]->stats().dropped, 2u);
  EXPECT_EQ(links[0]->stats().sent, 1u);
  auto got = receive_n(*links[1], 1, 3s);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(std::get<TerminationMsg>(got[0].body).reason, "fine");
}

TEST(DdsTeamLink, LateJoinerCatchesUpOnTransientLocalTopics) {
  ddstest::TestClock clock;
  auto early = open_link(loopback_config(72, 0, {0, 1}), clock);
  const auto all = ddstest::one_of_each(0);
  for (const auto& m : all) early->publish(m);
  auto late = open_link(loopback_config(72, 1, {0, 1}), clock);
  std::map<std::string, int> kinds;
  wait_until(
      [&] {
        for (auto& e : drain(*late)) ++kinds[message_kind(e.body)];
        return kinds.size() >= 11;
      },
      5s);
  // Reliable + transient-local: mission, allocation, assistance, goal, statements.
  for (const auto& m : all) {
    const TeamTopic t = topic_of(m);
    const bool durable = t == TeamTopic::Mission || t == TeamTopic::Allocation || t == TeamTopic::Assistance ||
                         t == TeamTopic::Goal || t == TeamTopic::Statements;
    EXPECT_EQ(kinds.count(message_kind(m)), durable ? 1u : 0u) << message_kind(m) << " on " << topic_name(t);
  }
  EXPECT_TRUE(late->is_alive(0));
}

TEST(DdsTeamLink, CleanShutdownIsReportedAsLeft) {
  auto links = open_team(69, {0, 1});
  links[0]->take_teammate_events();
  links[1].reset();
  std::vector<TeammateEvent> ev;
  ASSERT_TRUE(wait_until(
      [&] {
        links[0]->poll();
        for (auto& e : links[0]->take_teammate_events()) ev.push_back(e);
        return !ev.empty();
      },
      3s));
  EXPECT_EQ(ev[0].robot, 1);
  EXPECT_EQ(ev[0].kind, TeammateEvent::Kind::Left);
  EXPECT_EQ(links[0]->lost_teammates(), std::vector<int>{1});
}

TEST(DdsTeamLink, PublishingNeverBlocksOnAReaderThatDoesNotTake) {
  auto links = open_team(73, {0, 1});
  RobotStateMsg st;
  st.mode = "explore";
  MapDeltaMsg md = std::get<MapDeltaMsg>(ddstest::one_of_each()[5]);
  std::chrono::nanoseconds worst{0};
  const auto start = std::chrono::steady_clock::now();
  constexpr int kN = 2000;
  for (int i = 0; i < kN; ++i) {
    st.steps = i;
    const auto t0 = std::chrono::steady_clock::now();
    links[0]->publish(st);
    if (i % 4 == 0) links[0]->publish(md);  // reliable keep-last: no waiting either
    worst = std::max(worst, std::chrono::steady_clock::now() - t0);
  }
  const double total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("%d state + %d map publishes: %.1f ms total, worst %.3f ms\n", kN, kN / 4, total_ms,
              std::chrono::duration<double, std::milli>(worst).count());
  EXPECT_LT(total_ms, 2000.0);
  EXPECT_LT(worst, std::chrono::milliseconds(100));
  EXPECT_EQ(links[0]->dds_stats().write_errors, 0u);
  // Keep-last 1 at the reader: only the latest state is left to take.
  std::this_thread::sleep_for(200ms);
  int states = 0, last_steps = -1;
  for (auto& e : drain(*links[1]))
    if (auto* s = std::get_if<RobotStateMsg>(&e.body)) {
      ++states;
      last_steps = s->steps;
    }
  EXPECT_EQ(states, 1);
  EXPECT_EQ(last_steps, kN - 1);
}

TEST(DdsTeamLink, ByteCountersAgreeBetweenSenderAndReceivers) {
  auto links = open_team(74, {0, 1, 2});
  size_t expected_sent[3] = {0, 0, 0};
  for (int s = 0; s < 3; ++s) {
    for (const auto& m : ddstest::one_of_each(s)) {
      if (topic_of(m) == TeamTopic::State) continue;  // best-effort: counted, but may be overwritten
      links[s]->publish(m);
      expected_sent[s] += sample_wire_size(m);
    }
  }
  for (int r = 0; r < 3; ++r) ASSERT_EQ(receive_n(*links[r], 26, 5s).size(), 26u) << links[r]->status();
  for (int s = 0; s < 3; ++s) {
    EXPECT_EQ(links[s]->stats().bytes_sent, expected_sent[s]);
    uint64_t by_kind = 0;
    for (auto& [k, b] : links[s]->stats().bytes_sent_by_kind) by_kind += b;
    EXPECT_EQ(by_kind, expected_sent[s]);
    for (int r = 0; r < 3; ++r) {
      if (r == s) continue;
      EXPECT_EQ(links[r]->dds_stats().bytes_received_by_robot.at(s), expected_sent[s]) << s << " -> " << r;
    }
    for (size_t t = 0; t + 1 < kTeamTopicCount; ++t) {
      uint64_t received = 0;
      for (int r = 0; r < 3; ++r) received += links[r]->dds_stats().by_topic[t].bytes_received;
      uint64_t sent = 0;
      for (int q = 0; q < 3; ++q) sent += links[q]->dds_stats().by_topic[t].bytes_sent;
      EXPECT_EQ(received, 2 * sent) << topic_name(static_cast<TeamTopic>(t));
    }
  }
  std::printf("%s", links[0]->status().c_str());
}

// The counted size is Cyclone's own serialized size of the sample, on every
// topic, for plain and sealed messages (typed fields plus 61 auth bytes).
TEST(DdsTeamLink, CountedBytesAreTheSerializedSampleSize) {
  auto link = open_link(loopback_config(70, 5, {}), g_clock);
  const dds_entity_t pp = dds_create_participant(70, nullptr, nullptr);  // joins the link's domain
  ASSERT_GT(pp, 0);
  std::array<dds_entity_t, kTeamTopicCount> rd{};
  dds_qos_t* q = dds_create_qos();
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  for (size_t t = 0; t + 1 < kTeamTopicCount; ++t) {
    const auto topic = static_cast<TeamTopic>(t);
    if (topic_reliable(topic))
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    else
      dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
    const dds_entity_t tp = dds_create_topic(pp, &topic_descriptor(topic), topic_name(topic), nullptr, nullptr);
    ASSERT_GT(tp, 0) << topic_name(topic);
    rd[t] = dds_create_reader(pp, tp, q, nullptr);
    ASSERT_GT(rd[t], 0);
    ASSERT_TRUE(wait_until([&] { return link->matched_readers(topic) >= 1; }, 5s)) << topic_name(topic);
  }
  dds_delete_qos(q);
  std::vector<TeamMessage> msgs;
  for (int len = 0; len < 8; ++len) msgs.push_back(DiscoveryMsg{std::string(static_cast<size_t>(len), 'x'), "", false, {0, 0}});
  for (const auto& m : ddstest::one_of_each(1)) {
    msgs.push_back(m);
    AuthHeader h{5, 9, 1000, static_cast<uint8_t>(m.index())};
    msgs.push_back(SealedMsg{h.kind, seal_envelope(std::vector<uint8_t>(32, 1), h, encode_message(m))});
  }
  for (const auto& m : msgs) {
    const TeamTopic t = topic_of(m);
    const uint64_t before = link->stats().bytes_sent;
    link->publish(m);
    ddsi_serdata* sd[1] = {nullptr};
    dds_sample_info_t si[1];
    ASSERT_TRUE(wait_until([&] { return dds_takecdr(rd[static_cast<size_t>(t)], sd, 1, si, DDS_ANY_STATE) == 1; }, 2s))
        << message_kind(m) << " on " << topic_name(t);
    EXPECT_EQ(link->stats().bytes_sent - before, ddsi_serdata_size(sd[0])) << message_kind(m) << " on " << topic_name(t);
    EXPECT_EQ(sample_wire_size(m), ddsi_serdata_size(sd[0])) << message_kind(m);
    ddsi_serdata_unref(sd[0]);
  }
  EXPECT_EQ(link->dds_stats().write_errors, 0u) << link->dds_stats().last_error;
  dds_delete(pp);
}

TEST(DdsTeamLink, LossyWrapperDropsAboutTheConfiguredRate) {
  auto links = open_team(75, {0, 1});
  LossyTeamLink lossy(*links[0], 0.2, 7);
  size_t got = 0;
  constexpr int kN = 1000;
  for (int i = 0; i < kN; ++i) {
    lossy.publish(DiscoveryMsg{"step " + std::to_string(i), "", false, {0, 0}});
    if (i % 50 == 49) got += drain(*links[1]).size();  // keep the reader's history from filling
  }
  const size_t expect = kN - lossy.injected_drops();
  wait_until(
      [&] {
        got += drain(*links[1]).size();
        return got >= expect;
      },
      5s);
  std::printf("%s; delivered %zu\n", lossy.status().c_str(), got);
  EXPECT_EQ(got, expect);
  EXPECT_NEAR(static_cast<double>(lossy.injected_drops()) / kN, 0.2, 0.04);
  EXPECT_EQ(lossy.stats().dropped, lossy.injected_drops());
  LossyTeamLink none(*links[0], 0.0, 7);
  for (int i = 0; i < 10; ++i) none.publish(GoalMsg{});
  EXPECT_EQ(none.injected_drops(), 0u);
}

TEST(LossyTeamLink, SameSeedSameDrops) {
  struct Null final : TeamLink {
    LinkStats s;
    int self_id() const override { return 3; }
    void publish(const TeamMessage&) override { ++s.sent; }
    std::optional<Envelope> receive() override { return std::nullopt; }
    const LinkStats& stats() const override { return s; }
  } a, b;
  LossyTeamLink la(a, 0.3, 99), lb(b, 0.3, 99);
  la.set_filter([](const TeamMessage& m) { return !std::holds_alternative<MissionMsg>(m); });
  lb.set_filter([](const TeamMessage& m) { return !std::holds_alternative<MissionMsg>(m); });
  for (int i = 0; i < 500; ++i) {
    la.publish(GoalMsg{});
    lb.publish(GoalMsg{});
    la.publish(MissionMsg{});
    lb.publish(MissionMsg{});
  }
  EXPECT_EQ(a.s.sent, b.s.sent);
  EXPECT_EQ(la.injected_drops(), lb.injected_drops());
  EXPECT_GE(a.s.sent, 500u);  // missions are never dropped
  EXPECT_NEAR(static_cast<double>(la.injected_drops()) / 500.0, 0.3, 0.06);
}

}  // namespace
}  // namespace dvlc::onboard
