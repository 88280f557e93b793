// Built-in answers from language alone: room classification, place
// selection, leader decomposition and follower review.
#include <algorithm>
#include <set>

#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/mission_evidence.hpp"
#include "onboard/reasoning/room_rules.hpp"
#include "onboard/reasoning/task_language.hpp"

namespace dvlc::onboard {

namespace {

constexpr size_t kMaxAssignWords = 25;

size_t word_count(const std::string& s) { return tokenize(s).size(); }

bool has_token(const std::string& text, std::initializer_list<std::string_view> words) {
  const auto t = tokenize(text);
  for (auto w : words)
    if (std::find(t.begin(), t.end(), w) != t.end()) return true;
  return false;
}

// A key that names a target independently of wording.
std::string target_key(TargetKind k, const std::string& cls, const std::string& room) {
  switch (k) {
    case TargetKind::Object: return cls;
    case TargetKind::Room: return room;
    case TargetKind::Door: return "door";
  }
  return cls;
}

// Whether a proposal target covers an instruction target.
bool covers(const TaskTarget& p, const TaskTarget& t) {
  if (p.kind == t.kind && p.kind == TargetKind::Room) return room_type_satisfies(t.room_type, p.room_type);
  if (p.kind == t.kind) return target_key(p.kind, p.object_class, p.room_type) == target_key(t.kind, t.object_class, t.room_type);
  // A toilet (object) and a restroom (room) stand for each other.
  if (p.kind == TargetKind::Object && t.kind == TargetKind::Room) return !t.object_class.empty() && p.object_class == t.object_class;
  if (p.kind == TargetKind::Room && t.kind == TargetKind::Object) return !t.room_type.empty() && p.room_type == t.room_type;
  return false;
}

std::string op_words(const std::string& op) {
  if (op == "pick_up") return "pick up";
  if (op == "open_door") return "open doors";
  if (op == "place") return "place";
  return op;
}

std::set<std::string> team_functions(const std::vector<RobotDescription>& swarm) {
  std::set<std::string> f;
  for (const auto& d : swarm) f.insert(d.function.begin(), d.function.end());
  return f;
}

bool is_feedback(const std::string& entry) {
  return has_token(entry, {"missing", "omitted", "omit", "forgot", "add", "include", "cannot", "unable", "remove",
                           "drop", "reject", "rejected", "lacks"}) ||
         entry.find("no robot") != std::string::npos || entry.find("No robot") != std::string::npos;
}

// Issue keys already raised in the chat: "missing:<target>", "cannot:<op>".
std::set<std::string> raised_issues(const std::vector<std::string>& chat) {
  std::set<std::string> keys;
  for (const auto& e : chat) {
    if (!is_feedback(e)) continue;
    const auto f = parse_statement(e);
    if (f.kind == StatementKind::Infeasible || has_token(e, {"cannot", "unable", "remove", "drop"})) {
      auto spec = parse_instruction(e);
      for (const auto& op : spec.operations()) keys.insert("cannot:" + op);
      if (has_token(e, {"pick", "picking", "grab"})) keys.insert("cannot:pick_up");
      if (has_token(e, {"open", "opening"})) keys.insert("cannot:open_door");
      if (has_token(e, {"place", "placing"})) keys.insert("cannot:place");
    }
    if (has_token(e, {"missing", "omitted", "omit", "forgot", "add", "include", "lacks"}))
      for (const auto& m : find_mentions(e)) keys.insert("missing:" + target_key(m.kind, m.object_class, m.room_type));
  }
  return keys;
}

std::string subtask(const TaskTarget& t, const std::set<std::string>& functions) {
  const bool can_op = t.operate() && functions.count(t.operation);
  if (t.kind == TargetKind::Door) return can_op ? "open the door" : "find the door";
  std::string noun = t.word;
  if (!t.colour.empty() && t.kind == TargetKind::Object) noun = t.colour + " " + noun;
  std::string s = t.plural ? "find all " + plural_noun(noun) : "find the " + noun;
  if (can_op && t.operation == "pick_up") s += t.plural ? " and pick them up" : " and pick it up";
  return s;
}

}  // namespace

RoomClassificationReply builtin_room_classification(const RoomClassificationRequest& r) {
  RoomClassificationReply out;
  for (const auto& a : r.areas) out.results.push_back(classify_area(a));
  return out;
}

PlaceSelectionReply builtin_place_selection(const PlaceSelectionRequest& r) {
  const TaskSpec spec = parse_instruction(r.overall_task);
  for (const auto& [id, desc] : r.explored_rooms) {
    const auto mentions = find_mentions(desc);
    std::set<std::string> types;
    std::vector<std::string> classes;
    for (const auto& m : mentions) {
      if (m.kind == TargetKind::Room) types.insert(m.room_type);
      if (m.kind == TargetKind::Object) classes.push_back(m.object_class);
    }
    // What the objects suggest counts only where the room's type is not
    // stated: a room classified as a dining room is not taken for the
    // garage for the car seen through its door (gen home_16: the drones
    // sent back out of the garage, to the room before it, again and again).
    if (types.empty())
      if (const auto t = classify_objects(classes); t != "Unknown") types.insert(t);
    for (const auto& t : spec.targets) {
      const bool room_match = any_room_type_satisfies(t.room_type, types);
      if (room_match && (t.kind == TargetKind::Room || t.kind == TargetKind::Object)) return {1, id};
    }
  }
  for (const auto& [id, desc] : r.detected_objects) {
    const auto cls = object_class_of(desc);
    if (!cls) continue;
    for (const auto& t : spec.targets)
      if (!t.object_class.empty() && t.object_class == *cls) return {2, id};
  }
  return {-1, -1};
}

LeaderReply builtin_leader(const AllocationRequest& r) {
  TaskSpec spec = parse_instruction(r.overall_task);
  const auto functions = team_functions(r.swarm);
  // Feedback: add what was reported missing, drop what was reported impossible.
  for (const auto& e : r.task_assign_chat) {
    if (!is_feedback(e)) continue;
    if (has_token(e, {"missing", "omitted", "omit", "forgot", "add", "include", "lacks"})) {
      for (auto& extra : parse_instruction(e).targets) {
        const bool known = std::any_of(spec.targets.begin(), spec.targets.end(), [&](const auto& t) { return covers(t, extra); });
        if (!known) spec.targets.push_back(extra);
      }
    }
  }
  std::vector<std::string> parts;
  for (const auto& t : spec.targets) parts.push_back(subtask(t, functions));
  const bool has_door = std::any_of(spec.targets.begin(), spec.targets.end(), [](const auto& t) { return t.kind == TargetKind::Door; });
  if (!has_door && functions.count("open_door")) parts.push_back("open blocked doors");
  if (spec.targets.empty()) parts.insert(parts.begin(), "search every room and report what you see");
  std::string text;
  for (const auto& p : parts) {
    const std::string next = text.empty() ? p : text + ", " + p;
    if (!text.empty() && word_count(next) > kMaxAssignWords) break;
    text = next;
  }
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  return {text};
}

FollowerReply builtin_follower(const AllocationRequest& r) {
  const std::string* proposal = nullptr;
  for (const auto& e : r.task_assign_chat)
    if (!is_feedback(e)) proposal = &e;
  if (!proposal) return {true, ""};
  const TaskSpec want = parse_instruction(r.overall_task);
  const TaskSpec got = parse_instruction(*proposal);
  const auto functions = team_functions(r.swarm);
  const auto raised = raised_issues(r.task_assign_chat);

  struct Issue {
    std::string key, text;
  };
  std::vector<Issue> issues;
  for (const auto& t : got.targets)
    if (t.operate() && !functions.count(t.operation))
      issues.push_back({"cannot:" + t.operation,
                        "No robot can " + op_words(t.operation) + "; remove that operation on the " + t.word + "."});
  for (const auto& t : want.targets) {
    const bool covered = std::any_of(got.targets.begin(), got.targets.end(), [&](const auto& p) { return covers(p, t); });
    if (!covered) issues.push_back({"missing:" + target_key(t.kind, t.object_class, t.room_type), "Missing target: " + t.word + "."});
  }
  for (const auto& i : issues) {
    if (raised.count(i.key)) continue;
    const bool same_text = std::find(r.task_assign_chat.begin(), r.task_assign_chat.end(), i.text) != r.task_assign_chat.end();
    if (!same_text) return {false, i.text};
  }
  return {true, ""};
}

}  // namespace dvlc::onboard
