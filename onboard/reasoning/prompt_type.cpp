#include "onboard/reasoning/prompt_type.hpp"

#include <array>
#include <utility>

namespace dvlc::onboard {

namespace {
constexpr std::array<std::pair<PromptType, std::string_view>, kPromptTypeCount> kNames{{
    {PromptType::RoomClassification, "PROMPT_TYPE_ROOM_PREDICTION"},
    {PromptType::PlaceSelection, "PROMPT_TYPE_PLACE_PREDICTION"},
    {PromptType::LeaderDecomposition, "PROMPT_TYPE_TASK_ASSIGN_PREDICTION"},
    {PromptType::FollowerReview, "PROMPT_TYPE_TASK_ASSIGN_FOLLOW_PREDICTION"},
    {PromptType::ExplorationSelection, "PROMPT_TYPE_LOCAL_PLAN_PREDICTION"},
    {PromptType::Grounding, "PROMPT_TYPE_LOCAL_PLAN_PREDICTION_A"},
    {PromptType::Verification, "PROMPT_TYPE_LOCAL_PLAN_PREDICTION_AA"},
    {PromptType::BlockedDoor, "PROMPT_TYPE_LOCAL_PLAN_PREDICTION_B"},
    {PromptType::TaskSummary, "PROMPT_TYPE_TASK_CHAT_PREDICTION"},
    {PromptType::Termination, "PROMPT_TYPE_TASK_OVER_PREDICTION"},
}};
}  // namespace

std::string_view prompt_type_name(PromptType t) {
  for (const auto& [k, n] : kNames)
    if (k == t) return n;
  return "PROMPT_TYPE_UNKNOWN";
}

std::optional<PromptType> prompt_type_from_name(std::string_view name) {
  // Camera-bound variants carry a trailing digit: ..._A1, ..._AA3, ..._B2.
  if (!name.empty() && name.back() >= '1' && name.back() <= '3') name.remove_suffix(1);
  for (const auto& [k, n] : kNames)
    if (n == name) return k;
  return std::nullopt;
}

std::string_view prompt_file_name(PromptType t, bool manipulator_variant) {
  switch (t) {
    case PromptType::RoomClassification: return "room_classification.txt";
    case PromptType::PlaceSelection: return "place_selection.txt";
    case PromptType::LeaderDecomposition: return "leader_decomposition.txt";
    case PromptType::FollowerReview:
      return manipulator_variant ? "follower_review_manipulator.txt" : "follower_review_uav.txt";
    case PromptType::ExplorationSelection: return "exploration_selection.txt";
    case PromptType::Grounding: return "single_view_grounding.txt";
    case PromptType::Verification: return "multi_view_verification.txt";
    case PromptType::BlockedDoor: return "blocked_door.txt";
    case PromptType::TaskSummary: return "task_summary.txt";
    case PromptType::Termination: return "mission_termination.txt";
  }
  return "unknown.txt";
}

}  // namespace dvlc::onboard
