// Authenticated team messages over the real Cyclone DDS link on loopback:
// robots 0 and 1 behind AuthenticatedTeamLinks (the fleet key); a forged
// publisher (its own DDS participant) claims to be robot 0 and sends plain,
// wrongly keyed, tampered and replayed messages, and a raw DDS writer sends
// samples of the team's IDL types with typed fields or auth bytes changed
// and malformed ones (unknown kind, string and sequence too long, auth of the
// wrong length). Robot 1 receives robot 0's genuine messages and none of the
// forged ones, and counts each class.
#include <gtest/gtest.h>
#include <dds/dds.h>

#include "tests/integration/security/auth_log.hpp"
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "hal/manual_clock.hpp"
#include "onboard/team/auth_envelope.hpp"
#include "onboard/team/team_codec.hpp"
#include "tools/dvlc/launch_plan.hpp"
#include "tools/dvlc/process_group.hpp"
#include "onboard/team/authenticated_team_link.hpp"
#include "onboard/team/dds_message_mapping.hpp"
#include "tests/integration/dds/dds_test_util.hpp"

using namespace dvlc;
using namespace dvlc::onboard;
using namespace std::chrono_literals;

namespace {
constexpr int kDomain = 83;  // of its own (the DDS tests use 69..79)
const std::vector<uint8_t> kFleetKey(32, 0x61);
const std::vector<uint8_t> kOtherKey(32, 0x16);

// A DDS participant of its own writing raw samples of the team's IDL types
// (one writer per topic, with the topic's reliability and durability).
class RawPublisher {
 public:
  explicit RawPublisher(int domain) : pp_(dds_create_participant(domain, nullptr, nullptr)) {}
  ~RawPublisher() { dds_delete(pp_); }
  RawPublisher(const RawPublisher&) = delete;
  RawPublisher& operator=(const RawPublisher&) = delete;

  // Creates the writer of `t` and waits until `readers` readers matched it.
  bool open(TeamTopic t, int readers) {
    const TeamTopicSpec& q = topic_spec(t);
    const dds_entity_t tp = dds_create_topic(pp_, &topic_descriptor(t), q.name, nullptr, nullptr);
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, q.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, DDS_SECS(1));
    dds_qset_durability(qos, q.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
    dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
    writers_[static_cast<size_t>(t)] = dds_create_writer(pp_, tp, qos, nullptr);
    dds_delete_qos(qos);
    return ddstest::wait_until([&] {
      dds_publication_matched_status_t st{};
      dds_get_publication_matched_status(writers_[static_cast<size_t>(t)], &st);
      return static_cast<int>(st.current_count) >= readers;
    }, 10s);
  }
  dds_return_t write(TeamTopic t, const void* sample) { return dds_write(writers_[static_cast<size_t>(t)], sample); }
  // The sample a DdsTeamLink would write for `m` (sender `sender`), to change before writing.
  template <class S>
  S& typed(const TeamMessage& m, int sender, OutgoingSample& out) {
    EXPECT_EQ(to_sample(m, {1, 1, sender}, out), "") << message_kind(m);
    return *static_cast<S*>(const_cast<void*>(out.data()));
  }

 private:
  dds_entity_t pp_;
  std::array<dds_entity_t, kTeamTopicCount> writers_{};
};

const SealedMsg* recorded_of_kind(const std::vector<SealedMsg>& recorded, const TeamMessage& like) {
  for (const auto& r : recorded)
    if (r.kind == like.index()) return &r;
  return nullptr;
}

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

  const SealedMsg* goal = recorded_of_kind(recorded, GoalMsg{});
  const SealedMsg* found = recorded_of_kind(recorded, DiscoveryMsg{});
  ASSERT_TRUE(goal && found);

