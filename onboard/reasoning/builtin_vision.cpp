// Built-in answers from camera images: single-view grounding, multi-view
// verification and the blocked-door check, by the reserved-colour analysis.
#include <algorithm>

#include "hal/attribute_colours.hpp"
#include "onboard/perception/image_analysis.hpp"
#include "onboard/perception/object_attributes.hpp"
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

// Whether a class blob is the target as the task qualifies it: of its
// class, in its colour, resting on what it should rest on.
bool blob_matches(const ColourBlob& b, const hal::Image& img, const TaskTarget& t) {
  if (!b.cls || b.cls->name != t.object_class) return false;
  if (const auto* want = hal::find_attribute_colour(t.colour)) {
    const auto seen = colour_attribute(img, b.box);
    if (!seen || *seen != want->name) return false;
  }
  return t.support.empty() || rests_on(img, b.box, t.support);
}

// "red cup", "book on the table", "clock showing 3:40".
std::string describe_target(const TaskTarget& t, const std::optional<hal::ClockTime>& reading) {
  std::string s;
  if (const auto* c = hal::find_attribute_colour(t.colour)) s = std::string(c->name) + " ";
  s += class_label(t.object_class);
  if (!t.support.empty()) s += " on the " + class_label(t.support);
  if (reading) s += " showing " + hal::to_string(*reading);
  return s;
}

BoundingBox centre_box(const hal::Image& img) {
  if (img.empty()) return {0, 0, 1, 1};
  return {img.width / 4, img.height / 4, std::max(img.width / 4 + 1, 3 * img.width / 4),
          std::max(img.height / 4 + 1, 3 * img.height / 4)};
}

}  // namespace

GroundingReply builtin_grounding(const GroundingRequest& r) {
  // The first entry names what to ground; the others (the task) say what it is for.
  const std::string need = r.object_need.empty() ? "" : r.object_need.front();
  std::string context;
  for (const auto& s : r.object_need) context += (context.empty() ? "" : "; ") + s;
  GroundingReply out;
  out.action_type = wants_operation(need) ? 1 : 0;
  const TaskSpec wanted = parse_instruction(need);
  const TaskSpec task = parse_instruction(context);
  for (const auto& w : wanted.targets)
    for (const auto& t : task.targets)
      if (w.kind == TargetKind::Object && t.kind == TargetKind::Object && t.object_class == w.object_class && t.operate())
        out.action_type = 1;
  out.box = centre_box(r.image);
  if (r.image.empty()) return out;
  const auto mentions = find_mentions(need);
  const auto blobs = find_colour_blobs(r.image);  // largest first
  // A qualified object ("red cup", "book on the table"): only a blob that
  // matches every qualifier, else nothing of that class.
  for (const auto& w : wanted.targets) {
    if (w.kind != TargetKind::Object || (w.colour.empty() && w.support.empty())) continue;
    for (const auto& b : blobs)
      if (blob_matches(b, r.image, w)) {
        out.box = b.box;
        return out;
      }
    return out;
  }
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
    const bool found = ev.object_found(t.object_class);
    const bool reading_due = t.read_time && !ev.readings.count(t.object_class);
    if (!t.plural && found && !reading_due) continue;  // a singular target is found once
    VerificationReply out;
    std::optional<hal::ClockTime> reading;
    int read_in = -1;
    for (size_t i = 0; i < r.images.size(); ++i) {
      bool seen = false;
      for (const auto& b : blobs[i]) {
        if (!clearly_visible(b, r.images[i]) || !blob_matches(b, r.images[i], t)) continue;
        seen = true;
        if (reading_due && !reading && !touches_border(b.box, r.images[i]))
          if ((reading = read_clock(r.images[i], b.box))) read_in = static_cast<int>(i);
      }
      if (seen) out.in_which_photo.push_back(static_cast<int>(i));
    }
    // Seen before and still unread: only a reading is news.
    if (reading_due && found && !reading) continue;
    if (reading) {  // the photo it was read in first: that one is grounded
      std::erase(out.in_which_photo, read_in);
      out.in_which_photo.insert(out.in_which_photo.begin(), read_in);
    }
    if (!out.in_which_photo.empty()) {
      out.found = true;
      out.object = describe_target(t, reading);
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
