#include "onboard/reasoning/reply_validator.hpp"

#include <algorithm>

#include "onboard/reasoning/request_reader.hpp"
#include "onboard/reasoning/task_language.hpp"

// Policy (documented in reply_validator.hpp): every contract field must be
// present with its exact JSON type (integers are JSON integers, booleans JSON
// booleans: "true" as a string or 1.0 as a number is rejected); values must lie
// in the offered sets; strings are bounded in characters. Extra fields a model
// adds (a "reason", a "confidence") are tolerated and ignored: they carry no
// decision, and rejecting them would only cost a retry.

namespace dvlc::onboard {

namespace {

template <class T>
Parsed<T> fail(std::string e) {
  return Parsed<T>{std::nullopt, std::move(e)};
}
template <class T>
Parsed<T> good(T v) {
  return Parsed<T>{std::move(v), {}};
}

// Field readers: empty string when fine, else the error.
std::string need_object(const Json& j) { return j.is_object() ? "" : "reply is not a JSON object"; }

std::string get_int(const Json& j, const char* key, int& out) {
  auto it = j.find(key);
  if (it == j.end()) return std::string("missing field '") + key + "'";
  if (!it->is_number_integer()) return std::string("field '") + key + "' must be an integer";
  const auto v = it->get<long long>();
  if (v < -1000000 || v > 1000000) return std::string("field '") + key + "' out of range";
  out = static_cast<int>(v);
  return "";
}

std::string get_bool(const Json& j, const char* key, bool& out) {
  auto it = j.find(key);
  if (it == j.end()) return std::string("missing field '") + key + "'";
  if (!it->is_boolean()) return std::string("field '") + key + "' must be a JSON boolean";
  out = it->get<bool>();
  return "";
}

std::string get_string(const Json& j, const char* key, size_t max_chars, std::string& out) {
  auto it = j.find(key);
  if (it == j.end()) return std::string("missing field '") + key + "'";
  if (!it->is_string()) return std::string("field '") + key + "' must be a string";
  out = it->get<std::string>();
  if (out.size() > max_chars)
    return std::string("field '") + key + "' longer than " + std::to_string(max_chars) + " characters";
  return "";
}

std::string get_box(const Json& j, int w, int h, bool allow_zero, BoundingBox& out) {
  auto it = j.find("bounding_box");
  if (it == j.end()) return "missing field 'bounding_box'";
  if (!it->is_array() || it->size() != 4) return "field 'bounding_box' must be an array of 4 integers";
  int v[4];
  for (int i = 0; i < 4; ++i) {
    const Json& x = (*it)[i];
    if (!x.is_number_integer()) return "field 'bounding_box' must hold integers";
    const auto k = x.get<long long>();
    if (k < -100000 || k > 100000) return "field 'bounding_box' out of range";
    v[i] = static_cast<int>(k);
  }
  out = BoundingBox{v[0], v[1], v[2], v[3]};
  if (allow_zero && v[0] == 0 && v[1] == 0 && v[2] == 0 && v[3] == 0) return "";
  if (out.width() <= 0 || out.height() <= 0) return "bounding_box is empty (need x_min < x_max and y_min < y_max)";
  if (out.x_min < 0 || out.y_min < 0 || out.x_max > w || out.y_max > h)
    return "bounding_box outside the " + std::to_string(w) + "x" + std::to_string(h) + " image";
  return "";
}

}  // namespace

Parsed<Json> extract_json_object(const std::string& text) {
  Json j = Json::parse(text, nullptr, false);
  if (!j.is_discarded()) {
    if (j.is_object()) return good(std::move(j));
    return fail<Json>("reply is JSON but not an object");
  }
  // Scan for the first balanced {...} outside strings that parses as an object
  // (covers ```json fences and prose before or after the object).
  for (size_t start = text.find('{'); start != std::string::npos; start = text.find('{', start + 1)) {
    int depth = 0;
    bool in_str = false, esc = false;
    for (size_t i = start; i < text.size(); ++i) {
      const char c = text[i];
      if (in_str) {
        if (esc) esc = false;
        else if (c == '\\') esc = true;
        else if (c == '"') in_str = false;
        continue;
      }
      if (c == '"') in_str = true;
      else if (c == '{') ++depth;
      else if (c == '}' && --depth == 0) {
        Json k = Json::parse(text.substr(start, i - start + 1), nullptr, false);
        if (!k.is_discarded() && k.is_object()) return good(std::move(k));
        break;
      }
    }
  }
  return fail<Json>("no JSON object found in the reply text");
}

Parsed<RoomClassificationReply> parse_room_classification(const Json& j, const RoomClassificationRequest& req) {
  if (auto e = need_object(j); !e.empty()) return fail<RoomClassificationReply>(e);
  auto it = j.find("results");
  if (it == j.end() || !it->is_array()) return fail<RoomClassificationReply>("field 'results' must be an array");
  std::set<std::string> offered, seen;
  for (const auto& a : req.areas) offered.insert(a.id);
  RoomClassificationReply out;
  for (const auto& r : *it) {
    if (!r.is_object()) return fail<RoomClassificationReply>("each result must be an object");
    RoomResult x;
    std::string e;
    if (e = get_string(r, "id", kMaxShortChars, x.id); !e.empty()) return fail<RoomClassificationReply>(e);
    if (!offered.count(x.id)) return fail<RoomClassificationReply>("result id '" + x.id + "' is not an offered area id");
    if (!seen.insert(x.id).second) return fail<RoomClassificationReply>("result id '" + x.id + "' appears twice");
    if (e = get_string(r, "description", kMaxStatementChars, x.description); !e.empty())
      return fail<RoomClassificationReply>(e);
    if (x.description.empty()) return fail<RoomClassificationReply>("field 'description' is empty");
    if (e = get_string(r, "areaType", kMaxShortChars, x.area_type); !e.empty()) return fail<RoomClassificationReply>(e);
    if (x.area_type != "Unknown" && !is_room_type(x.area_type))
      return fail<RoomClassificationReply>("areaType '" + x.area_type + "' is not a predefined type or Unknown");
    out.results.push_back(std::move(x));
  }
  if (seen.size() != offered.size()) return fail<RoomClassificationReply>("results do not cover every offered area");
  return good(std::move(out));
}

Parsed<PlaceSelectionReply> parse_place_selection(const Json& j, const PlaceSelectionRequest& req) {
  if (auto e = need_object(j); !e.empty()) return fail<PlaceSelectionReply>(e);
  PlaceSelectionReply out;
  if (auto e = get_int(j, "action", out.action); !e.empty()) return fail<PlaceSelectionReply>(e);
  if (out.action == -1) {
    if (j.contains("id") && !j["id"].is_null()) return fail<PlaceSelectionReply>("action -1 must carry no 'id'");
    out.id = -1;
    return good(out);
  }
  if (out.action != 1 && out.action != 2) return fail<PlaceSelectionReply>("field 'action' must be 1, 2 or -1");
  if (auto e = get_int(j, "id", out.id); !e.empty()) return fail<PlaceSelectionReply>(e);
  const auto& set = out.action == 1 ? req.explored_rooms : req.detected_objects;
  const bool ok = std::any_of(set.begin(), set.end(), [&](const auto& p) { return p.first == out.id; });
  if (!ok)
    return fail<PlaceSelectionReply>("id " + std::to_string(out.id) + " is not an offered " +
                                     (out.action == 1 ? "room_id" : "object_id"));
  return good(out);
}

Parsed<LeaderReply> parse_leader(const Json& j) {
  if (auto e = need_object(j); !e.empty()) return fail<LeaderReply>(e);
  LeaderReply out;
  if (auto e = get_string(j, "task_assign", kMaxStatementChars, out.task_assign); !e.empty()) return fail<LeaderReply>(e);
  if (out.task_assign.find_first_not_of(" \t\n") == std::string::npos)
    return fail<LeaderReply>("field 'task_assign' is empty");
  return good(std::move(out));
}

Parsed<FollowerReply> parse_follower(const Json& j) {
  if (auto e = need_object(j); !e.empty()) return fail<FollowerReply>(e);
  FollowerReply out;
  if (auto e = get_bool(j, "task_done", out.task_done); !e.empty()) return fail<FollowerReply>(e);
  if (auto e = get_string(j, "task_assign_feedback", kMaxShortChars, out.feedback); !e.empty())
    return fail<FollowerReply>(e);
  if (!out.task_done && out.feedback.find_first_not_of(" \t\n") == std::string::npos)
    return fail<FollowerReply>("a rejection (task_done false) needs a non-empty task_assign_feedback");
  return good(std::move(out));
}

Parsed<ExplorationReply> parse_exploration(const Json& j, const ExplorationRequest& req) {
  if (auto e = need_object(j); !e.empty()) return fail<ExplorationReply>(e);
  ExplorationReply out;
  if (auto e = get_int(j, "explore_area_id", out.explore_area_id); !e.empty()) return fail<ExplorationReply>(e);
  if (std::find(req.candidate_ids.begin(), req.candidate_ids.end(), out.explore_area_id) == req.candidate_ids.end())
    return fail<ExplorationReply>("explore_area_id " + std::to_string(out.explore_area_id) + " is not in candidate_ids");
  return good(out);
}

Parsed<GroundingReply> parse_grounding(const Json& j, int image_width, int image_height) {
  if (auto e = need_object(j); !e.empty()) return fail<GroundingReply>(e);
  GroundingReply out;
  if (auto e = get_int(j, "action_type", out.action_type); !e.empty()) return fail<GroundingReply>(e);
  if (out.action_type != 0 && out.action_type != 1) return fail<GroundingReply>("field 'action_type' must be 0 or 1");
  if (auto e = get_box(j, image_width, image_height, false, out.box); !e.empty()) return fail<GroundingReply>(e);
  return good(out);
}

Parsed<VerificationReply> parse_verification(const Json& j, int photo_count) {
  if (auto e = need_object(j); !e.empty()) return fail<VerificationReply>(e);
  VerificationReply out;
  if (auto e = get_bool(j, "found", out.found); !e.empty()) return fail<VerificationReply>(e);
  auto it = j.find("in_which_photo");
  if (it == j.end()) return fail<VerificationReply>("missing field 'in_which_photo'");
  if (!it->is_array()) return fail<VerificationReply>("field 'in_which_photo' must be an array of integers");
  for (const auto& x : *it) {
    if (!x.is_number_integer()) return fail<VerificationReply>("field 'in_which_photo' must hold integers");
    const auto k = x.get<long long>();
    if (k < 0 || k >= photo_count)
      return fail<VerificationReply>("photo index " + std::to_string(k) + " outside 0.." + std::to_string(photo_count - 1));
    if (std::find(out.in_which_photo.begin(), out.in_which_photo.end(), k) != out.in_which_photo.end())
      return fail<VerificationReply>("photo index " + std::to_string(k) + " repeated");
    out.in_which_photo.push_back(static_cast<int>(k));
  }
  if (auto e = get_string(j, "object", kMaxShortChars, out.object); !e.empty()) return fail<VerificationReply>(e);
  if (out.found && out.in_which_photo.empty()) return fail<VerificationReply>("found is true but in_which_photo is empty");
  if (out.found && out.object.find_first_not_of(" \t\n") == std::string::npos)
    return fail<VerificationReply>("found is true but object is empty");
  if (!out.found && !out.in_which_photo.empty()) return fail<VerificationReply>("found is false but in_which_photo is not empty");
  return good(std::move(out));
}

Parsed<BlockedDoorReply> parse_blocked_door(const Json& j, const std::set<int>& team_ids, int image_width,
                                            int image_height) {
  if (auto e = need_object(j); !e.empty()) return fail<BlockedDoorReply>(e);
  BlockedDoorReply out;
  if (auto e = get_bool(j, "need_operate", out.need_operate); !e.empty()) return fail<BlockedDoorReply>(e);
  auto it = j.find("operation_robot_id");
  if (it == j.end()) return fail<BlockedDoorReply>("missing field 'operation_robot_id'");
  if (out.need_operate) {
    if (!it->is_number_integer()) return fail<BlockedDoorReply>("operation_robot_id must be an integer robot id");
    const auto id = it->get<long long>();
    if (id < -1000000 || id > 1000000 || !team_ids.count(static_cast<int>(id)))
      return fail<BlockedDoorReply>("operation_robot_id " + std::to_string(id) + " is not a robot of the team");
    out.operation_robot_id = static_cast<int>(id);
  } else if (!it->is_null()) {
    return fail<BlockedDoorReply>("operation_robot_id must be null when need_operate is false");
  }
  if (auto e = get_box(j, image_width, image_height, !out.need_operate, out.box); !e.empty())
    return fail<BlockedDoorReply>(e);
  if (!out.need_operate && (out.box.x_min || out.box.y_min || out.box.x_max || out.box.y_max))
    return fail<BlockedDoorReply>("bounding_box must be [0,0,0,0] when need_operate is false");
  if (auto e = get_string(j, "message", kMaxShortChars, out.message); !e.empty()) return fail<BlockedDoorReply>(e);
  return good(std::move(out));
}

Parsed<TaskSummaryReply> parse_task_summary(const Json& j) {
  if (auto e = need_object(j); !e.empty()) return fail<TaskSummaryReply>(e);
  TaskSummaryReply out;
  if (auto e = get_bool(j, "completed", out.completed); !e.empty()) return fail<TaskSummaryReply>(e);
  if (auto e = get_string(j, "statement", kMaxStatementChars, out.statement); !e.empty()) return fail<TaskSummaryReply>(e);
  return good(std::move(out));
}

Parsed<TerminationReply> parse_termination(const Json& j) {
  if (auto e = need_object(j); !e.empty()) return fail<TerminationReply>(e);
  TerminationReply out;
  if (auto e = get_bool(j, "task_over", out.task_over); !e.empty()) return fail<TerminationReply>(e);
  if (auto e = get_string(j, "task_over_reason", kMaxShortChars, out.reason); !e.empty()) return fail<TerminationReply>(e);
  return good(std::move(out));
}

std::string validate_reply(const ReasonerRequest& req, const Json& reply, const std::set<int>& team_ids) {
  const int w = req.images.empty() ? 0 : req.images.front().width;
  const int h = req.images.empty() ? 0 : req.images.front().height;
  switch (req.type) {
    case PromptType::RoomClassification: return parse_room_classification(reply, read_room_classification(req)).error;
    case PromptType::PlaceSelection: return parse_place_selection(reply, read_place_selection(req)).error;
    case PromptType::LeaderDecomposition: return parse_leader(reply).error;
    case PromptType::FollowerReview: return parse_follower(reply).error;
    case PromptType::ExplorationSelection: return parse_exploration(reply, read_exploration(req)).error;
    case PromptType::Grounding: return parse_grounding(reply, w, h).error;
    case PromptType::Verification: return parse_verification(reply, static_cast<int>(req.images.size())).error;
    case PromptType::BlockedDoor: {
      const std::set<int> ids = team_ids.empty() ? swarm_ids(req) : team_ids;
      return parse_blocked_door(reply, ids, w, h).error;
    }
    case PromptType::TaskSummary: return parse_task_summary(reply).error;
    case PromptType::Termination: return parse_termination(reply).error;
  }
  return "unknown prompt type";
}

}  // namespace dvlc::onboard
