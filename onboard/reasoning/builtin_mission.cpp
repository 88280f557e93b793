// Built-in answers about the mission as a whole: the task-state summary and
// the termination judgement, from the instruction and the team's history.
#include <algorithm>
#include <cstdlib>
#include <set>

#include "onboard/perception/image_analysis.hpp"
#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/mission_evidence.hpp"
#include "onboard/reasoning/task_language.hpp"

namespace dvlc::onboard {

// A scene summary names what is near (what the room holds), not the far
// objects glimpsed through a doorway: a blob must be this big.
constexpr int kSummaryMinPixels = 250;

namespace {

constexpr size_t kSummaryWords = 60;
constexpr int kDoorColourTolerance = 10;
constexpr int kUnderLintelTenths = 6;  // of the object's columns
constexpr int kFootMarginPx = 3;
constexpr size_t kReasonWords = 9;

size_t words(const std::string& s) {
  size_t n = 0;
  bool in = false;
  for (char c : s) {
    const bool space = c == ' ' || c == '\n' || c == '\t';
    if (!space && !in) ++n;
    in = !space;
  }
  return n;
}

// Appends `piece` when the total stays within `limit` words.
bool append(std::string& text, const std::string& piece, size_t limit) {
  const std::string next = text.empty() ? piece : text + " " + piece;
  if (words(next) > limit) return false;
  text = next;
  return true;
}

std::vector<std::string> unmet(const TaskSpec& spec, const MissionEvidence& ev) {
  std::vector<std::string> out;
  for (const auto& t : spec.targets)
    if (!target_satisfied(t, ev)) out.push_back(t.plural ? plural_noun(t.word) : t.word);
  return out;
}

bool relevant(const StatementFacts& f) {
  return f.kind != StatementKind::None || !f.mentions.empty();
}

bool open_door_pixel(const hal::Image& img, int u, int v) {
  const uint8_t* p = img.at(u, v);
  auto near = [](int a, int b) { return std::abs(a - b) <= kDoorColourTolerance; };
  return near(p[0], hal::kOpenDoorColour.r) && near(p[1], hal::kOpenDoorColour.g) && near(p[2], hal::kOpenDoorColour.b);
}

// What a person reads off the picture as seen through an open doorway, in
// the next room: under the door's lintel (the door's colour above it in most
// of its columns), not in front of a jamb or the leaf (none of it below the
// object there), and standing farther off than the doorway (its foot higher
// in the picture than the frame's, which stands on the floor; a frame whose
// foot is below the picture is nearer than any foot that shows). A washer
// in the laundry room and a fridge seen through its door were one kitchen
// (gen home_19).
bool beyond_open_door(const hal::Image& img, const BoundingBox& b, const std::vector<ColourBlob>& doors) {
  const int cols = b.x_max - b.x_min;
  if (cols <= 0) return false;
  int under = 0;
  for (int u = b.x_min; u < b.x_max; ++u) {
    bool above = false, below = false;
    for (int v = 0; v < b.y_min && !above; ++v) above = open_door_pixel(img, u, v);
    for (int v = b.y_max; v < img.height && !below; ++v) below = open_door_pixel(img, u, v);
    under += above && !below;
  }
  if (under * 10 < cols * kUnderLintelTenths) return false;
  for (const auto& d : doors) {
    if (d.box.x_min > b.x_min || d.box.x_max < b.x_max) continue;  // the doorway holds the object's columns
    const bool foot_shows = d.box.y_max < img.height;
    if (b.y_max + kFootMarginPx <= (foot_shows ? d.box.y_max : img.height)) return true;
  }
  return false;
}

}  // namespace

TaskSummaryReply builtin_task_summary(const TaskSummaryRequest& r) {
  const TaskSpec spec = parse_instruction(r.overall_task);
  const MissionEvidence ev = read_evidence(r.key_action_history);
  const auto missing = unmet(spec, ev);
  TaskSummaryReply out;
  out.completed = !spec.empty() && missing.empty();
  std::string text;
  if (out.completed) {
    append(text, "All task targets are found.", kSummaryWords);
  } else {
    std::string m = "Still to do:";
    for (size_t i = 0; i < missing.size(); ++i) m += (i ? ", " : " ") + missing[i];
    append(text, spec.empty() ? "No concrete target in the task." : m + ".", kSummaryWords);
  }
  // Task-relevant history, newest first, as much as fits.
  std::vector<std::string> history;
  for (auto it = r.key_action_history.rbegin(); it != r.key_action_history.rend(); ++it)
    if (relevant(parse_statement(it->statement)))
      history.push_back("Robot " + std::to_string(it->action_robot_id) + ": " + it->statement + ".");
  for (const auto& h : history)
    if (!append(text, h, kSummaryWords)) break;
  // What each photo shows.
  for (size_t i = 0; i < r.images.size() && i < 4; ++i) {
    if (r.images[i].empty()) continue;
    std::vector<std::string> labels;
    const auto blobs = find_colour_blobs(r.images[i]);
    std::vector<ColourBlob> open_doors;
    for (const auto& b : blobs)
      if (b.name == "open door") open_doors.push_back(b);
    for (const auto& b : blobs) {
      if (b.pixels < kSummaryMinPixels) continue;
      const std::string l = b.cls ? class_label(b.cls->name) : b.name;
      if (l == "door handle" || std::find(labels.begin(), labels.end(), l) != labels.end()) continue;
      if (b.cls && !open_doors.empty() && beyond_open_door(r.images[i], b.box, open_doors)) continue;
      labels.push_back(l);
    }
    std::string p = "Photo " + std::to_string(i) + ":";
    if (labels.empty()) p += " nothing notable";
    for (size_t k = 0; k < labels.size() && k < 4; ++k) p += (k ? ", " : " ") + labels[k];
    if (!append(text, p + ".", kSummaryWords)) break;
  }
  out.statement = text;
  return out;
}

TerminationReply builtin_termination(const TerminationRequest& r) {
  const TaskSpec spec = parse_instruction(r.overall_task);
  const MissionEvidence ev = read_evidence(r.key_action_history);
  const bool explored = exploration_complete(r.my_current_observation);
  if (spec.empty()) return {explored, explored ? "No concrete target; exploration complete" : "No concrete target; still exploring"};
  const auto missing = unmet(spec, ev);
  if (!missing.empty()) {
    std::string reason = "Not yet found:";
    for (const auto& m : missing)
      if (!append(reason, m, kReasonWords)) break;
    return {false, reason};
  }
  const bool plural = std::any_of(spec.targets.begin(), spec.targets.end(), [](const auto& t) { return t.plural; });
  if (plural && !explored) return {false, "Some found; more may remain unexplored"};
  return {true, plural ? "Targets found and exploration complete" : "All targets found"};
}

}  // namespace dvlc::onboard
