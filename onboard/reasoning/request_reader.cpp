#include "onboard/reasoning/request_reader.hpp"

namespace dvlc::onboard {

namespace {
std::string str(const Json& j, const char* key) {
  if (!j.is_object()) return {};
  auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string{};
}
int integer(const Json& j, const char* key, int def = 0) {
  if (!j.is_object()) return def;
  auto it = j.find(key);
  return it != j.end() && it->is_number_integer() ? it->get<int>() : def;
}
double number(const Json& j, const char* key) {
  if (!j.is_object()) return 0;
  auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
}
const Json& field(const Json& j, const char* key) {
  static const Json kNull;
  if (!j.is_object()) return kNull;
  auto it = j.find(key);
  return it != j.end() ? *it : kNull;
}
std::vector<int> ints(const Json& a) {
  std::vector<int> out;
  if (a.is_array())
    for (const auto& x : a)
      if (x.is_number_integer()) out.push_back(x.get<int>());
  return out;
}
std::vector<std::string> strings(const Json& a) {
  std::vector<std::string> out;
  if (a.is_array())
    for (const auto& x : a)
      if (x.is_string()) out.push_back(x.get<std::string>());
  return out;
}
std::vector<RobotDescription> swarm(const Json& a) {
  std::vector<RobotDescription> out;
  if (a.is_array())
    for (const auto& x : a)
      if (auto d = robot_description_from_json(x)) out.push_back(*d);
  return out;
}
std::vector<std::pair<int, std::string>> id_text(const Json& a, const char* id_key, const char* text_key) {
  std::vector<std::pair<int, std::string>> out;
  if (a.is_array())
    for (const auto& x : a)
      if (x.is_object() && x.contains(id_key) && x[id_key].is_number_integer())
        out.emplace_back(x[id_key].get<int>(), str(x, text_key));
  return out;
}
hal::Image first_image(const ReasonerRequest& r) { return r.images.empty() ? hal::Image{} : r.images.front(); }
}  // namespace

RoomClassificationRequest read_room_classification(const ReasonerRequest& r) {
  RoomClassificationRequest q;
  const Json& areas = field(r.user, "areas");
  if (!areas.is_array()) return q;
  for (const auto& a : areas) {
    AreaObservation o;
    if (a.is_object() && a.contains("id")) {
      if (a["id"].is_string()) o.id = a["id"].get<std::string>();
      else if (a["id"].is_number_integer()) o.id = std::to_string(a["id"].get<long long>());
    }
    const Json& dim = field(a, "dimensions");
    o.width = number(dim, "width");
    o.height = number(dim, "height");
    o.objects = strings(field(a, "objects"));
    q.areas.push_back(std::move(o));
  }
  return q;
}

PlaceSelectionRequest read_place_selection(const ReasonerRequest& r) {
  PlaceSelectionRequest q;
  q.overall_task = str(r.user, "overall_task");
  q.explored_rooms = id_text(field(r.user, "explored_rooms"), "room_id", "room_description");
  q.detected_objects = id_text(field(r.user, "detected_objects"), "object_id", "object_description");
  return q;
}

AllocationRequest read_allocation(const ReasonerRequest& r) {
  AllocationRequest q;
  q.my_id = integer(r.user, "my_id", r.robot_id);
  q.overall_task = str(r.user, "overall_task");
  q.swarm = swarm(field(r.user, "swarm_situations"));
  q.task_assign_chat = strings(field(r.user, "task_assign_chat"));
  return q;
}

ExplorationRequest read_exploration(const ReasonerRequest& r) {
  ExplorationRequest q;
  q.candidate_ids = ints(field(r.user, "candidate_ids"));
  q.teammate_ids = ints(field(r.user, "teammate_ids"));
  q.overall_task = str(r.user, "overall_task");
  q.pending_subtasks = strings(field(r.user, "pending_subtasks"));
  q.room_descriptions = id_text(field(r.user, "room_descriptions"), "room_id", "description");
  const Json& cr = field(r.user, "candidate_rooms");
  if (cr.is_array())
    for (const auto& x : cr)
      if (x.is_object() && x.contains("id") && x["id"].is_number_integer())
        q.candidate_rooms.emplace_back(x["id"].get<int>(), integer(x, "room_id", -1));
  q.minimap = first_image(r);
  return q;
}

GroundingRequest read_grounding(const ReasonerRequest& r) {
  GroundingRequest q;
  q.object_need = strings(field(r.user, "object_need"));
  q.camera = r.camera < 0 ? 0 : r.camera;
  q.image = first_image(r);
  return q;
}

VerificationRequest read_verification(const ReasonerRequest& r) {
  VerificationRequest q;
  q.my_id = integer(r.user, "my_id", r.robot_id);
  q.overall_task = str(r.user, "overall_task");
  q.key_action_history = history_from_json(field(r.user, "key_action_history"));
  q.images = r.images;
  return q;
}

BlockedDoorRequest read_blocked_door(const ReasonerRequest& r) {
  BlockedDoorRequest q;
  q.my_id = integer(r.user, "my_id", r.robot_id);
  q.swarm = swarm(field(r.user, "swarm_situations"));
  q.camera = r.camera < 0 ? 0 : r.camera;
  q.image = first_image(r);
  return q;
}

TaskSummaryRequest read_task_summary(const ReasonerRequest& r) {
  TaskSummaryRequest q;
  q.my_id = integer(r.user, "my_id", r.robot_id);
  q.overall_task = str(r.user, "overall_task");
  q.key_action_history = history_from_json(field(r.user, "key_action_history"));
  q.images = r.images;
  return q;
}

TerminationRequest read_termination(const ReasonerRequest& r) {
  TerminationRequest q;
  q.my_id = integer(r.user, "my_id", r.robot_id);
  q.overall_task = str(r.user, "overall_task");
  q.key_action_history = history_from_json(field(r.user, "key_action_history"));
  q.my_current_observation = str(r.user, "my_current_observation");
  return q;
}

std::set<int> swarm_ids(const ReasonerRequest& r) {
  std::set<int> out;
  for (const auto& d : swarm(field(r.user, "swarm_situations"))) out.insert(d.id);
  return out;
}

}  // namespace dvlc::onboard