  // The forgeries, all claiming sender 0.
  forger->publish(TerminationMsg{"forged: mission over"});                      // unsigned
  forger->publish(AssistRequestMsg{9, "closed door", {5, 3}, {5.7, 3}, "open_door", 1});
  AuthenticatedTeamLink wrong(*forger, kOtherKey, clock);
  forger->publish(wrong.seal(TerminationMsg{"wrong key"}));                     // bad MAC
  // Raw samples: robot 0's genuine envelope with a typed field changed, and
  // with its auth header changed (a new sequence number, as if not a replay).
  RawPublisher raw(kDomain);
  for (TeamTopic t : {TeamTopic::Mission, TeamTopic::Goal, TeamTopic::Statements})
    ASSERT_TRUE(raw.open(t, 4)) << topic_name(t);  // l0, l1, forger, spy
  {
    OutgoingSample out;  // "found the clock" -> "found the block": same length, so only the MAC fails
    raw.typed<dvlc_team_StatementSample>(*found, 0, out).body._u.discovery.statement =
        const_cast<char*>("found the block");
    ASSERT_EQ(raw.write(TeamTopic::Statements, out.data()), DDS_RETCODE_OK);  // bad MAC
    OutgoingSample longer;  // a longer payload than the sealed header's length: malformed
    raw.typed<dvlc_team_StatementSample>(*found, 0, longer).body._u.discovery.target =
        const_cast<char*>("fire extinguisher");
    ASSERT_EQ(raw.write(TeamTopic::Statements, longer.data()), DDS_RETCODE_OK);  // malformed
  }
  {
    OutgoingSample out;
    auto& g = raw.typed<dvlc_team_GoalSample>(*goal, 0, out);
    ASSERT_EQ(g.auth._length, kAuthOverhead);
    g.auth._buffer[15] ^= 0x40;  // the sequence number's last byte
    ASSERT_EQ(raw.write(TeamTopic::Goal, out.data()), DDS_RETCODE_OK);  // bad MAC
  }
  forger->publish(recorded[0]);                                                // replayed
  forger->publish(recorded[1]);                                                // replayed
  // Malformed samples, rejected by robot 1's DDS link before authentication.
  {
    dvlc_team_MissionSample m{};
    m.sender = 0;
    m.body._d = 99;  // no such kind
    ASSERT_EQ(raw.write(TeamTopic::Mission, &m), DDS_RETCODE_OK);
    std::string longest(kMaxStringBytes + 1, 'x');
    m.body._d = static_cast<uint8_t>(TeamMessage(TerminationMsg{}).index());
    m.body._u.termination.reason = longest.data();
    ASSERT_EQ(raw.write(TeamTopic::Mission, &m), DDS_RETCODE_OK);
    std::vector<char*> objects(kMaxSequenceItems + 1, const_cast<char*>("clock,1,2"));
    dvlc_team_StatementSample sc{};
    sc.body._d = static_cast<uint8_t>(TeamMessage(SceneMsg{}).index());
    sc.body._u.scene.objects = {static_cast<uint32_t>(objects.size()), static_cast<uint32_t>(objects.size()),
                                objects.data(), false};
    ASSERT_EQ(raw.write(TeamTopic::Statements, &sc), DDS_RETCODE_OK);
    OutgoingSample out;
    auto& g = raw.typed<dvlc_team_GoalSample>(*goal, 0, out);
    g.auth._length = kAuthOverhead - 1;  // neither plain nor a header and MAC
    ASSERT_EQ(raw.write(TeamTopic::Goal, out.data()), DDS_RETCODE_OK);
  }
  // And one more genuine message, after them.
  a0.publish(TerminationMsg{"genuine end"});

