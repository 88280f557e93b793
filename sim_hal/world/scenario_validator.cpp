#include "sim_hal/world/scenario_validator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <map>

#include "hal/attribute_colours.hpp"
#include "hal/object_vocabulary.hpp"
#include "sim_hal/world/geometry.hpp"

namespace dvlc::sim {

namespace {

constexpr double kHalfWall = kWallThickness / 2;
constexpr double kTolerance = 0.005;  // forgiveness for hand-written coordinates
constexpr double kMapTolerance = 1e-3;

std::string pt(Vec2 p) { return fmt::format("[{}, {}]", p.x, p.y); }

class Validator {
 public:
  Validator(const Scenario& s, const FieldLines& lines)
      : s_(s), lines_(lines), segs_(wall_segments(s)), owners_(wall_segment_owners(s)) {}

  std::vector<ScenarioError> run() {
    check_names();
    check_walls();
    check_doors();
    check_rooms();
    check_objects();
    check_robots();
    check_mission();
    return std::move(errors_);
  }

 private:
  int line(const std::string& field, int fallback) const {
    auto it = lines_.find(field);
    return it != lines_.end() && it->second > 0 ? it->second : fallback;
  }
  void error(const std::string& field, int fallback_line, std::string msg) {
    errors_.push_back({s_.file, line(field, fallback_line), field, std::move(msg)});
  }
  std::string wall_name(size_t seg) const {
    const int w = owners_[seg];
    return fmt::format("walls[{}] (line {})", w, s_.walls[w].src.line);
  }
  bool inside_map(Vec2 p, double tol = kMapTolerance) const {
    return p.x >= -tol && p.y >= -tol && p.x <= s_.size.x + tol && p.y <= s_.size.y + tol;
  }

  template <class T, class Key, class Name>
  void unique(const std::vector<T>& v, const char* list, const char* what, Key key, Name name) {
    std::map<decltype(key(v[0])), int> first;
    for (size_t i = 0; i < v.size(); ++i) {
      const std::string field = fmt::format("{}[{}]", list, i);
      auto [it, fresh] = first.emplace(key(v[i]), v[i].src.line);
      if (!fresh)
        error(field, v[i].src.line,
              fmt::format("duplicate {} {} (first defined at line {}); every {} must be unique", what, name(v[i]),
                          it->second, what));
    }
  }

  void check_names() {
    unique(s_.doors, "doors", "door id", [](const Door& d) { return d.id; },
           [](const Door& d) { return "'" + d.id + "'"; });
    unique(s_.rooms, "rooms", "room name", [](const Room& r) { return r.name; },
           [](const Room& r) { return "'" + r.name + "'"; });
    unique(s_.objects, "objects", "object name", [](const Object& o) { return o.name; },
           [](const Object& o) { return "'" + o.name + "'"; });
    unique(s_.robots, "robots", "robot id", [](const RobotStart& r) { return r.id; },
           [](const RobotStart& r) { return std::to_string(r.id); });
    for (size_t i = 0; i < s_.doors.size(); ++i)
      if (s_.doors[i].id.empty()) error(fmt::format("doors[{}].id", i), s_.doors[i].src.line, "a door id cannot be empty");
    for (size_t i = 0; i < s_.rooms.size(); ++i)
      if (s_.rooms[i].name.empty()) error(fmt::format("rooms[{}].name", i), s_.rooms[i].src.line, "a room name cannot be empty");
    for (size_t i = 0; i < s_.objects.size(); ++i)
      if (s_.objects[i].name.empty())
        error(fmt::format("objects[{}].name", i), s_.objects[i].src.line, "an object name cannot be empty");
  }

  void check_walls() {
    if (s_.walls.empty()) error("walls", 0, "a scenario needs at least one wall (the outline of the map)");
    for (size_t i = 0; i < s_.walls.size(); ++i)
      for (size_t k = 0; k < s_.walls[i].points.size(); ++k) {
        const Vec2 p = s_.walls[i].points[k];
        if (!inside_map(p))
          error(fmt::format("walls[{}][{}]", i, k), s_.walls[i].src.line,
                fmt::format("point {} is outside the map size [{}, {}]; keep walls within 0..{} x 0..{} or enlarge size",
                            pt(p), s_.size.x, s_.size.y, s_.size.x, s_.size.y));
      }
  }

