#include "onboard/reasoning/mission_evidence.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace dvlc::onboard {

namespace {

bool has(const std::vector<std::string>& t, std::string_view w) { return std::find(t.begin(), t.end(), w) != t.end(); }
bool has_seq(const std::vector<std::string>& t, std::string_view a, std::string_view b) {
  for (size_t i = 0; i + 1 < t.size(); ++i)
    if (t[i] == a && t[i + 1] == b) return true;
  return false;
}

std::string lower(std::string_view s) {
  std::string o(s);
  for (auto& c : o) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return o;
}

std::optional<hal::Vec2> position_of(std::string_view s) {
  const auto open = s.find('(');
  if (open == std::string_view::npos) return std::nullopt;
  const std::string rest(s.substr(open + 1));
  char* end = nullptr;
  const double x = std::strtod(rest.c_str(), &end);
  if (end == rest.c_str()) return std::nullopt;
  while (*end == ' ' || *end == ',') ++end;
  char* end2 = nullptr;
  const double y = std::strtod(end, &end2);
  if (end2 == end) return std::nullopt;
  return hal::Vec2{x, y};
}

// The first "H:MM" in a statement.
std::optional<std::string> time_read(std::string_view s) {
  auto digit = [&](size_t i) { return i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); };
  for (size_t i = 1; i < s.size(); ++i) {
    if (s[i] != ':' || !digit(i - 1) || !digit(i + 1) || !digit(i + 2) || digit(i + 3)) continue;
    const size_t a = (i >= 2 && digit(i - 2)) ? i - 2 : i - 1;
    if (a > 0 && digit(a - 1)) continue;
    return std::string(s.substr(a, i + 3 - a));
  }
  return std::nullopt;
}

std::string operation_in(const std::vector<std::string>& t) {
  if (has_seq(t, "open", "door") || has(t, "opened") || has(t, "open") || has(t, "opening")) return "open_door";
  if (has_seq(t, "pick", "up") || has(t, "picked") || has(t, "grab") || has(t, "grabbed") || has(t, "fetch") ||
      has(t, "retrieve") || has(t, "retrieved") || has(t, "collected") || has(t, "carry"))
    return "pick_up";
  if (has(t, "place") || has(t, "placed")) return "place";
  return "";
}

}  // namespace

StatementFacts parse_statement(std::string_view statement) {
  StatementFacts f;
  const auto t = tokenize(statement);
  f.mentions = find_mentions(statement);
  f.position = position_of(statement);
  static constexpr std::string_view kRequest[] = {"requested", "request", "requesting", "asked", "asks",
                                                  "asking",    "needs",   "need",       "assistance", "help"};
  static constexpr std::string_view kFound[] = {"found",     "located",  "detected", "discovered", "spotted",
                                                "identified", "saw",     "seen",     "sighted",    "confirmed",
                                                "entered",   "reached",  "labelled", "labeled",    "classified",
                                                "verified",  "visible"};
  const bool negated = has(t, "not") || has(t, "no") || has(t, "never") || has(t, "without") || has(t, "nothing") ||
                       has(t, "lacks") || has(t, "lacking") || has(t, "t") /* can't, didn't */;
  const bool infeasible_word =
      has(t, "unable") || has(t, "impossible") || has(t, "infeasible") || has(t, "skipped") || has(t, "cannot") ||
      has_seq(t, "can", "t") || has_seq(t, "no", "robot");
  if (infeasible_word) {
    f.kind = StatementKind::Infeasible;
    f.operation = operation_in(t);
    if (f.operation.empty()) f.kind = StatementKind::None;
    return f;
  }
  if (std::any_of(std::begin(kRequest), std::end(kRequest), [&](auto w) { return has(t, w); })) {
    f.kind = StatementKind::Requested;
    f.operation = operation_in(t);
    return f;
  }
  if (negated) return f;
  if (has(t, "opened") || has(t, "unlocked")) {
    f.kind = StatementKind::Opened;
    f.operation = "open_door";
    return f;
  }
  if (has_seq(t, "picked", "up") || has(t, "grabbed") || has(t, "retrieved") || has(t, "collected") ||
      has(t, "fetched") || has(t, "delivered") || has(t, "placed")) {
    f.kind = StatementKind::Operated;
    f.operation = has(t, "placed") ? "place" : "pick_up";
    return f;
  }
  if (std::any_of(std::begin(kFound), std::end(kFound), [&](auto w) { return has(t, w); })) f.kind = StatementKind::Found;
  return f;
}

MissionEvidence read_evidence(const std::vector<HistoryEntry>& history) {
  MissionEvidence ev;
  for (const auto& h : history) {
    const auto f = parse_statement(h.statement);
    // "found room Toilet": a word that names both an object and a place
    // ("toilet") names the place when the statement says it is a room.
    const auto words = tokenize(h.statement);
    const bool says_room = has(words, "room");
    switch (f.kind) {
      case StatementKind::Found:
        if (const auto time = time_read(h.statement))
          for (const auto& m : f.mentions)
            if (m.kind == TargetKind::Object) ev.readings[m.object_class] = *time;
        for (const auto& m : f.mentions) {
          if (m.kind == TargetKind::Room) ev.rooms_found.insert(m.room_type);
          else if (says_room && !m.room_type.empty()) ev.rooms_found.insert(m.room_type);
          else if (m.kind == TargetKind::Object) ev.objects_found[m.object_class]++;
        }
        break;
      case StatementKind::Opened:
        ++ev.doors_opened;
        break;
      case StatementKind::Operated:
        for (const auto& m : f.mentions)
          if (m.kind == TargetKind::Object) {
            ev.operated.insert({f.operation, m.object_class});
            ev.objects_found[m.object_class]++;
          }
        break;
      case StatementKind::Infeasible:
        ev.infeasible.insert(f.operation);
        break;
      case StatementKind::Requested:
      case StatementKind::None:
        break;
    }
  }
  return ev;
}

bool target_satisfied(const TaskTarget& t, const MissionEvidence& ev) {
  switch (t.kind) {
    case TargetKind::Door:
      return ev.doors_opened > 0 || ev.infeasible.count("open_door") > 0;
    case TargetKind::Room:
      // A place is found when a robot has entered it and labelled it: the
      // object that stands for it (a toilet for a restroom) is not enough.
      return any_room_type_satisfies(t.room_type, ev.rooms_found);
    case TargetKind::Object: {
      const bool found = ev.object_found(t.object_class);
      if (!found) return false;
      // "the 2 victims": that many reported (each robot's history holds one
      // statement per distinct object, teammates' included).
      if (t.count > 1 && ev.objects_found.at(t.object_class) < t.count) return false;
      // An object that stands for a place ("find a toilet": the restroom)
      // is found with its place: a robot has entered and labelled it.
      if (!t.room_type.empty() && !any_room_type_satisfies(t.room_type, ev.rooms_found)) return false;
      if (t.read_time && !ev.readings.count(t.object_class)) return false;
      if (!t.operate()) return true;
      return ev.operated.count({t.operation, t.object_class}) > 0 || ev.infeasible.count(t.operation) > 0;
    }
  }
  return false;
}

bool exploration_complete(std::string_view observation) {
  const std::string o = lower(observation);
  static constexpr std::string_view kPhrases[] = {"no candidates left",   "no candidates remain",   "explored everything",
                                                  "exploration complete", "exploration is complete", "fully explored",
                                                  "nothing left to explore", "all areas explored"};
  return std::any_of(std::begin(kPhrases), std::end(kPhrases), [&](auto p) { return o.find(p) != std::string::npos; });
}

}  // namespace dvlc::onboard
