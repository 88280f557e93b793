#include "sim_hal/world/scenario_loader.hpp"

#include <fmt/format.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "hal/object_vocabulary.hpp"
#include "sim_hal/world/scenario_validator.hpp"

namespace dvlc::sim {

namespace {

namespace fs = std::filesystem;

int line_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}

const char* kind_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "a single value";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    default: return "undefined";
  }
}

struct Key {
  const char* name;
  bool required;
};

// Turns the YAML tree into a Scenario, collecting errors as it goes.
class Parser {
 public:
  Parser(std::string file, LoadResult& out) : file_(std::move(file)), out_(out) {}

  void parse(const YAML::Node& root);

 private:
  void error(int line, const std::string& field, const std::string& msg) {
    out_.errors.push_back({file_, line, field, msg});
  }
  void note(const std::string& field, const YAML::Node& n) { out_.lines[field] = line_of(n); }

  // Checks the keys of a map against the allowed set; false when `n` is not a map.
  bool check_map(const YAML::Node& n, const std::string& path, std::initializer_list<Key> keys);
  std::optional<double> number(const YAML::Node& n, const std::string& path);
  std::optional<int> integer(const YAML::Node& n, const std::string& path);
  std::optional<std::string> text(const YAML::Node& n, const std::string& path);
  std::optional<Vec2> point(const YAML::Node& n, const std::string& path);
  std::optional<std::vector<Vec2>> points(const YAML::Node& n, const std::string& path, size_t min_count,
                                          const char* what);
  // A list field; an absent or null optional list is empty. nullopt on a shape error.
  std::optional<YAML::Node> list(const YAML::Node& parent, const char* key, const std::string& path);

  void parse_door(const YAML::Node& n, const std::string& path);
  void parse_room(const YAML::Node& n, const std::string& path);
  void parse_object(const YAML::Node& n, const std::string& path);
  void parse_robot(const YAML::Node& n, const std::string& path);
  void parse_mission(const YAML::Node& n, const std::string& path);
  void parse_names(const YAML::Node& parent, const char* key, const std::string& path,
                   std::vector<std::string>& out);

  std::string file_;
  LoadResult& out_;
};

bool Parser::check_map(const YAML::Node& n, const std::string& path, std::initializer_list<Key> keys) {
  const std::string where = path.empty() ? "document" : path;
  if (!n.IsMap()) {
    error(line_of(n), where, fmt::format("expected a map of fields, found {}", kind_name(n)));
    return false;
  }
  std::string allowed;
  for (const auto& k : keys) allowed += (allowed.empty() ? "" : ", ") + std::string(k.name);
  std::set<std::string> seen;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    const std::string field = path.empty() ? key : path + "." + key;
    bool known = false;
    for (const auto& k : keys) known = known || key == k.name;
    if (!known)
      error(line_of(it->first), field, fmt::format("unknown key '{}'; allowed here: {}", key, allowed));
    else if (!seen.insert(key).second)
      error(line_of(it->first), field, fmt::format("key '{}' is given twice; keep one", key));
  }
  for (const auto& k : keys)
    if (k.required && !n[k.name])
      error(line_of(n), path.empty() ? k.name : path + "." + k.name,
            fmt::format("missing required field '{}'", k.name));
  return true;
}

std::optional<double> Parser::number(const YAML::Node& n, const std::string& path) {
  double v = 0;
  if (n.IsScalar() && YAML::convert<double>::decode(n, v) && std::isfinite(v)) return v;
  error(line_of(n), path,
        n.IsScalar() ? fmt::format("expected a number, found '{}'", n.Scalar())
                     : fmt::format("expected a number, found {}", kind_name(n)));
  return std::nullopt;
}

std::optional<int> Parser::integer(const YAML::Node& n, const std::string& path) {
  int v = 0;
  if (n.IsScalar() && YAML::convert<int>::decode(n, v)) return v;
  error(line_of(n), path,
        n.IsScalar() ? fmt::format("expected a whole number, found '{}'", n.Scalar())
                     : fmt::format("expected a whole number, found {}", kind_name(n)));
  return std::nullopt;
}

std::optional<std::string> Parser::text(const YAML::Node& n, const std::string& path) {
  if (n.IsScalar()) return n.Scalar();
  error(line_of(n), path, fmt::format("expected text, found {}", kind_name(n)));
  return std::nullopt;
}