  void check_doors() {
    for (size_t i = 0; i < s_.doors.size(); ++i) {
      const Door& d = s_.doors[i];
      const std::string field = fmt::format("doors[{}].segment", i);
      const double len = distance(d.a, d.b);
      if (len < 0.3) {
        error(field, d.src.line, fmt::format("door '{}' is {:.2f} m wide; a doorway is at least 0.3 m (usually 0.9 to 1.2 m)", d.id, len));
        continue;
      }
      for (Vec2 end : {d.a, d.b}) {
        double best = std::numeric_limits<double>::infinity();
        for (const auto& sg : segs_) best = std::min(best, point_segment_distance(end, sg.a, sg.b));
        if (best > kDoorSnapTolerance)
          error(field, d.src.line,
                fmt::format("door '{}' end {} is {:.2f} m from the nearest wall; a door fills a gap in a wall, so both "
                            "ends must lie on wall ends (within {} m)",
                            d.id, pt(end), best, kDoorSnapTolerance));
      }
      // The doorway between its ends (less the wall ends' half thickness) must be free of wall.
      const Vec2 u{(d.b.x - d.a.x) / len, (d.b.y - d.a.y) / len};
      const double cut = std::min(0.1, len / 4);
      const Vec2 a{d.a.x + u.x * cut, d.a.y + u.y * cut}, b{d.b.x - u.x * cut, d.b.y - u.y * cut};
      for (size_t k = 0; k < segs_.size(); ++k) {
        const double dist = segment_segment_distance(a, b, segs_[k].a, segs_[k].b);
        if (dist < kHalfWall - kTolerance) {
          error(field, d.src.line,
                fmt::format("door '{}' is covered by {}; a door must sit in a gap of a wall: end the wall at the door's "
                            "ends and leave the doorway open",
                            d.id, wall_name(k)));
          break;
        }
      }
    }
  }

  void check_rooms() {
    for (size_t i = 0; i < s_.rooms.size(); ++i) {
      const Room& r = s_.rooms[i];
      const std::string field = fmt::format("rooms[{}].polygon", i);
      if (polygon_area(r.polygon) < 0.01)
        error(field, r.src.line, fmt::format("room '{}' has no area; list its corners in order", r.name));
      for (auto p : r.polygon)
        if (!inside_map(p, 0.1))
          error(field, r.src.line, fmt::format("room '{}' corner {} is outside the map size", r.name, pt(p)));
    }
  }

