#include "onboard/reasoning/json_schemas.hpp"

#include <set>

#include "onboard/reasoning/reply_validator.hpp"
#include "onboard/reasoning/request_reader.hpp"
#include "onboard/reasoning/task_language.hpp"

namespace dvlc::onboard {

namespace {

Json object_schema(Json properties) {
  Json required = Json::array();
  for (auto it = properties.begin(); it != properties.end(); ++it) required.push_back(it.key());
  return Json{{"type", "object"}, {"properties", std::move(properties)}, {"required", std::move(required)},
              {"additionalProperties", false}};
}
Json string_schema(size_t max_len) { return Json{{"type", "string"}, {"maxLength", max_len}}; }
Json boolean_schema() { return Json{{"type", "boolean"}}; }
Json integer_enum(const std::set<int>& ids) {
  Json j{{"type", "integer"}};
  if (!ids.empty()) j["enum"] = Json(std::vector<int>(ids.begin(), ids.end()));
  return j;
}
Json nullable(Json j) { return Json{{"anyOf", Json::array({std::move(j), Json{{"type", "null"}}})}}; }
Json box_schema() {
  return Json{{"type", "array"},
              {"items", {{"type", "integer"}, {"minimum", 0}}},
              {"minItems", 4},
              {"maxItems", 4}};
}

Json room_schema(const ReasonerRequest& q) {
  const auto req = read_room_classification(q);
  Json ids = Json::array();
  for (const auto& a : req.areas) ids.push_back(a.id);
  Json types = Json::array();
  for (auto t : room_types()) types.push_back(std::string(t));
  types.push_back("Unknown");
  Json id{{"type", "string"}};
  if (!ids.empty()) id["enum"] = ids;
  Json item = object_schema(Json{{"id", id},
                                 {"description", string_schema(kMaxStatementChars)},
                                 {"areaType", {{"type", "string"}, {"enum", types}}}});
  Json results{{"type", "array"}, {"items", std::move(item)}};
  if (!ids.empty()) results["minItems"] = results["maxItems"] = ids.size();
  return object_schema(Json{{"results", std::move(results)}});
}

Json place_schema(const ReasonerRequest& q) {
  const auto req = read_place_selection(q);
  std::set<int> ids;
  for (const auto& [id, d] : req.explored_rooms) ids.insert(id);
  for (const auto& [id, d] : req.detected_objects) ids.insert(id);
  return object_schema(Json{{"action", {{"type", "integer"}, {"enum", {-1, 1, 2}}}},
                            {"id", nullable(integer_enum(ids))}});
}

Json exploration_schema(const ReasonerRequest& q) {
  const auto req = read_exploration(q);
  return object_schema(
      Json{{"explore_area_id", integer_enum(std::set<int>(req.candidate_ids.begin(), req.candidate_ids.end()))}});
}

Json verification_schema(const ReasonerRequest& q) {
  const int n = static_cast<int>(q.images.size());
  std::set<int> photos;
  for (int i = 0; i < n; ++i) photos.insert(i);
  Json arr{{"type", "array"}, {"items", integer_enum(photos)}, {"maxItems", n}};
  return object_schema(
      Json{{"found", boolean_schema()}, {"in_which_photo", std::move(arr)}, {"object", string_schema(kMaxShortChars)}});
}

Json blocked_door_schema(const ReasonerRequest& q) {
  std::set<int> capable;
  for (const auto& d : read_blocked_door(q).swarm)
    if (d.can("open_door")) capable.insert(d.id);
  if (capable.empty()) capable = swarm_ids(q);
  return object_schema(Json{{"need_operate", boolean_schema()},
                            {"operation_robot_id", nullable(integer_enum(capable))},
                            {"bounding_box", box_schema()},
                            {"message", string_schema(kMaxShortChars)}});
}

}  // namespace

std::string response_schema_name(PromptType t) {
  std::string f(prompt_file_name(t));
  if (const auto dot = f.rfind('.'); dot != std::string::npos) f.resize(dot);
  if (t == PromptType::FollowerReview) f = "follower_review";
  return "dvlc_" + f;
}

Json response_schema(const ReasonerRequest& q) {
  switch (q.type) {
    case PromptType::RoomClassification: return room_schema(q);
    case PromptType::PlaceSelection: return place_schema(q);
    case PromptType::LeaderDecomposition: return object_schema(Json{{"task_assign", string_schema(kMaxStatementChars)}});
    case PromptType::FollowerReview:
      return object_schema(Json{{"task_done", boolean_schema()}, {"task_assign_feedback", string_schema(kMaxShortChars)}});
    case PromptType::ExplorationSelection: return exploration_schema(q);
    case PromptType::Grounding:
      return object_schema(Json{{"action_type", {{"type", "integer"}, {"enum", {0, 1}}}}, {"bounding_box", box_schema()}});
    case PromptType::Verification: return verification_schema(q);
    case PromptType::BlockedDoor: return blocked_door_schema(q);
    case PromptType::TaskSummary:
      return object_schema(Json{{"completed", boolean_schema()}, {"statement", string_schema(kMaxStatementChars)}});
    case PromptType::Termination:
      return object_schema(Json{{"task_over", boolean_schema()}, {"task_over_reason", string_schema(kMaxShortChars)}});
  }
  return Json{{"type", "object"}};
}

}  // namespace dvlc::onboard
