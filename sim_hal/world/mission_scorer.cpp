#include "sim_hal/world/mission_scorer.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "hal/attribute_colours.hpp"
#include "hal/object_vocabulary.hpp"
#include "sim_hal/world/world.hpp"

namespace dvlc::sim {

namespace {
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}
bool contains(const std::string& hay, const std::string& needle) {
  return !needle.empty() && lower(hay).find(lower(needle)) != std::string::npos;
}
double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }
}  // namespace

bool label_matches_object(const std::string& label, const Object& o) {
  if (contains(label, o.cls) || contains(label, o.name)) return true;
  if (const auto* c = hal::find_object_class(o.cls)) return contains(label, std::string(c->label));
  return false;
}

bool label_matches_room(const std::string& label, const Room& r) {
  return contains(label, r.type) || contains(r.type, label) || contains(label, r.name);
}

std::optional<std::string> time_in_text(const std::string& text) {
  auto digit = [&](size_t i) { return i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); };
  for (size_t i = 1; i < text.size(); ++i) {
    if (text[i] != ':' || !digit(i + 1) || !digit(i + 2) || digit(i + 3) || !digit(i - 1)) continue;
    const size_t a = (i >= 2 && digit(i - 2)) ? i - 2 : i - 1;
    if (a > 0 && digit(a - 1)) continue;
    const std::string cand = text.substr(a, i + 3 - a);
    if (hal::parse_clock_time(cand)) return cand;
  }
  return std::nullopt;
}

MissionScore score_mission(const Scenario& sc, const MissionEvidence& ev) {
  MissionScore s;
  const auto& want = sc.mission.success;
  bool near_miss_grounding = false;
  double last = 0;
  for (const auto& name : want.objects) {
    const Object* o = sc.find_object(name);
    std::optional<ScoredTarget> best;
    for (const auto& r : ev.reports) {
      if (r.is_room || !o || !label_matches_object(r.label, *o)) continue;
      if (dist(r.position, o->position) <= kFoundTolerance) {
        if (!best || r.time_s < best->time_s) best = ScoredTarget{name, r.robot, r.position, r.time_s};
      } else if (dist(r.position, o->position) <= 3.0) {
        near_miss_grounding = true;
      }
    }
    if (best) {
      s.found.push_back(*best);
      last = std::max(last, best->time_s);
    } else {
      s.missing.push_back(name);
    }
  }
  for (const auto& name : want.rooms) {
    const Room* room = sc.find_room(name);
    std::optional<ScoredTarget> best;
    for (const auto& r : ev.reports) {
      if (!r.is_room || !room || !point_in_polygon(r.position, room->polygon) || !label_matches_room(r.label, *room))
        continue;
      if (!best || r.time_s < best->time_s) best = ScoredTarget{name, r.robot, r.position, r.time_s};
    }
    if (best) {
      s.rooms.push_back(*best);
      last = std::max(last, best->time_s);
    } else {
      s.missing.push_back(name);
    }
  }
  bool pick_missing = false, wrong_pick = false, wrong_time = false;
  for (const auto& name : want.picked) {
    auto it = std::find_if(ev.picks.begin(), ev.picks.end(), [&](const PickReport& p) { return p.object == name; });
    if (it != ev.picks.end()) {
      s.picked.push_back({name, it->robot, {}, it->time_s});
      last = std::max(last, it->time_s);
    } else {
      s.missing.push_back(name);
      pick_missing = true;
    }
    // Another item of the same class picked instead is a wrong pick.
    const Object* o = sc.find_object(name);
    for (const auto& p : ev.picks) {
      const Object* q = sc.find_object(p.object);
      if (o && q && q->cls == o->cls && std::find(want.picked.begin(), want.picked.end(), p.object) == want.picked.end())
        wrong_pick = true;
    }
  }
  for (const auto& name : want.report_time) {
    const Object* o = sc.find_object(name);
    const auto shown = o ? hal::parse_clock_time(o->shows) : std::nullopt;
    std::optional<ScoredTarget> best;
    for (const auto& r : ev.reports) {
      if (r.is_room || !o || !shown || !label_matches_object(r.label, *o)) continue;
      if (dist(r.position, o->position) > kFoundTolerance) continue;
      const auto said = time_in_text(r.label);
      if (!said) continue;
      if (hal::dial_difference(*hal::parse_clock_time(*said), *shown) > kTimeTolerance) {
        wrong_time = true;
        continue;
      }
      if (!best || r.time_s < best->time_s) best = ScoredTarget{name, r.robot, r.position, r.time_s};
    }
    if (best) {
      s.times_reported.push_back(*best);
      last = std::max(last, best->time_s);
    } else {
      s.missing.push_back(name + " (time)");
    }
  }
  bool door_missing = false;
  for (const auto& id : want.doors_opened) {
    auto it = std::find_if(ev.doors.begin(), ev.doors.end(), [&](const DoorReport& d) { return d.door == id; });
    if (it != ev.doors.end()) {
      s.doors_opened.push_back({id, it->robot, {}, it->time_s});
      last = std::max(last, it->time_s);
    } else {
      s.missing.push_back(id);
      door_missing = true;
    }
  }
  // Doors opened beyond the required ones are reported too.
  for (const auto& d : ev.doors)
    if (std::find(want.doors_opened.begin(), want.doors_opened.end(), d.door) == want.doors_opened.end())
      s.doors_opened.push_back({d.door, d.robot, {}, d.time_s});
  const bool terminated = ev.termination_s && *ev.termination_s <= sc.mission.budget_s;
  s.success = s.missing.empty() && terminated && !wrong_pick;
  if (s.success) {
    s.completion_time_s = std::max(last, *ev.termination_s);
    return s;
  }
  if (wrong_pick || wrong_time) s.failure_stage = "bad_grounding";
  else if (pick_missing && !ev.picks.empty()) s.failure_stage = "bad_grounding";
  else if (door_missing && ev.door_help_attempted) s.failure_stage = "execution_timeout";
  else if (near_miss_grounding) s.failure_stage = "bad_grounding";
  else if (ev.team_out_of_targets) s.failure_stage = "no_valid_target";
  else s.failure_stage = "missed_target";
  return s;
}

}  // namespace dvlc::sim