std::optional<Vec2> Parser::point(const YAML::Node& n, const std::string& path) {
  if (!n.IsSequence() || n.size() != 2) {
    error(line_of(n), path,
          fmt::format("expected a point [x, y], found {}{}", kind_name(n),
                      n.IsSequence() ? fmt::format(" of {} values", n.size()) : ""));
    return std::nullopt;
  }
  auto x = number(n[0], path + "[0]");
  auto y = number(n[1], path + "[1]");
  if (!x || !y) return std::nullopt;
  return Vec2{*x, *y};
}

std::optional<std::vector<Vec2>> Parser::points(const YAML::Node& n, const std::string& path, size_t min_count,
                                                const char* what) {
  if (!n.IsSequence()) {
    error(line_of(n), path, fmt::format("expected {} (a list of [x, y] points), found {}", what, kind_name(n)));
    return std::nullopt;
  }
  std::vector<Vec2> pts;
  bool ok = true;
  for (size_t i = 0; i < n.size(); ++i) {
    auto p = point(n[i], fmt::format("{}[{}]", path, i));
    ok = ok && p.has_value();
    if (p) pts.push_back(*p);
  }
  if (!ok) return std::nullopt;
  if (pts.size() < min_count) {
    error(line_of(n), path, fmt::format("{} needs at least {} points, found {}", what, min_count, pts.size()));
    return std::nullopt;
  }
  return pts;
}

std::optional<YAML::Node> Parser::list(const YAML::Node& parent, const char* key, const std::string& path) {
  const YAML::Node n = parent[key];
  if (!n || n.IsNull()) return YAML::Node(YAML::NodeType::Sequence);
  if (!n.IsSequence()) {
    error(line_of(n), path, fmt::format("expected a list, found {}", kind_name(n)));
    return std::nullopt;
  }
  note(path, n);
  return n;
}

void Parser::parse(const YAML::Node& root) {
  if (!check_map(root, "",
                 {{"name", true},
                  {"size", true},
                  {"walls", true},
                  {"doors", false},
                  {"rooms", false},
                  {"objects", false},
                  {"robots", true},
                  {"mission", true}}))
    return;
  Scenario& s = out_.scenario;
  if (root["name"]) {
    if (auto v = text(root["name"], "name")) s.name = *v;
    note("name", root["name"]);
  }
  if (root["size"]) {
    note("size", root["size"]);
    if (auto v = point(root["size"], "size")) {
      s.size = *v;
      if (v->x <= 0 || v->y <= 0)
        error(line_of(root["size"]), "size", "both extents must be positive metres, e.g. [24.0, 16.0]");
    }
  }
  if (root["walls"]) {
    if (auto walls = list(root, "walls", "walls"))
      for (size_t i = 0; i < walls->size(); ++i) {
        const std::string p = fmt::format("walls[{}]", i);
        const YAML::Node w = (*walls)[i];
        note(p, w);
        if (auto pts = points(w, p, 2, "a wall")) s.walls.push_back({*pts, {line_of(w)}});
      }
  }
  if (auto doors = list(root, "doors", "doors"))
    for (size_t i = 0; i < doors->size(); ++i) parse_door((*doors)[i], fmt::format("doors[{}]", i));
  if (auto rooms = list(root, "rooms", "rooms"))
    for (size_t i = 0; i < rooms->size(); ++i) parse_room((*rooms)[i], fmt::format("rooms[{}]", i));
  if (auto objects = list(root, "objects", "objects"))
    for (size_t i = 0; i < objects->size(); ++i) parse_object((*objects)[i], fmt::format("objects[{}]", i));
  if (root["robots"]) {
    if (auto robots = list(root, "robots", "robots"))
      for (size_t i = 0; i < robots->size(); ++i) parse_robot((*robots)[i], fmt::format("robots[{}]", i));
  }
  if (root["mission"]) parse_mission(root["mission"], "mission");
}

void Parser::parse_door(const YAML::Node& n, const std::string& path) {
  note(path, n);
  if (!check_map(n, path, {{"id", true}, {"segment", true}, {"state", false}})) return;
  Door d;
  d.src.line = line_of(n);
  bool ok = true;
  if (n["id"]) {
    auto v = text(n["id"], path + ".id");
    ok = ok && v;
    if (v) d.id = *v;
  }
  if (n["segment"]) {
    note(path + ".segment", n["segment"]);
    auto seg = points(n["segment"], path + ".segment", 2, "a door segment");
    if (seg && seg->size() != 2) {
      error(line_of(n["segment"]), path + ".segment", "a door segment is exactly two points [[x1, y1], [x2, y2]]");
      seg.reset();
    }
    ok = ok && seg;
    if (seg) d.a = (*seg)[0], d.b = (*seg)[1];
  }
  if (n["state"]) {
    note(path + ".state", n["state"]);
    auto v = text(n["state"], path + ".state");
    if (v && *v == "open") d.state = DoorState::Open;
    else if (v && *v == "closed") d.state = DoorState::Closed;
    else if (v) error(line_of(n["state"]), path + ".state", fmt::format("state must be closed or open, not '{}'", *v));
  }
  if (ok && n["id"] && n["segment"]) out_.scenario.doors.push_back(d);
}