  void check_objects() {
    for (size_t i = 0; i < s_.objects.size(); ++i) {
      const Object& o = s_.objects[i];
      const std::string base = fmt::format("objects[{}]", i);
      if (!hal::find_object_class(o.cls)) {
        const std::string hint = suggest_object_class(o.cls);
        error(base + ".class", o.src.line,
              fmt::format("unknown object class '{}' for '{}'{}; use a class of the object vocabulary", o.cls, o.name,
                          hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      }
      if (o.size.x <= 0 || o.size.y <= 0)
        error(base + ".size", o.src.line, fmt::format("object '{}' needs a positive footprint [x, y] in metres", o.name));
      if (o.height <= 0)
        error(base + ".height", o.src.line, fmt::format("object '{}' needs a positive height in metres", o.name));
      if (!o.color.empty() && !hal::find_attribute_colour(o.color)) {
        std::string known;
        for (const auto& c : hal::kAttributeColours) known += (known.empty() ? "" : ", ") + std::string(c.name);
        error(base + ".color", o.src.line,
              fmt::format("object '{}' has colour '{}', which the camera cannot paint; use one of {}", o.name, o.color,
                          known));
      }
      if (!o.shows.empty()) {
        if (o.cls != "clock")
          error(base + ".shows", o.src.line,
                fmt::format("object '{}' is a {}; only a clock shows a time (shows: \"H:MM\")", o.name, o.cls));
        else if (!hal::parse_clock_time(o.shows))
          error(base + ".shows", o.src.line,
                fmt::format("clock '{}' shows '{}'; write a 12-hour time as \"H:MM\" (1..12, 00..59), e.g. \"3:40\"",
                            o.name, o.shows));
      }
      if (!inside_map(o.position)) {
        error(base + ".position", o.src.line,
              fmt::format("object '{}' at {} is outside the map size [{}, {}]", o.name, pt(o.position), s_.size.x, s_.size.y));
        continue;
      }
      const auto fp = object_footprint(o);
      for (size_t k = 0; k < segs_.size(); ++k) {
        const double dist = segment_polygon_distance(segs_[k].a, segs_[k].b, fp);
        if (dist < kHalfWall - kTolerance) {
          error(base + ".position", o.src.line,
                fmt::format("object '{}' footprint overlaps {}; walls are {} m thick, so keep the footprint at least "
                            "{} m from the wall's centre line (now {:.3f} m)",
                            o.name, wall_name(k), kWallThickness, kHalfWall, dist));
          break;
        }
      }
    }
  }

  void check_robots() {
    if (s_.robots.empty()) error("robots", 0, "a scenario needs at least one robot start");
    for (size_t i = 0; i < s_.robots.size(); ++i) {
      const RobotStart& r = s_.robots[i];
      const std::string field = fmt::format("robots[{}].start", i);
      const Vec2 p{r.x, r.y};
      if (!inside_map(p)) {
        error(field, r.src.line, fmt::format("robot {} starts at {}, outside the map size", r.id, pt(p)));
        continue;
      }
      const auto blocked = [&](const std::string& what, double gap, double need) {
        error(field, r.src.line,
              fmt::format("robot {} starts inside an obstacle: {:.2f} m from {}, it needs {:.2f} m (robot radius {} m); "
                          "move the start into free space",
                          r.id, gap, what, need, kRobotRadius));
      };
      bool bad = false;
      for (size_t k = 0; k < segs_.size() && !bad; ++k) {
        const double dist = point_segment_distance(p, segs_[k].a, segs_[k].b);
        if (dist < kRobotRadius + kHalfWall - kTolerance) blocked(wall_name(k) + "'s centre line", dist, kRobotRadius + kHalfWall), bad = true;
      }
      for (const auto& d : s_.doors) {
        if (bad || d.state != DoorState::Closed) continue;
        const double dist = point_segment_distance(p, d.a, d.b);
        if (dist < kRobotRadius + kDoorHalfThickness - kTolerance)
          blocked("closed door '" + d.id + "'", dist, kRobotRadius + kDoorHalfThickness), bad = true;
      }
      for (const auto& o : s_.objects) {
        if (bad) break;
        const auto fp = object_footprint(o);
        const double dist = point_polygon_distance(p, fp);
        if (dist < kRobotRadius - kTolerance) blocked("object '" + o.name + "'", dist, kRobotRadius), bad = true;
      }
      for (size_t j = 0; j < i && !bad; ++j) {
        const double dist = distance(p, {s_.robots[j].x, s_.robots[j].y});
        if (dist < 2 * kRobotRadius - 0.1)
          blocked(fmt::format("robot {}", s_.robots[j].id), dist, 2 * kRobotRadius - 0.1), bad = true;
      }
    }
  }

  void check_mission() {
    const Mission& m = s_.mission;
    if (m.instruction.empty() && (lines_.empty() || lines_.count("mission.instruction")))
      error("mission.instruction", 0, "the instruction is empty; write what the team should do");
    if (m.budget_s <= 0)
      error("mission.budget_s", 0, fmt::format("budget_s is {}; the time budget must be more than 0 seconds", m.budget_s));
    const auto targets = [&](const std::vector<std::string>& names, const char* key, const char* what, auto exists) {
      for (size_t i = 0; i < names.size(); ++i)
        if (!exists(names[i]))
          error(fmt::format("mission.success.{}[{}]", key, i), 0,
                fmt::format("success target '{}' names no {} of this scenario", names[i], what));
    };
    targets(m.success.objects, "objects", "object (objects[].name)", [&](const std::string& n) { return s_.find_object(n); });
    targets(m.success.rooms, "rooms", "room (rooms[].name)", [&](const std::string& n) { return s_.find_room(n); });
    targets(m.success.doors_opened, "doors_opened", "door (doors[].id)", [&](const std::string& n) { return s_.find_door(n); });
    targets(m.success.picked, "picked", "object (objects[].name)", [&](const std::string& n) { return s_.find_object(n); });
    targets(m.success.report_time, "report_time", "clock showing a time (objects[].name with shows:)",
            [&](const std::string& n) {
              const Object* o = s_.find_object(n);
              return o && !o->shows.empty();
            });
  }

  const Scenario& s_;
  const FieldLines& lines_;
  std::vector<Segment> segs_;
  std::vector<int> owners_;
  std::vector<ScenarioError> errors_;
};

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::string suggest_object_class(const std::string& name) {
  std::string lower;
  for (char c : name) lower += (c == ' ' || c == '-') ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::string best;
  size_t best_d = 3;
  for (const auto& c : hal::object_classes()) {
    const std::string cn(c.name);
    const size_t d = edit_distance(lower, cn);
    if (d < best_d || (lower.size() >= 3 && cn.find(lower) != std::string::npos && best.empty())) {
      best_d = std::min(d, best_d);
      best = cn;
    }
  }
  return best;
}

std::vector<ScenarioError> validate_scenario(const Scenario& s, const FieldLines& lines) {
  return Validator(s, lines).run();
}

}  // namespace dvlc::sim
