#include "onboard/team/team_topics.hpp"

#include <iterator>

namespace dvlc::onboard {

namespace {

// The table of the header comment, by TeamTopic.
constexpr std::array<TeamTopicSpec, kTeamTopicCount> kTopics = {{
    {"dvlc_mission", true, true, 8, 16},
    {"dvlc_allocation", true, true, 32, 64},
    {"dvlc_assistance", true, true, 32, 64},
    {"dvlc_goal", true, true, 1, 4},
    {"dvlc_statements", true, true, 256, 256},
    {"dvlc_map", true, false, 64, 256},
    {"dvlc_candidates", true, false, 4, 8},
    {"dvlc_state", false, false, 1, 1},
    {"dvlc_presence", true, true, 1, 1},
}};

}  // namespace

const std::array<TeamTopicSpec, kTeamTopicCount>& team_topics() { return kTopics; }
const TeamTopicSpec& topic_spec(TeamTopic t) { return kTopics[static_cast<size_t>(t)]; }
const char* topic_name(TeamTopic t) { return topic_spec(t).name; }
bool topic_reliable(TeamTopic t) { return topic_spec(t).reliable; }

TeamTopic topic_of(const TeamMessage& m) {
  struct V {
    TeamTopic operator()(const MissionMsg&) const { return TeamTopic::Mission; }
    TeamTopic operator()(const TerminationMsg&) const { return TeamTopic::Mission; }
    TeamTopic operator()(const AllocationProposal&) const { return TeamTopic::Allocation; }
    TeamTopic operator()(const AllocationReview&) const { return TeamTopic::Allocation; }
    TeamTopic operator()(const AllocationAccepted&) const { return TeamTopic::Allocation; }
    TeamTopic operator()(const RobotStateMsg&) const { return TeamTopic::State; }
    TeamTopic operator()(const MapDeltaMsg&) const { return TeamTopic::Map; }
    TeamTopic operator()(const CandidatesMsg&) const { return TeamTopic::Candidates; }
    TeamTopic operator()(const GoalMsg&) const { return TeamTopic::Goal; }
    TeamTopic operator()(const SceneMsg&) const { return TeamTopic::Statements; }
    TeamTopic operator()(const DiscoveryMsg&) const { return TeamTopic::Statements; }
    TeamTopic operator()(const AssistRequestMsg&) const { return TeamTopic::Assistance; }
    TeamTopic operator()(const AssistAcceptMsg&) const { return TeamTopic::Assistance; }
    TeamTopic operator()(const AssistDoneMsg&) const { return TeamTopic::Assistance; }
    // An authenticated message travels on its inner message's topic (same QoS).
    TeamTopic operator()(const SealedMsg& s) const {
      using T = TeamTopic;
      static constexpr T kByKind[] = {T::Mission,    T::Allocation, T::Allocation, T::Allocation, T::State,
                                      T::Map,        T::Candidates, T::Goal,       T::Statements, T::Statements,
                                      T::Assistance, T::Assistance, T::Assistance, T::Mission};
      static_assert(std::size(kByKind) + 1 == std::variant_size_v<TeamMessage>);
      return s.kind < std::size(kByKind) ? kByKind[s.kind] : T::Mission;
    }
  };
  return std::visit(V{}, m);
}

}  // namespace dvlc::onboard
