// Forged, tampered, replayed and stale team messages against real agents in a
// small simulated building, every robot behind an AuthenticatedTeamLink over
// the in-process MemoryTeamBus: each is rejected and counted, and the
// receiving robots end up exactly as a twin world that never saw them.
// Without the authentication the same forged termination stops a robot (so
// the attack is real), and the same messages properly sealed are obeyed (so
// the check is not just deaf).
#include <gtest/gtest.h>

#include "hal/manual_clock.hpp"
#include "onboard/team/auth_envelope.hpp"
#include "onboard/team/authenticated_team_link.hpp"
#include "tests/integration/security/security_world.hpp"

using namespace dvlc;
using namespace dvlc::onboard;
using namespace dvlc::sectest;
using namespace std::chrono_literals;

namespace {

const std::vector<uint8_t> kFleetKey(32, 0x3c);
const std::vector<uint8_t> kOtherKey(32, 0xc3);

SecurityWorldOptions authenticated() {
  SecurityWorldOptions o;
  o.wrap_link = [](int, MemoryTeamLink& raw, const hal::Clock& clock) -> std::unique_ptr<TeamLink> {
    return std::make_unique<AuthenticatedTeamLink>(raw, kFleetKey, clock, AuthOptions{30s, {0, 1, 2}});
  };
  return o;
}

AuthenticatedTeamLink& auth(Robot& r) { return dynamic_cast<AuthenticatedTeamLink&>(*r.link); }

// What must be identical between the attacked world and its twin.
std::string fingerprint(SecurityWorld& w) {
  std::string s;
  char buf[256];
  for (auto& r : w.robots()) {
    const auto st = r.agent->status();
    std::snprintf(buf, sizeof buf, "robot %d phase %s mode %s steps %d history %zu target %s pose %.4f %.4f | ", r.id,
                  to_string(st.phase), to_string(st.mode), st.steps, st.history,
                  st.target ? (std::to_string(st.target->x) + "," + std::to_string(st.target->y)).c_str() : "-",
                  st.pose.x, st.pose.y);
    s += buf;
  }
  return s;
}

AssistRequestMsg forged_request() {
  return AssistRequestMsg{777, "closed door", {5.0, 3.0}, {5.75, 3.0}, "open_door", 2};
}

// Robot 0's sealed messages seen on the bus by an eavesdropper (id 9).
std::vector<SealedMsg> eavesdrop(MemoryTeamLink& tap) {
  std::vector<SealedMsg> out;
  while (auto e = tap.receive())
    if (e->sender == 0)
      if (auto* s = std::get_if<SealedMsg>(&e->body)) out.push_back(*s);
  return out;
}

}  // namespace

TEST(ForgedTeamMessages, WithoutAuthenticationAForgedTerminationStopsARobot) {
  SecurityWorld w;
  w.start_mission();
  w.run_for(6.0);
  ASSERT_NE(w.robot(1).agent->status().phase, Phase::Done);
  MemoryTeamLink attacker(w.bus(), 0);  // claims to be robot 0
  attacker.publish(TerminationMsg{"forged: mission over"});
  w.run_for(1.0);
  EXPECT_EQ(w.robot(1).agent->status().phase, Phase::Done) << "the attack this test guards against";
}

