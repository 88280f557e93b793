#pragma once
// The ten prompt types of the D-VLC contracts (paper, "Prompt inventory").
// Camera-bound variants (A1..A3, AA1..AA3, B1..B3) share one template and
// differ only by the camera index carried in the request.
#include <optional>
#include <string_view>

namespace dvlc::onboard {

enum class PromptType {
  RoomClassification,   // PROMPT_TYPE_ROOM_PREDICTION
  PlaceSelection,       // PROMPT_TYPE_PLACE_PREDICTION
  LeaderDecomposition,  // PROMPT_TYPE_TASK_ASSIGN_PREDICTION
  FollowerReview,       // PROMPT_TYPE_TASK_ASSIGN_FOLLOW_PREDICTION (uav and manipulator templates)
  ExplorationSelection, // PROMPT_TYPE_LOCAL_PLAN_PREDICTION
  Grounding,            // PROMPT_TYPE_LOCAL_PLAN_PREDICTION_A (A1..A3)
  Verification,         // PROMPT_TYPE_LOCAL_PLAN_PREDICTION_AA (AA1..AA3)
  BlockedDoor,          // PROMPT_TYPE_LOCAL_PLAN_PREDICTION_B (B1..B3)
  TaskSummary,          // PROMPT_TYPE_TASK_CHAT_PREDICTION
  Termination,          // PROMPT_TYPE_TASK_OVER_PREDICTION
};

constexpr int kPromptTypeCount = 10;

// The wire name of a prompt type, as the paper's PromptMsg.prompt_type.
std::string_view prompt_type_name(PromptType t);
std::optional<PromptType> prompt_type_from_name(std::string_view name);
// Name of the system prompt file in prompts/ (follower review has two).
std::string_view prompt_file_name(PromptType t, bool manipulator_variant = false);

}  // namespace dvlc::onboard
