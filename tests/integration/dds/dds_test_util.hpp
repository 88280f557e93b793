#pragma once
// Shared by the DDS link tests, the teammate helper and the traffic
// measurement: a steady clock, link set-up on loopback, one message of every
// kind, and polling helpers.
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "hal/clock.hpp"
#include "onboard/team/dds_team_link.hpp"
#include "onboard/team/team_codec.hpp"

namespace dvlc::onboard::ddstest {

class TestClock final : public hal::Clock {
 public:
  hal::Time now() const override {
    return std::chrono::duration_cast<hal::Time>(std::chrono::steady_clock::now().time_since_epoch());
  }
};

inline DdsTeamLinkConfig loopback_config(int domain, int self, std::vector<int> team, std::string extra = "") {
  DdsTeamLinkConfig c;
  c.domain_id = domain;
  c.self_id = self;
  c.team = std::move(team);
  c.cyclone_config = std::string("file://") + DVLC_CYCLONEDDS_XML;
  if (!extra.empty()) c.cyclone_config += "," + extra;
  return c;
}

inline std::unique_ptr<DdsTeamLink> open_link(const DdsTeamLinkConfig& c, const hal::Clock& clock) {
  std::string err;
  auto link = DdsTeamLink::open(c, clock, &err);
  if (!link) throw std::runtime_error(err);
  return link;
}

// Polls `pred` every 5 ms until true or `timeout`; true when it held.
inline bool wait_until(const std::function<bool()>& pred, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return pred();
}

// Every link sees every other one alive and matched on every data topic.
inline bool all_discovered(const std::vector<DdsTeamLink*>& links) {
  for (auto* l : links) {
    l->poll();
    if (static_cast<int>(l->live_teammates().size()) < static_cast<int>(links.size()) - 1) return false;
    for (size_t t = 0; t + 1 < kTeamTopicCount; ++t) {
      const auto topic = static_cast<TeamTopic>(t);
      if (l->matched_writers(topic) < static_cast<int>(links.size()) - 1) return false;
      if (l->matched_readers(topic) < static_cast<int>(links.size()) - 1) return false;
    }
  }
  return true;
}

// One message of each of the 14 kinds, in TeamMessage order.
inline std::vector<TeamMessage> one_of_each(int salt = 0) {
  std::vector<TeamMessage> v;
  v.push_back(MissionMsg{"Find the clock and check the garage. #" + std::to_string(salt), 0});
  v.push_back(AllocationProposal{1, "{\"0\":\"search the west\",\"1\":\"garage\"}"});
  v.push_back(AllocationReview{1, false, "robot 1 cannot open doors"});
  v.push_back(AllocationAccepted{"{\"0\":\"west\"}", {"search the west wing", "open the garage door"}});
  RobotStateMsg st;
  st.pose = {3.5 + salt, -1.25, 1.2, 0.75};
  st.mode = "explore";
  st.has_goal = true;
  st.goal = {7.0, 8.5};
  st.steps = 4 + salt;
  v.push_back(st);
  MapDeltaMsg md;
  md.first_index = 1200;
  md.cell_count = 4000;
  for (int i = 0; i < 400; ++i) {
    md.rle.push_back(static_cast<uint8_t>(1 + (i * 7 + salt) % 100));
    md.rle.push_back(static_cast<uint8_t>(1 + i % 2));
  }
  v.push_back(md);
  v.push_back(CandidatesMsg{{{{1.0, 2.0}, false, ""}, {{4.5, 6.0}, true, "closed door"}}});
  v.push_back(GoalMsg{true, {9.25, 3.5}});
  v.push_back(SceneMsg{{2.0, 2.0}, "a garage with a workbench", {"clock,3.2,4.1", "car,2.0,2.5"}});
  v.push_back(DiscoveryMsg{"found the clock on the garage wall", "clock", false, {3.2, 4.1}});
  v.push_back(AssistRequestMsg{42, "closed door", {8.0, 6.7}, {8.6, 6.7}, "open_door", 2});
  v.push_back(AssistAcceptMsg{42, 1});
  v.push_back(AssistDoneMsg{42, 1, true});
  v.push_back(TerminationMsg{"all targets found"});
  return v;
}

inline bool same_message(const TeamMessage& a, const TeamMessage& b) { return encode_message(a) == encode_message(b); }

inline std::vector<Envelope> drain(TeamLink& link) {
  std::vector<Envelope> out;
  while (auto e = link.receive()) out.push_back(std::move(*e));
  return out;
}

}  // namespace dvlc::onboard::ddstest