TEST(ForgedTeamMessages, RejectedCountedAndTheTeamEndsExactlyAsItsTwin) {
  SecurityWorld attacked(authenticated()), twin(authenticated());
  MemoryTeamLink tap(attacked.bus(), 9);
  attacked.start_mission();
  twin.start_mission();
  attacked.run_for(8.0);
  twin.run_for(8.0);
  ASSERT_EQ(fingerprint(attacked), fingerprint(twin)) << "the twins must be deterministic";
  ASSERT_NE(attacked.robot(1).agent->status().phase, Phase::Done);
  const auto captured = eavesdrop(tap);
  ASSERT_FALSE(captured.empty());

  MemoryTeamLink attacker(attacked.bus(), 0);  // a forged publisher claiming to be robot 0
  // 1. unsigned
  attacker.publish(TerminationMsg{"forged: mission over"});
  attacker.publish(forged_request());
  attacker.publish(DiscoveryMsg{"found the clock", "clock", false, {11, 1}});
  // 2. sealed with a key that is not the fleet's
  AuthenticatedTeamLink wrong_key(attacker, kOtherKey, attacked.clock());
  attacker.publish(wrong_key.seal(TerminationMsg{"forged with another key"}));
  attacker.publish(wrong_key.seal(forged_request()));
  // 3. robot 0's genuine messages, tampered (one byte of each)
  int tampered = 0;
  for (const auto& s : captured) {
    SealedMsg t = s;
    t.bytes[kAuthHeaderSize + 1] ^= 0x20;
    attacker.publish(t);
    ++tampered;
  }
  // 4. replayed as they were
  for (const auto& s : captured) attacker.publish(s);
  // 5. stale: sealed with the fleet key (a recording from an earlier mission), 40 s old
  hal::ManualClock earlier(attacked.clock().now() - 40s);
  AuthenticatedTeamLink recorder(attacker, kFleetKey, earlier);
  attacker.publish(recorder.seal(TerminationMsg{"an old mission is over"}));
  attacker.publish(recorder.seal(forged_request()));

  attacked.run_for(6.0);
  twin.run_for(6.0);
  EXPECT_EQ(fingerprint(attacked), fingerprint(twin));
  for (int id : {1, 2}) {
    Robot& r = attacked.robot(id);
    EXPECT_NE(r.agent->status().phase, Phase::Done) << "robot " << id;
    const AuthStats& a = auth(r).auth_stats();
    EXPECT_EQ(a.unsigned_messages, 3u) << auth(r).status();
    EXPECT_EQ(a.bad_mac, 2u + tampered) << auth(r).status();
    // The two recorded (stale) messages count as replayed instead when robot 0
    // has since sent a newer one of the same kind (it may ask for the door).
    EXPECT_EQ(a.replayed + a.stale, captured.size() + 2) << auth(r).status();
    EXPECT_GE(a.stale, 1u) << auth(r).status();
    EXPECT_EQ(a.wrong_sender + a.malformed, 0u) << auth(r).status();
    EXPECT_EQ(r.link->stats().rejected, a.rejected());
    // The same events, in the same order, as the twin's robot.
    const auto& te = twin.robot(id).events;
    ASSERT_EQ(r.events.size(), te.size()) << "robot " << id;
    for (size_t i = 0; i < te.size(); ++i) {
      EXPECT_EQ(r.events[i].kind, te[i].kind) << "robot " << id << " event " << i;
      EXPECT_EQ(r.events[i].detail, te[i].detail) << "robot " << id << " event " << i;
    }
  }
  EXPECT_EQ(auth(attacked.robot(2)).auth_stats().rejected(), 7u + tampered + captured.size());
  EXPECT_EQ(auth(twin.robot(2)).auth_stats().rejected(), 0u);
}

TEST(ForgedTeamMessages, TheSameRequestAndTerminationProperlySealedAreObeyed) {
  SecurityWorld w(authenticated());
  w.start_mission();
  w.run_for(8.0);
  // Robot 0's own link (the fleet key, its sequence) asks for the door.
  w.robot(0).link->publish(forged_request());
  w.run_for(2.0);
  bool accepted = false;
  for (const auto& e : w.robot(2).events) accepted |= e.kind == AgentEventKind::AssistAccept;
  EXPECT_TRUE(accepted) << "a genuine assistance request reaches the manipulator";
  w.robot(0).link->publish(TerminationMsg{"genuine"});
  w.run_for(1.0);
  EXPECT_EQ(w.robot(1).agent->status().phase, Phase::Done);
  EXPECT_EQ(w.robot(2).agent->status().phase, Phase::Done);
  EXPECT_EQ(auth(w.robot(1)).auth_stats().rejected(), 0u) << auth(w.robot(1)).status();
}
