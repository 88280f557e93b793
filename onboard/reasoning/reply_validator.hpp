#pragma once
// Strict parsing and validation of model replies, one pure function per
// contract. A reply is accepted only when every field has the right type and
// lies in the offered set; otherwise the error says which field and why.
//
// Policy: contract fields must be present with their exact JSON type
// (integers are JSON integers, so 3.0 and "3" are rejected; booleans are JSON
// booleans, so "true" is rejected). Extra fields are tolerated and ignored.
// Ids: explore_area_id in candidate_ids; place-selection id in the offered
// room_ids (action 1) or object_ids (action 2), no id for action -1; room
// results cover every offered area id exactly once with areaType one of
// room_types() or "Unknown". Photos are numbered 0..n-1 in request order;
// in_which_photo is non-empty and duplicate-free when found, empty when not.
// Boxes are [x_min, y_min, x_max, y_max] in pixels, 0 <= min < max <= size;
// the blocked-door "no" answer must be null / [0,0,0,0]. Strings are bounded
// in characters: descriptions, task_assign and statement by
// kMaxStatementChars, all others by kMaxShortChars (the contracts' word
// limits are kept by the built-in reasoner, not enforced here).
#include <set>
#include <string>
#include <variant>

#include "onboard/reasoning/contracts.hpp"

namespace dvlc::onboard {

template <class T>
struct Parsed {
  std::optional<T> value;
  std::string error;  // empty when value is set
  bool ok() const { return value.has_value(); }
};

constexpr size_t kMaxStatementChars = 600;
constexpr size_t kMaxShortChars = 200;

// Extracts the JSON object of a reply text: strict JSON, or the first {...}
// block of a text that wraps it in prose or a ``` fence.
Parsed<Json> extract_json_object(const std::string& text);

Parsed<RoomClassificationReply> parse_room_classification(const Json& j, const RoomClassificationRequest& req);
Parsed<PlaceSelectionReply> parse_place_selection(const Json& j, const PlaceSelectionRequest& req);
Parsed<LeaderReply> parse_leader(const Json& j);
Parsed<FollowerReply> parse_follower(const Json& j);
Parsed<ExplorationReply> parse_exploration(const Json& j, const ExplorationRequest& req);
Parsed<GroundingReply> parse_grounding(const Json& j, int image_width, int image_height);
Parsed<VerificationReply> parse_verification(const Json& j, int photo_count);
Parsed<BlockedDoorReply> parse_blocked_door(const Json& j, const std::set<int>& team_ids, int image_width,
                                            int image_height);
Parsed<TaskSummaryReply> parse_task_summary(const Json& j);
Parsed<TerminationReply> parse_termination(const Json& j);

// Validates a reply for the given request, whatever its type: used by the
// fallback wrapper and the fuzz target. Empty string when valid.
std::string validate_reply(const ReasonerRequest& req, const Json& reply, const std::set<int>& team_ids);

}  // namespace dvlc::onboard
