#include "sim_hal/world/world_generator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim_hal/world/generator_parts.hpp"
#include "sim_hal/world/geometry.hpp"
#include "sim_hal/world/occupancy_raster.hpp"
#include "sim_hal/world/scenario_validator.hpp"

namespace dvlc::sim {

namespace gen {

void emit_wall_line(Scenario& s, const WallLine& line) {
  auto point = [&](double u) { return line.vertical ? Vec2{line.at, u} : Vec2{u, line.at}; };
  double cursor = line.lo;
  auto openings = line.openings;
  std::sort(openings.begin(), openings.end(), [](const Opening& a, const Opening& b) { return a.from < b.from; });
  for (const auto& o : openings) {
    if (o.from - cursor > 1e-9) s.walls.push_back({{point(cursor), point(o.from)}, {}});
    if (!o.door_id.empty()) s.doors.push_back({o.door_id, point(o.from), point(o.to), o.state, {}});
    cursor = o.to;
  }
  if (line.hi - cursor > 1e-9) s.walls.push_back({{point(cursor), point(line.hi)}, {}});
}

void place_robots(Scenario& s, Vec2 c, double yaw) {
  const double cs = std::cos(yaw), sn = std::sin(yaw);
  // Offsets in the robots' frame: forward x, left y.
  const Vec2 offs[3] = {{0.4, 0.5}, {0.4, -0.5}, {-0.5, 0}};
  s.robots.clear();
  for (int k = 0; k < 3; ++k) {
    const Vec2 o = offs[k];
    s.robots.push_back({k, snap_to(c.x + o.x * cs - o.y * sn, 0.01), snap_to(c.y + o.x * sn + o.y * cs, 0.01),
                        std::round(yaw * 1000) / 1000, {}});
  }
}

std::string search_verb(GeneratorRng& rng) {
  static const std::vector<std::string> verbs{"Find", "Locate", "Look for", "Search for", "Go find", "Track down"};
  return rng.pick(verbs);
}

std::string slug(const std::string& type) {
  std::string out;
  for (char c : type) out += c == ' ' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

void round_scenario(Scenario& s) {
  auto r = [](Vec2& p) { p = {snap_to(p.x, 0.01), snap_to(p.y, 0.01)}; };
  for (auto& w : s.walls)
    for (auto& p : w.points) r(p);
  for (auto& d : s.doors) r(d.a), r(d.b);
  for (auto& room : s.rooms)
    for (auto& p : room.polygon) r(p);
  for (auto& o : s.objects) r(o.position), r(o.size);
  for (auto& rb : s.robots) rb.x = snap_to(rb.x, 0.01), rb.y = snap_to(rb.y, 0.01);
  r(s.size);
}

}  // namespace gen

std::optional<WorldKind> parse_world_kind(std::string_view s) {
  if (s == "home") return WorldKind::Home;
  if (s == "hospital") return WorldKind::Hospital;
  if (s == "ruins") return WorldKind::Ruins;
  return std::nullopt;
}

std::string_view world_kind_name(WorldKind k) {
  switch (k) {
    case WorldKind::Home: return "home";
    case WorldKind::Hospital: return "hospital";
    case WorldKind::Ruins: return "ruins";
  }
  return "?";
}

std::vector<std::string> reachability_problems(const Scenario& s, double resolution, double radius) {
  std::vector<std::string> out;
  if (s.robots.empty()) return {"no robot start"};
  const OccupancyRaster raster(s, {.resolution = resolution, .max_clearance = radius + 0.05});
  const Vec2 start{s.robots.back().x, s.robots.back().y};
  const auto field = raster.reachable_from(start, radius, true);
  for (const auto& room : s.rooms) {
    // A room counts as reached when some reached cell lies inside it.
    const Box b = bounds_of(room.polygon);
    bool reached = false;
    for (int j = std::max(0, raster.cell_of(b.lo).j); j <= std::min(raster.height() - 1, raster.cell_of(b.hi).j) && !reached; ++j)
      for (int i = std::max(0, raster.cell_of(b.lo).i); i <= std::min(raster.width() - 1, raster.cell_of(b.hi).i); ++i)
        if (field.at(Cell{i, j}) < 1e30 && point_in_polygon(raster.centre({i, j}), room.polygon)) {
          reached = true;
          break;
        }
    if (!reached) out.push_back(fmt::format("room '{}' cannot be reached", room.name));
  }
  for (const auto& name : s.mission.success.objects) {
    const Object* o = s.find_object(name);
    if (!o) continue;
    const auto fp = object_footprint(*o);
    if (field.nearest_to(fp, 1.0) > 1e30) out.push_back(fmt::format("target '{}' cannot be reached", name));
  }
  if (s.rooms.empty() || s.doors.empty()) {
    const size_t free = raster.free_count(radius, true), reached = field.reached_count();
    if (reached * 10 < free * 9)
      out.push_back(fmt::format("only {} of {} free cells can be reached from the start", reached, free));
  }
  return out;
}

Scenario generate_scenario(WorldKind kind, uint64_t seed, const GeneratorOptions& opt) {
  for (int attempt = 0; attempt < opt.max_attempts; ++attempt) {
    // Mix seed, kind and attempt so that neighbouring seeds give unrelated draws.
    uint64_t z = seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(kind) * 0xD1B54A32D192ED03ull +
                 static_cast<uint64_t>(attempt) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    GeneratorRng rng(z);
    std::optional<Scenario> s;
    switch (kind) {
      case WorldKind::Home: s = gen::draw_home(rng); break;
      case WorldKind::Hospital: s = gen::draw_hospital(rng); break;
      case WorldKind::Ruins: s = gen::draw_ruins(rng); break;
    }
    if (!s) continue;
    gen::round_scenario(*s);
    s->name = fmt::format("{}_{}", world_kind_name(kind), seed);
    if (!validate_scenario(*s).empty()) continue;
    if (!reachability_problems(*s, opt.check_resolution).empty()) continue;
    return *s;
  }
  throw std::runtime_error(fmt::format("could not generate a valid {} scenario for seed {} in {} attempts",
                                       world_kind_name(kind), seed, opt.max_attempts));
}

}  // namespace dvlc::sim
