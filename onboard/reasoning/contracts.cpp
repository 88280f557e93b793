#include "onboard/reasoning/contracts.hpp"

#include <algorithm>
#include <utility>

namespace dvlc::onboard {

bool RobotDescription::can(const std::string& f) const {
  return std::find(function.begin(), function.end(), f) != function.end();
}

Json to_json(const RobotDescription& d) {
  return Json{{"id", d.id}, {"robot_type", d.robot_type}, {"description", d.description}, {"function", d.function}};
}

std::optional<RobotDescription> robot_description_from_json(const Json& j) {
  if (!j.is_object() || !j.contains("id") || !j["id"].is_number_integer()) return std::nullopt;
  RobotDescription d;
  d.id = j["id"].get<int>();
  if (auto it = j.find("robot_type"); it != j.end() && it->is_string()) d.robot_type = it->get<std::string>();
  if (auto it = j.find("description"); it != j.end() && it->is_string()) d.description = it->get<std::string>();
  if (auto it = j.find("function"); it != j.end() && it->is_array())
    for (const auto& f : *it)
      if (f.is_string()) d.function.push_back(f.get<std::string>());
  return d;
}

Json history_to_json(const std::vector<HistoryEntry>& h) {
  Json a = Json::array();
  for (const auto& e : h) a.push_back({{"action_robot_id", e.action_robot_id}, {"statement", e.statement}});
  return a;
}

std::vector<HistoryEntry> history_from_json(const Json& j) {
  std::vector<HistoryEntry> out;
  if (!j.is_array()) return out;
  for (const auto& e : j) {
    if (!e.is_object()) continue;
    HistoryEntry h;
    if (auto it = e.find("action_robot_id"); it != e.end() && it->is_number_integer()) h.action_robot_id = it->get<int>();
    if (auto it = e.find("statement"); it != e.end() && it->is_string()) h.statement = it->get<std::string>();
    else continue;
    out.push_back(std::move(h));
  }
  return out;
}

namespace {
Json swarm_json(const std::vector<RobotDescription>& swarm) {
  Json a = Json::array();
  for (const auto& d : swarm) a.push_back(to_json(d));
  return a;
}
ReasonerRequest base(PromptType t, int robot) {
  ReasonerRequest r;
  r.type = t;
  r.robot_id = robot;
  r.user = Json::object();
  return r;
}
}  // namespace

ReasonerRequest make_request(int robot, const RoomClassificationRequest& r) {
  auto q = base(PromptType::RoomClassification, robot);
  Json areas = Json::array();
  for (const auto& a : r.areas)
    areas.push_back({{"id", a.id},
                     {"dimensions", {{"width", a.width}, {"height", a.height}, {"unit", "m"}}},
                     {"objects", a.objects}});
  q.user["areas"] = std::move(areas);
  return q;
}

ReasonerRequest make_request(int robot, const PlaceSelectionRequest& r) {
  auto q = base(PromptType::PlaceSelection, robot);
  q.user["overall_task"] = r.overall_task;
  Json rooms = Json::array(), objects = Json::array();
  for (const auto& [id, d] : r.explored_rooms) rooms.push_back({{"room_id", id}, {"room_description", d}});
  for (const auto& [id, d] : r.detected_objects) objects.push_back({{"object_id", id}, {"object_description", d}});
  q.user["explored_rooms"] = std::move(rooms);
  q.user["detected_objects"] = std::move(objects);
  return q;
}

namespace {
ReasonerRequest allocation(PromptType t, const AllocationRequest& r) {
  auto q = base(t, r.my_id);
  q.user["my_id"] = r.my_id;
  q.user["overall_task"] = r.overall_task;
  q.user["swarm_situations"] = swarm_json(r.swarm);
  q.user["task_assign_chat"] = r.task_assign_chat;
  return q;
}
}  // namespace

ReasonerRequest make_leader_request(const AllocationRequest& r) {
  return allocation(PromptType::LeaderDecomposition, r);
}

ReasonerRequest make_follower_request(const AllocationRequest& r, bool manipulator) {
  auto q = allocation(PromptType::FollowerReview, r);
  q.manipulator_variant = manipulator;
  return q;
}

// The two contract fields always; the context fields only when non-empty.
ReasonerRequest make_request(int robot, ExplorationRequest r) {
  auto q = base(PromptType::ExplorationSelection, robot);
  q.user["candidate_ids"] = r.candidate_ids;
  q.user["teammate_ids"] = r.teammate_ids;
  if (!r.overall_task.empty()) q.user["overall_task"] = r.overall_task;
  if (!r.pending_subtasks.empty()) q.user["pending_subtasks"] = r.pending_subtasks;
  if (!r.room_descriptions.empty()) {
    Json a = Json::array();
    for (const auto& [id, d] : r.room_descriptions) a.push_back({{"room_id", id}, {"description", d}});
    q.user["room_descriptions"] = std::move(a);
  }
  if (!r.candidate_rooms.empty()) {
    Json a = Json::array();
    for (const auto& [id, room] : r.candidate_rooms) a.push_back({{"id", id}, {"room_id", room}});
    q.user["candidate_rooms"] = std::move(a);
  }
  if (!r.minimap.empty()) q.images.push_back(std::move(r.minimap));
  return q;
}

ReasonerRequest make_request(int robot, GroundingRequest r) {
  auto q = base(PromptType::Grounding, robot);
  q.camera = r.camera;
  q.user["object_need"] = r.object_need;
  if (!r.image.empty()) q.images.push_back(std::move(r.image));
  return q;
}

ReasonerRequest make_request(int robot, VerificationRequest r) {
  auto q = base(PromptType::Verification, robot);
  q.user["my_id"] = r.my_id;
  q.user["overall_task"] = r.overall_task;
  q.user["key_action_history"] = history_to_json(r.key_action_history);
  q.images = std::move(r.images);
  return q;
}

ReasonerRequest make_request(int robot, BlockedDoorRequest r) {
  auto q = base(PromptType::BlockedDoor, robot);
  q.camera = r.camera;
  q.user["my_id"] = r.my_id;
  q.user["swarm_situations"] = swarm_json(r.swarm);
  if (!r.image.empty()) q.images.push_back(std::move(r.image));
  return q;
}

constexpr size_t kMaxSummaryImages = 4;

ReasonerRequest make_request(int robot, TaskSummaryRequest r) {
  auto q = base(PromptType::TaskSummary, robot);
  q.user["my_id"] = r.my_id;
  q.user["overall_task"] = r.overall_task;
  q.user["key_action_history"] = history_to_json(r.key_action_history);
  if (r.images.size() > kMaxSummaryImages) r.images.resize(kMaxSummaryImages);
  q.images = std::move(r.images);
  return q;
}

ReasonerRequest make_request(int robot, const TerminationRequest& r) {
  auto q = base(PromptType::Termination, robot);
  q.user["my_id"] = r.my_id;
  q.user["overall_task"] = r.overall_task;
  q.user["key_action_history"] = history_to_json(r.key_action_history);
  q.user["my_current_observation"] = r.my_current_observation;
  return q;
}

// ---- replies to JSON (the contract's field names) ----------------------------
Json box_json(const BoundingBox& b) { return Json::array({b.x_min, b.y_min, b.x_max, b.y_max}); }

Json to_json(const RoomClassificationReply& r) {
  Json a = Json::array();
  for (const auto& x : r.results) a.push_back({{"id", x.id}, {"description", x.description}, {"areaType", x.area_type}});
  return Json{{"results", std::move(a)}};
}
Json to_json(const PlaceSelectionReply& r) {
  if (r.action == -1) return Json{{"action", -1}};
  return Json{{"action", r.action}, {"id", r.id}};
}
Json to_json(const LeaderReply& r) { return Json{{"task_assign", r.task_assign}}; }
Json to_json(const FollowerReply& r) {
  return Json{{"task_done", r.task_done}, {"task_assign_feedback", r.feedback}};
}
Json to_json(const ExplorationReply& r) { return Json{{"explore_area_id", r.explore_area_id}}; }
Json to_json(const GroundingReply& r) { return Json{{"action_type", r.action_type}, {"bounding_box", box_json(r.box)}}; }
Json to_json(const VerificationReply& r) {
  return Json{{"found", r.found}, {"in_which_photo", r.in_which_photo}, {"object", r.object}};
}
Json to_json(const BlockedDoorReply& r) {
  Json j{{"need_operate", r.need_operate}, {"bounding_box", box_json(r.box)}, {"message", r.message}};
  j["operation_robot_id"] = r.operation_robot_id ? Json(*r.operation_robot_id) : Json(nullptr);
  return j;
}
Json to_json(const TaskSummaryReply& r) { return Json{{"completed", r.completed}, {"statement", r.statement}}; }
Json to_json(const TerminationReply& r) { return Json{{"task_over", r.task_over}, {"task_over_reason", r.reason}}; }

}  // namespace dvlc::onboard