void Parser::parse_room(const YAML::Node& n, const std::string& path) {
  note(path, n);
  if (!check_map(n, path, {{"name", true}, {"type", true}, {"polygon", true}})) return;
  Room r;
  r.src.line = line_of(n);
  bool ok = n["name"] && n["type"] && n["polygon"];
  if (n["name"]) {
    auto v = text(n["name"], path + ".name");
    ok = ok && v;
    if (v) r.name = *v;
  }
  if (n["type"]) {
    auto v = text(n["type"], path + ".type");
    ok = ok && v;
    if (v) r.type = *v;
  }
  if (n["polygon"]) {
    note(path + ".polygon", n["polygon"]);
    auto v = points(n["polygon"], path + ".polygon", 3, "a room polygon");
    ok = ok && v;
    if (v) r.polygon = *v;
  }
  if (ok) out_.scenario.rooms.push_back(r);
}

void Parser::parse_object(const YAML::Node& n, const std::string& path) {
  note(path, n);
  if (!check_map(n, path,
                 {{"name", true},
                  {"class", true},
                  {"position", true},
                  {"size", false},
                  {"height", false},
                  {"yaw", false},
                  {"color", false},
                  {"shows", false}}))
    return;
  Object o;
  o.src.line = line_of(n);
  bool ok = n["name"] && n["class"] && n["position"];
  if (n["name"]) {
    auto v = text(n["name"], path + ".name");
    ok = ok && v;
    if (v) o.name = *v;
  }
  if (n["class"]) {
    note(path + ".class", n["class"]);
    auto v = text(n["class"], path + ".class");
    ok = ok && v;
    if (v) o.cls = *v;
  }
  if (const auto* cls = hal::find_object_class(o.cls)) o.height = cls->default_height;
  if (n["position"]) {
    note(path + ".position", n["position"]);
    auto v = point(n["position"], path + ".position");
    ok = ok && v;
    if (v) o.position = *v;
  }
  if (n["size"]) {
    note(path + ".size", n["size"]);
    auto v = point(n["size"], path + ".size");
    ok = ok && v;
    if (v) o.size = *v;
  }
  if (n["height"]) {
    note(path + ".height", n["height"]);
    auto v = number(n["height"], path + ".height");
    ok = ok && v;
    if (v) o.height = *v;
  }
  if (n["yaw"]) {
    note(path + ".yaw", n["yaw"]);
    auto v = number(n["yaw"], path + ".yaw");
    ok = ok && v;
    if (v) o.yaw = *v;
  }
  if (n["color"]) {
    note(path + ".color", n["color"]);
    auto v = text(n["color"], path + ".color");
    if (v) o.color = *v;
  }
  if (n["shows"]) {
    note(path + ".shows", n["shows"]);
    auto v = text(n["shows"], path + ".shows");
    if (v) o.shows = *v;
  }
  if (ok) out_.scenario.objects.push_back(o);
}

void Parser::parse_robot(const YAML::Node& n, const std::string& path) {
  note(path, n);
  if (!check_map(n, path, {{"id", true}, {"start", true}})) return;
  RobotStart r;
  r.src.line = line_of(n);
  bool ok = n["id"] && n["start"];
  if (n["id"]) {
    note(path + ".id", n["id"]);
    auto v = integer(n["id"], path + ".id");
    ok = ok && v;
    if (v) r.id = *v;
    if (v && *v < 0) error(line_of(n["id"]), path + ".id", "a robot id is a team index, 0 or more");
  }
  if (const YAML::Node st = n["start"]) {
    note(path + ".start", st);
    if (!st.IsSequence() || (st.size() != 3 && st.size() != 2)) {
      error(line_of(st), path + ".start", "expected [x, y, yaw] (metres, metres, radians)");
      ok = false;
    } else {
      auto x = number(st[0], path + ".start[0]");
      auto y = number(st[1], path + ".start[1]");
      auto yaw = st.size() == 3 ? number(st[2], path + ".start[2]") : std::optional<double>(0.0);
      ok = ok && x && y && yaw;
      if (x && y && yaw) r.x = *x, r.y = *y, r.yaw = *yaw;
    }
  }
  if (ok) out_.scenario.robots.push_back(r);
}

