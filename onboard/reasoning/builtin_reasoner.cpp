#include "onboard/reasoning/builtin_reasoner.hpp"

#include "onboard/reasoning/request_reader.hpp"
#include "onboard/reasoning/scene_text.hpp"

namespace dvlc::onboard {

ReasonerReply BuiltinReasoner::answer(const ReasonerRequest& request) {
  // Text-only requests carry detections instead of images: picture them.
  ReasonerRequest imagined;
  const bool text_only = request.images.empty() && request.user.is_object() && request.user.contains("image_descriptions");
  if (text_only) {
    imagined = request;
    imagined.images = imagine_images(request.user["image_descriptions"]);
  }
  const ReasonerRequest& q = text_only ? imagined : request;
  ReasonerReply r;
  r.type = q.type;
  r.ok = true;
  switch (q.type) {
    case PromptType::RoomClassification: r.reply = to_json(builtin_room_classification(read_room_classification(q))); break;
    case PromptType::PlaceSelection: r.reply = to_json(builtin_place_selection(read_place_selection(q))); break;
    case PromptType::LeaderDecomposition: r.reply = to_json(builtin_leader(read_allocation(q))); break;
    case PromptType::FollowerReview: r.reply = to_json(builtin_follower(read_allocation(q))); break;
    case PromptType::ExplorationSelection: r.reply = to_json(builtin_exploration(read_exploration(q))); break;
    case PromptType::Grounding: r.reply = to_json(builtin_grounding(read_grounding(q))); break;
    case PromptType::Verification: r.reply = to_json(builtin_verification(read_verification(q))); break;
    case PromptType::BlockedDoor: r.reply = to_json(builtin_blocked_door(read_blocked_door(q))); break;
    case PromptType::TaskSummary: r.reply = to_json(builtin_task_summary(read_task_summary(q))); break;
    case PromptType::Termination: r.reply = to_json(builtin_termination(read_termination(q))); break;
  }
  r.completion_tokens = static_cast<int>(r.reply.dump(-1, ' ', false, Json::error_handler_t::replace).size() / 4);
  r.prompt_tokens = static_cast<int>(q.user.dump(-1, ' ', false, Json::error_handler_t::replace).size() / 4);
  return r;
}

}  // namespace dvlc::onboard
