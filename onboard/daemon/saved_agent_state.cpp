#include "onboard/daemon/saved_agent_state.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace dvlc::onboard {

using nlohmann::json;

namespace {

size_t count(const std::vector<Cell>& cells, Cell v) { return static_cast<size_t>(std::count(cells.begin(), cells.end(), v)); }

bool same_spec(const GridSpec& a, const GridSpec& b) {
  return a.width == b.width && a.height == b.height && std::abs(a.origin_x - b.origin_x) < 1e-6 &&
         std::abs(a.origin_y - b.origin_y) < 1e-6 && std::abs(a.resolution - b.resolution) < 1e-9;
}

}  // namespace

SavedAgentState SavedAgentState::of(const Agent& agent) {
  SavedAgentState s;
  s.steps = agent.steps();
  s.entries = agent.history().entries();
  s.found = agent.history().found();
  s.spec = agent.map().spec();
  s.cells = agent.map().cells();
  return s;
}

std::string SavedAgentState::fnv1a(const std::vector<uint8_t>& bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (uint8_t b : bytes) {
    h ^= b;
    h *= 0x100000001b3ull;
  }
  return fmt::format("{:016x}", h);
}

std::vector<uint8_t> SavedAgentState::map_bytes() const {
  std::vector<uint8_t> out(cells.size());
  std::transform(cells.begin(), cells.end(), out.begin(), [](Cell c) { return static_cast<uint8_t>(c); });
  return out;
}

json SavedAgentState::history_json() const {
  json h;
  h["steps"] = steps;
  json e = json::array();
  for (const auto& x : entries) e.push_back({{"robot", x.action_robot_id}, {"statement", x.statement}});
  h["entries"] = e;
  json f = json::array();
  for (const auto& x : found)
    f.push_back({{"target", x.target}, {"room", x.is_room}, {"x", x.position.x}, {"y", x.position.y}, {"by", x.by}});
  h["found"] = f;
  if (spec)
    h["map"] = {{"width", spec->width},         {"height", spec->height},
                {"origin_x", spec->origin_x},   {"origin_y", spec->origin_y},
                {"resolution", spec->resolution}, {"known", cells.size() - count(cells, Cell::Unknown)},
                {"occupied", count(cells, Cell::Occupied)}, {"fnv1a", fnv1a(map_bytes())}};
  return h;
}

std::optional<SavedAgentState> SavedAgentState::parse(const json& h, const std::optional<std::vector<uint8_t>>& map,
                                                      std::string* error) {
  SavedAgentState s;
  try {
    s.steps = h.value("steps", 0);
    for (const auto& e : h.value("entries", json::array()))
      s.entries.push_back({e.at("robot").get<int>(), e.at("statement").get<std::string>()});
    for (const auto& f : h.value("found", json::array()))
      s.found.push_back({f.at("target").get<std::string>(), f.value("room", false),
                         {f.at("x").get<double>(), f.at("y").get<double>()}, f.value("by", 0)});
    if (h.contains("map") && map) {
      const auto& m = h["map"];
      GridSpec g;
      g.width = m.at("width").get<int>();
      g.height = m.at("height").get<int>();
      g.origin_x = m.at("origin_x").get<double>();
      g.origin_y = m.at("origin_y").get<double>();
      g.resolution = m.at("resolution").get<double>();
      if (g.width <= 0 || g.height <= 0 || map->size() != static_cast<size_t>(g.width) * g.height) {
        if (error) *error = fmt::format("map.bin has {} bytes, history.json's map is {} x {}", map->size(), g.width, g.height);
        return std::nullopt;
      }
      for (uint8_t b : *map)
        if (b > static_cast<uint8_t>(Cell::Occupied)) {
          if (error) *error = fmt::format("map.bin holds a cell value {} (valid: 0, 1, 2)", b);
          return std::nullopt;
        }
      s.spec = g;
      s.cells.resize(map->size());
      std::transform(map->begin(), map->end(), s.cells.begin(), [](uint8_t b) { return static_cast<Cell>(b); });
    }
  } catch (const std::exception& e) {
    if (error) *error = std::string("history.json: ") + e.what();
    return std::nullopt;
  }
  return s;
}

bool SavedAgentState::apply(Agent& agent, std::string* error) const {
  bool map_ok = true;
  std::vector<Cell> in;
  if (spec && same_spec(*spec, agent.map().spec())) {
    in = cells;
  } else {
    in.assign(agent.map().cells().size(), Cell::Unknown);
    if (spec) {
      map_ok = false;
      if (error)
        *error = fmt::format("the saved map ({} x {} cells of {:.2f} m from ({:.2f}, {:.2f})) is not this robot's map "
                             "({} x {}): map not restored",
                             spec->width, spec->height, spec->resolution, spec->origin_x, spec->origin_y,
                             agent.map().width(), agent.map().height());
    }
  }
  TaskHistory h(entries.size() + 1);
  h.restore(entries, found);
  if (!agent.restore(h, in, steps)) {
    if (error) *error = "the agent refused the saved state";
    return false;
  }
  return map_ok;
}

std::string SavedAgentState::summary() const {
  return fmt::format("steps={} entries={} found={} map_known={} map_occupied={} map_fnv1a={}", steps, entries.size(),
                     found.size(), cells.size() - count(cells, Cell::Unknown), count(cells, Cell::Occupied),
                     fnv1a(map_bytes()));
}

}  // namespace dvlc::onboard