void Parser::parse_names(const YAML::Node& parent, const char* key, const std::string& path,
                         std::vector<std::string>& out) {
  auto l = list(parent, key, path);
  if (!l) return;
  for (size_t i = 0; i < l->size(); ++i) {
    const std::string p = fmt::format("{}[{}]", path, i);
    note(p, (*l)[i]);
    if (auto v = text((*l)[i], p)) out.push_back(*v);
  }
}

void Parser::parse_mission(const YAML::Node& n, const std::string& path) {
  note(path, n);
  if (!check_map(n, path, {{"instruction", true}, {"success", true}, {"budget_s", false}})) return;
  Mission& m = out_.scenario.mission;
  if (n["instruction"]) {
    note(path + ".instruction", n["instruction"]);
    if (auto v = text(n["instruction"], path + ".instruction")) m.instruction = *v;
  }
  if (n["budget_s"]) {
    note(path + ".budget_s", n["budget_s"]);
    if (auto v = number(n["budget_s"], path + ".budget_s")) m.budget_s = *v;
  }
  if (const YAML::Node s = n["success"]) {
    const std::string sp = path + ".success";
    note(sp, s);
    if (s.IsNull()) return;
    if (!check_map(s, sp,
                   {{"objects", false}, {"rooms", false}, {"doors_opened", false}, {"picked", false},
                    {"report_time", false}}))
      return;
    parse_names(s, "objects", sp + ".objects", m.success.objects);
    parse_names(s, "rooms", sp + ".rooms", m.success.rooms);
    parse_names(s, "doors_opened", sp + ".doors_opened", m.success.doors_opened);
    parse_names(s, "picked", sp + ".picked", m.success.picked);
    parse_names(s, "report_time", sp + ".report_time", m.success.report_time);
  }
}

}  // namespace

std::string ScenarioError::str() const { return fmt::format("{}:{}: {}: {}", file, line, field, message); }

std::string LoadResult::error_text() const {
  std::string s;
  for (const auto& e : errors) s += e.str() + "\n";
  return s;
}

LoadResult load_scenario_text(const std::string& text, const std::string& filename) {
  LoadResult out;
  out.scenario.file = filename;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    out.errors.push_back({filename, e.mark.line >= 0 ? e.mark.line + 1 : 0, "document",
                          fmt::format("not valid YAML: {}", e.msg)});
    return out;
  }
  try {
    Parser(filename, out).parse(root);
  } catch (const YAML::Exception& e) {
    out.errors.push_back({filename, e.mark.line >= 0 ? e.mark.line + 1 : 0, "document",
                          fmt::format("could not read the document: {}", e.msg)});
    return out;
  }
  auto more = validate_scenario(out.scenario, out.lines);
  out.errors.insert(out.errors.end(), more.begin(), more.end());
  std::stable_sort(out.errors.begin(), out.errors.end(),
                   [](const ScenarioError& a, const ScenarioError& b) { return a.line < b.line; });
  return out;
}

LoadResult load_scenario_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    LoadResult out;
    out.scenario.file = path;
    out.errors.push_back({path, 0, "file", "cannot open the file; check the path and its permissions"});
    return out;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return load_scenario_text(ss.str(), path);
}

std::vector<std::string> default_scenario_dirs() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("DVLC_SCENARIOS")) {
    std::stringstream ss(env);
    std::string d;
    while (std::getline(ss, d, ':'))
      if (!d.empty()) dirs.push_back(d);
  }
  dirs.push_back("config/scenarios");
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back((exe.parent_path() / ".." / "share" / "dvlc" / "config" / "scenarios").lexically_normal());
#ifdef DVLC_SOURCE_DIR
  dirs.push_back(std::string(DVLC_SOURCE_DIR) + "/config/scenarios");
#endif
  return dirs;
}

std::optional<std::string> resolve_scenario(const std::string& name_or_path, const std::vector<std::string>& dirs) {
  std::error_code ec;
  if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
  if (name_or_path.empty() || name_or_path.find('/') != std::string::npos) return std::nullopt;
  for (const auto& d : dirs)
    for (const std::string& f : {name_or_path + ".yaml", name_or_path + ".yml", name_or_path}) {
      const fs::path p = fs::path(d) / f;
      if (fs::is_regular_file(p, ec)) return p.string();
    }
  return std::nullopt;
}

}  // namespace dvlc::sim
