// Built-in answers from camera images: single-view grounding, multi-view
// verification and the blocked-door check, by the reserved-colour analysis.
#include <algorithm>

#include "onboard/perception/image_analysis.hpp"
#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/mission_evidence.hpp"
#include "onboard/reasoning/task_language.hpp"

namespace dvlc::onboard {

namespace {

bool touches_border(const BoundingBox& b, const hal::Image& img) {
  return b.x_min <= 0 || b.y_min <= 0 || b.x_max >= img.width || b.y_max >= img.height;
}

// A clear view: enough pixels, and twice as many when cut by the border.
bool clearly_visible(const ColourBlob& b, const hal::Image& img) {
  if (b.pixels < kVerifyMinPixels) return false;
  return !touches_border(b.box, img) || b.pixels >= 2 * kVerifyMinPixels;
}

bool wants_operation(const std::string& text) {
  const auto t = tokenize(text);
  static constexpr std::string_view kOps[] = {"pick",   "grab",    "bring", "fetch", "retrieve", "carry", "collect",
                                              "take",   "acquire", "grasp", "open",  "operate",  "push",  "pull",
                                              "press",  "lift",    "get",   "obtain"};
  for (const auto& w : t)
    if (std::find(std::begin(kOps), std::end(kOps), w) != std::end(kOps)) return true;
  return false;
}

BoundingBox centre_box(const hal::Image& img) {
  if (img.empty()) return {0, 0, 1, 1};
  return {img.width / 4, img.height / 4, std::max(img.width / 4 + 1, 3 * img.width / 4),
          std::max(img.height / 4 + 1, 3 * img.height / 4)};
}

}  // namespace

GroundingReply builtin_grounding(const GroundingRequest& r) {
  std::string need;
  for (const auto& s : r.object_need) need += (need.empty() ? "" : "; ") + s;
  GroundingReply out;
  out.action_type = wants_operation(need) ? 1 : 0;
  out.box = centre_box(r.image);
  if (r.image.empty()) return out;
  const auto mentions = find_mentions(need);
  const auto blobs = find_colour_blobs(r.image);  // largest first
  if (need.find("handle") != std::string::npos) {
    // A door handle: the handle on the closed panel, else the largest handle.
    out.action_type = 1;
    if (auto d = find_closed_door(r.image); d && d->handle) {
      out.box = *d->handle;
      return out;
    }
    for (const auto& b : blobs)
      if (b.name == "door handle") {
        out.box = b.box;
        return out;
      }
  }
  for (const auto& m : mentions) {
    if (m.kind == TargetKind::Door) {
      out.action_type = 1;  // a door is grounded to be opened
      if (auto d = find_closed_door(r.image)) {
        out.box = d->panel;
        return out;
      }
      for (const auto& b : blobs)
        if (b.name == "closed door") {
          out.box = b.box;
          return out;
        }
      continue;
    }
    const std::string cls = m.object_class.empty() ? "" : m.object_class;
    for (const auto& b : blobs)
      if (b.cls && b.cls->name == cls) {
        out.box = b.box;
        return out;
      }
  }
  return out;
}

VerificationReply builtin_verification(const VerificationRequest& r) {
  const TaskSpec spec = parse_instruction(r.overall_task);
  const MissionEvidence ev = read_evidence(r.key_action_history);
  std::vector<std::vector<ColourBlob>> blobs;
  for (const auto& img : r.images) blobs.push_back(img.empty() ? std::vector<ColourBlob>{} : find_colour_blobs(img));
  for (const auto& t : spec.targets) {
    if (t.object_class.empty() || t.kind == TargetKind::Door) continue;
    if (!t.plural && ev.object_found(t.object_class)) continue;  // a singular target is found once
    VerificationReply out;
    for (size_t i = 0; i < r.images.size(); ++i) {
      const bool seen = std::any_of(blobs[i].begin(), blobs[i].end(), [&](const ColourBlob& b) {
        return b.cls && b.cls->name == t.object_class && clearly_visible(b, r.images[i]);
      });
      if (seen) out.in_which_photo.push_back(static_cast<int>(i));
    }
    if (!out.in_which_photo.empty()) {
      out.found = true;
      out.object = class_label(t.object_class);
      return out;
    }
  }
  return {false, {}, ""};
}

BlockedDoorReply builtin_blocked_door(const BlockedDoorRequest& r) {
  BlockedDoorReply none{false, std::nullopt, {0, 0, 0, 0}, ""};
  if (r.image.empty()) return none;
  const auto door = find_closed_door(r.image);
  if (!door || door->panel.height() < kDoorMinHeightFraction * r.image.height) return none;
  std::optional<int> op;
  for (const auto& d : r.swarm)
    if (d.id == r.my_id && d.can("open_door")) op = d.id;
  if (!op)
    for (const auto& d : r.swarm)
      if (d.can("open_door")) {
        op = d.id;
        break;
      }
  if (!op) {
    none.message = "Closed door ahead, but no robot can open it.";
    return none;
  }
  BlockedDoorReply out;
  out.need_operate = true;
  out.operation_robot_id = op;
  out.box = door->panel;
  out.message = *op == r.my_id ? "Closed door blocks the way; I will open it."
                               : "Closed door blocks the way; robot " + std::to_string(*op) + " should open it.";
  return out;
}

}  // namespace dvlc::onboard