  ASSERT_TRUE(ddstest::wait_until([&] {
    while (auto e = a1.receive()) got.push_back(*e);
    const auto& s = a1.auth_stats();
    return got.size() >= 3 && s.unsigned_messages >= 2 && s.bad_mac >= 3 && s.malformed >= 1 && s.replayed >= 2 &&
           l1->dds_stats().decode_errors >= 4;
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
  EXPECT_EQ(s.bad_mac, 3u);
  EXPECT_EQ(s.replayed, 2u);
  EXPECT_EQ(s.malformed, 1u);
  EXPECT_EQ(s.accepted, 3u);
  EXPECT_EQ(l1->dds_stats().decode_errors, 4u) << l1->status();
  EXPECT_EQ(l1->stats().rejected, 4u);
  EXPECT_EQ(a1.stats().rejected, s.rejected() + l1->stats().rejected);
  std::printf("%s\n%s", a1.status().c_str(), l1->status().c_str());
}

// The same over Cyclone DDS against a running dvlcd (hal: sim, its world
// started by the test): drone 0 of a two-drone team whose team file names a
// fleet key, so dvlcd wraps its DDS link in an AuthenticatedTeamLink on the
// world's sim clock. A forger claiming to be robot 1 sends a plain
// termination, one sealed with another key, a genuine message (sealed with
// the fleet key at the daemon's sim time, read from robot 0's own envelopes)
// and then that message again, robot 0's own message back as if from 1, and
// one sealed 100 s in the past. The daemon rejects and counts each (its log:
// "AUTH rejected ... unsigned=1 bad_mac=1 wrong_sender=1 replayed=1
// stale=1"); raw samples of an unknown kind, a string and a sequence too long
// do not reach authentication (the counters stay as they are). It keeps
// running (state messages after the forgeries) and obeys the genuine sealed
// termination at the end.
namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

using dvlc::testing::auth_counter;

}  // namespace

TEST(DdsForgedPublisher, RunningDaemonRejectsAndCountsForgedAndReplayedMessages) {
  constexpr int kTeamDomain = 84, kSimDomain = 85;
  const std::string dir = (fs::temp_directory_path() / fmt::format("dvlc_dds_forged_{}", getpid())).string();
  fs::remove_all(dir);
  fs::create_directories(dir + "/config");
  fs::create_directory_symlink(fs::absolute(DVLC_SOURCE_DIR "/prompts"), dir + "/prompts");
  const std::string key_file = dir + "/config/fleet.key";
  std::ofstream(key_file) << std::string(64, 'a') << "\n";
  fs::permissions(key_file, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
  const std::vector<uint8_t> key(32, 0xaa);
  std::ofstream(dir + "/config/team.yaml")
      << "leader: 0\nfleet_key_file: \"" << key_file << "\"\nrobots:\n"
      << "  - {id: 0, robot_type: drone, description: \"Quadcopter drone with four cameras and a LiDAR; no arm.\", "
         "function: [search, fly], max_speed: 1.0, max_accel: 1.0, radius: 0.3, altitude: 1.5}\n"
      << "  - {id: 1, robot_type: drone, description: \"Quadcopter drone with four cameras and a LiDAR; no arm.\", "
         "function: [search, fly], max_speed: 1.0, max_accel: 1.0, radius: 0.3, altitude: 1.5}\n";
  std::ofstream(dir + "/scenario.yaml")
      << "name: forged_flat\nsize: [8.0, 6.0]\nwalls:\n  - [[0,0],[8,0],[8,6],[0,6],[0,0]]\n"
         "rooms:\n  - {name: office, type: Office, polygon: [[0,0],[8,0],[8,6],[0,6]]}\n"
         "objects:\n  - {name: clock, class: clock, position: [7.0, 5.8], size: [0.4, 0.1], height: 1.8}\n"
         "robots:\n  - {id: 0, start: [1.0, 1.0, 0.0]}\n"
         "mission:\n  instruction: \"Find the clock.\"\n  success:\n    objects: [clock]\n  budget_s: 600\n";
  tools::LaunchOptions o;
  o.scenario = dir + "/scenario.yaml";
  o.out_dir = dir + "/run";
  o.team_file = dir + "/config/team.yaml";
  o.cyclonedds = DVLC_CYCLONEDDS_XML;
  o.bin_dir = DVLC_BIN_DIR;
  o.speed = 1.0;
  o.team_domain = kTeamDomain;
  o.sim_domain = kSimDomain;
  o.reasoning_latency_s = 0.2;
  const auto plan = tools::make_launch_plan(o);
  ASSERT_EQ(plan.robots.size(), 1u);
  const auto& robot = plan.robots[0];
  tools::ProcessGroup procs;
  std::string err;
  ASSERT_GT(procs.spawn("world", plan.world_argv, plan.world_log, &err), 0) << err;
  const pid_t daemon = procs.spawn(robot.name, robot.argv, robot.log, &err);
  ASSERT_GT(daemon, 0) << err;
  ASSERT_TRUE(ddstest::wait_until([&] { return slurp(robot.log).find("team messages authenticated") != std::string::npos; },
                                  60s))
      << slurp(robot.log);

  // The forger (sender 1) and a listener with the fleet key (id 5: not in the team).
  ddstest::TestClock wall;
  auto forger = ddstest::open_link(ddstest::loopback_config(kTeamDomain, 1, {}), wall);
  auto tap = ddstest::open_link(ddstest::loopback_config(kTeamDomain, 5, {}), wall);
  // Robot 0's sealed messages: the last one, and the sim time it was sealed at.
  std::optional<SealedMsg> own;
  int64_t sim_ns = -1;
  size_t states = 0;
  auto listen = [&] {
    while (auto e = tap->receive()) {
      const auto* s = std::get_if<SealedMsg>(&e->body);
      if (!s || e->sender != 0) continue;
      auto opened = open_envelope(key, s->bytes);
      if (!opened) continue;
      own = *s;
      sim_ns = std::max(sim_ns, opened->header.timestamp_ns);
      if (auto m = decode_message(opened->payload); m && std::holds_alternative<RobotStateMsg>(*m)) ++states;
    }
  };
  ASSERT_TRUE(ddstest::wait_until([&] {
    listen();
    return own.has_value() && states >= 2;
  }, 60s)) << "no sealed state messages from robot 0\n" << slurp(robot.log);

  hal::ManualClock sim;  // the daemon's fleet clock, as its own envelopes tell it
  sim.set(hal::Time(sim_ns));
  AuthenticatedTeamLink sealer(*forger, key, sim, {30s, {0}});
  AuthenticatedTeamLink wrong(*forger, kOtherKey, sim);
  hal::ManualClock past;
  past.set(hal::Time(sim_ns) - 100s);
  AuthenticatedTeamLink old(*forger, key, past, {30s, {0}});

  // One at a time: the daemon reads its link once per agent tick (0.1 s), and
  // a sender's newer sample on a topic may replace an unread older one.
  auto send = [&](const TeamMessage& m) {
    forger->publish(m);
    std::this_thread::sleep_for(400ms);
  };
  send(TerminationMsg{"forged: unsigned"});                  // unsigned
  send(wrong.seal(TerminationMsg{"forged: wrong key"}));     // bad MAC
  const SealedMsg genuine = sealer.seal(DiscoveryMsg{"robot 1 checked the hall", "", false, {2, 2}});
  send(genuine);                                             // accepted
  send(genuine);                                             // replayed
  send(*own);                                                // wrong sender (robot 0's own, from 1)
  send(old.seal(GoalMsg{true, {1, 1}}));                     // stale
  // Malformed raw samples (rejected by the daemon's DDS link, never authenticated).
  RawPublisher raw(kTeamDomain);
  ASSERT_TRUE(raw.open(TeamTopic::Mission, 3));  // the daemon, the forger, the tap
  ASSERT_TRUE(raw.open(TeamTopic::Statements, 3));
  {
    dvlc_team_MissionSample m{};
    m.sender = 1;
    m.body._d = 200;  // no such kind
    ASSERT_EQ(raw.write(TeamTopic::Mission, &m), DDS_RETCODE_OK);
    std::string longest(kMaxStringBytes + 1, 'x');
    m.body._d = static_cast<uint8_t>(TeamMessage(TerminationMsg{}).index());
    m.body._u.termination.reason = longest.data();
    ASSERT_EQ(raw.write(TeamTopic::Mission, &m), DDS_RETCODE_OK);
    std::vector<char*> objects(kMaxSequenceItems + 1, const_cast<char*>("clock,1,2"));
    dvlc_team_StatementSample sc{};
    sc.sender = 1;
    sc.body._d = static_cast<uint8_t>(TeamMessage(SceneMsg{}).index());
    sc.body._u.scene.objects = {static_cast<uint32_t>(objects.size()), static_cast<uint32_t>(objects.size()),
                                objects.data(), false};
    ASSERT_EQ(raw.write(TeamTopic::Statements, &sc), DDS_RETCODE_OK);
    std::this_thread::sleep_for(1s);  // taken by the daemon before its counters are read below
  }
  ASSERT_TRUE(ddstest::wait_until([&] {
    const auto log = slurp(robot.log);
    return auth_counter(log, "unsigned") >= 1 && auth_counter(log, "bad_mac") >= 1 &&
           auth_counter(log, "replayed") >= 1 && auth_counter(log, "wrong_sender") >= 1 &&
           auth_counter(log, "stale") >= 1;
  }, 30s)) << slurp(robot.log);
  const auto log = slurp(robot.log);
  EXPECT_EQ(auth_counter(log, "unsigned"), 1);
  EXPECT_EQ(auth_counter(log, "bad_mac"), 1);
  EXPECT_EQ(auth_counter(log, "replayed"), 1);
  EXPECT_EQ(auth_counter(log, "wrong_sender"), 1);
  EXPECT_EQ(auth_counter(log, "stale"), 1);
  EXPECT_EQ(log.find(std::string(64, 'a')), std::string::npos) << "the key is in the log";

  // The forged termination changed nothing: robot 0 keeps sending its state.
  const size_t before = states;
  ASSERT_TRUE(ddstest::wait_until([&] {
    listen();
    return states >= before + 2;
  }, 20s)) << "robot 0 fell silent after the forgeries\n" << slurp(robot.log);
  EXPECT_TRUE(procs.running(daemon));
  // A genuine sealed termination is obeyed: robot 0 ends (no more state messages).
  sim.set(hal::Time(sim_ns));
  sealer.publish(TerminationMsg{"genuine end"});
  std::this_thread::sleep_for(3s);
  listen();
  const size_t after_end = states;
  std::this_thread::sleep_for(3s);
  listen();
  EXPECT_LE(states, after_end + 1) << "robot 0 did not obey the genuine termination";
  procs.stop_all(5s);
  if (!HasFailure()) fs::remove_all(dir);
}
