#pragma once
// The team's topics and their delivery guarantee, shared by the Cyclone DDS
// link (which maps them to DDS topics and QoS) and the in-process bus (which
// models packet loss as that transport sees it). No DDS in here.
//
// | topic            | messages                         | reliability | durability      | history (wr/rd) |
// |------------------|----------------------------------|-------------|-----------------|-----------------|
// | dvlc_mission     | MissionMsg, TerminationMsg       | reliable    | transient-local | keep-last 8/16  |
// | dvlc_allocation  | proposal, review, accepted       | reliable    | transient-local | keep-last 32/64 |
// | dvlc_assistance  | request, accept, done            | reliable    | transient-local | keep-last 32/64 |
// | dvlc_goal        | GoalMsg (the claimed goal)       | reliable    | transient-local | keep-last 1/4   |
// | dvlc_statements  | DiscoveryMsg, SceneMsg           | reliable    | transient-local | keep-last 256   |
// | dvlc_map         | MapDeltaMsg (zlib inside)        | reliable    | volatile        | keep-last 64/256|
// | dvlc_candidates  | CandidatesMsg                    | reliable    | volatile        | keep-last 4/8   |
// | dvlc_state       | RobotStateMsg                    | best-effort | volatile        | keep-last 1/1   |
// | dvlc_presence    | (link internal: incarnation)     | reliable    | transient-local | keep-last 1/1   |
#include <array>
#include <cstddef>
#include <cstdint>

#include "onboard/team/messages.hpp"

namespace dvlc::onboard {

enum class TeamTopic : uint8_t { Mission, Allocation, Assistance, Goal, Statements, Map, Candidates, State, Presence };
inline constexpr size_t kTeamTopicCount = 9;

struct TeamTopicSpec {
  const char* name;  // the DDS topic name
  bool reliable;     // false: best-effort (a lost packet is a lost message)
  bool transient_local;
  int32_t writer_depth;  // keep-last depth per sender
  int32_t reader_depth;
};

// The table above, indexed by TeamTopic.
const std::array<TeamTopicSpec, kTeamTopicCount>& team_topics();
const TeamTopicSpec& topic_spec(TeamTopic t);
const char* topic_name(TeamTopic t);  // "dvlc_mission", ...
bool topic_reliable(TeamTopic t);
// The topic a message travels on (a SealedMsg: its inner message's topic).
TeamTopic topic_of(const TeamMessage& m);

}  // namespace dvlc::onboard
