#pragma once
// Typed requests and replies of the ten prompt contracts. `to_user_json`
// builds the runtime user JSON exactly to the contract's field names; the
// `parse_*` functions read a reply strictly and validate every field against
// what was offered (ids, image size, team ids, string bounds). Nothing a
// model replies reaches the agent without passing through them.
#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "hal/types.hpp"
#include "onboard/reasoning/prompt_type.hpp"

namespace dvlc::onboard {

using Json = nlohmann::json;

struct RobotDescription {  // one entry of swarm_situations
  int id = 0;
  std::string robot_type;  // drone | mobile_manipulator
  std::string description;
  std::vector<std::string> function;  // search, fly, navigate, open_door, pick_up, place
  bool can(const std::string& f) const;
};

struct HistoryEntry {  // key_action_history
  int action_robot_id = 0;
  std::string statement;
};

// ---- requests ---------------------------------------------------------------
struct AreaObservation {
  std::string id;
  double width = 0, height = 0;
  std::vector<std::string> objects;  // "name,x,y"
};
struct RoomClassificationRequest { std::vector<AreaObservation> areas; };

struct PlaceSelectionRequest {
  std::string overall_task;
  std::vector<std::pair<int, std::string>> explored_rooms;    // room_id, description
  std::vector<std::pair<int, std::string>> detected_objects;  // object_id, description
};

struct AllocationRequest {  // leader decomposition and follower review
  int my_id = 0;
  std::string overall_task;
  std::vector<RobotDescription> swarm;
  std::vector<std::string> task_assign_chat;
};

struct ExplorationRequest {
  std::vector<int> candidate_ids;
  std::vector<int> teammate_ids;
  // Context beyond the two contract fields (the paper's main text: task,
  // subtasks, room descriptions): a model may use them, none is required.
  std::string overall_task;
  std::vector<std::string> pending_subtasks;
  std::vector<std::pair<int, std::string>> room_descriptions;  // room_id, description
  std::vector<std::pair<int, int>> candidate_rooms;             // candidate id, room id (-1 none)
  hal::Image minimap;
};

struct GroundingRequest {
  std::vector<std::string> object_need;
  int camera = 0;
  hal::Image image;
};

struct VerificationRequest {
  int my_id = 0;
  std::string overall_task;
  std::vector<HistoryEntry> key_action_history;
  std::vector<hal::Image> images;  // numbered photos, index = camera
};

struct BlockedDoorRequest {
  int my_id = 0;
  std::vector<RobotDescription> swarm;
  int camera = 0;
  hal::Image image;
};

struct TaskSummaryRequest {
  int my_id = 0;
  std::string overall_task;
  std::vector<HistoryEntry> key_action_history;
  std::vector<hal::Image> images;
};

struct TerminationRequest {
  int my_id = 0;
  std::string overall_task;
  std::vector<HistoryEntry> key_action_history;
  std::string my_current_observation;
};

// ---- replies ----------------------------------------------------------------
struct RoomResult {
  std::string id, description, area_type;
};
struct RoomClassificationReply { std::vector<RoomResult> results; };
struct PlaceSelectionReply { int action = -1; int id = -1; };
struct LeaderReply { std::string task_assign; };
struct FollowerReply { bool task_done = true; std::string feedback; };
struct ExplorationReply { int explore_area_id = -1; };
struct BoundingBox {
  int x_min = 0, y_min = 0, x_max = 0, y_max = 0;
  int width() const { return x_max - x_min; }
  int height() const { return y_max - y_min; }
};
struct GroundingReply { int action_type = 0; BoundingBox box; };
struct VerificationReply { bool found = false; std::vector<int> in_which_photo; std::string object; };
struct BlockedDoorReply {
  bool need_operate = false;
  std::optional<int> operation_robot_id;
  BoundingBox box;
  std::string message;
};
struct TaskSummaryReply { bool completed = false; std::string statement; };
struct TerminationReply { bool task_over = false; std::string reason; };

// A request as every backend receives it: the prompt type, the user JSON of
// the contract, and the images that go with it.
struct ReasonerRequest {
  PromptType type = PromptType::Termination;
  int robot_id = 0;
  bool manipulator_variant = false;  // follower review template
  int camera = -1;                   // camera-bound variants
  Json user;
  std::vector<hal::Image> images;
};

ReasonerRequest make_request(int robot, const RoomClassificationRequest& r);
ReasonerRequest make_request(int robot, const PlaceSelectionRequest& r);
ReasonerRequest make_leader_request(const AllocationRequest& r);
ReasonerRequest make_follower_request(const AllocationRequest& r, bool manipulator);
// The requests with images take them by value: pass an rvalue and the images
// are moved into the ReasonerRequest instead of copied.
ReasonerRequest make_request(int robot, ExplorationRequest r);
ReasonerRequest make_request(int robot, GroundingRequest r);
ReasonerRequest make_request(int robot, VerificationRequest r);
ReasonerRequest make_request(int robot, BlockedDoorRequest r);
ReasonerRequest make_request(int robot, TaskSummaryRequest r);
ReasonerRequest make_request(int robot, const TerminationRequest& r);

Json to_json(const RobotDescription& d);
std::optional<RobotDescription> robot_description_from_json(const Json& j);
Json history_to_json(const std::vector<HistoryEntry>& h);
std::vector<HistoryEntry> history_from_json(const Json& j);

// Replies as JSON with the contract's field names (areaType,
// task_assign_feedback, task_over_reason, bounding_box as [x0,y0,x1,y1]).
// Used by the built-in reasoner and by tests; added to the architect's API.
Json box_json(const BoundingBox& b);
Json to_json(const RoomClassificationReply& r);
Json to_json(const PlaceSelectionReply& r);
Json to_json(const LeaderReply& r);
Json to_json(const FollowerReply& r);
Json to_json(const ExplorationReply& r);
Json to_json(const GroundingReply& r);
Json to_json(const VerificationReply& r);
Json to_json(const BlockedDoorReply& r);
Json to_json(const TaskSummaryReply& r);
Json to_json(const TerminationReply& r);

}  // namespace dvlc::onboard
