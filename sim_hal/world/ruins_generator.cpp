// Ruins: a square whose outer wall still stands; inside, the breached shells
// of one to three halls at odd angles, broken wall fragments, rubble, and two
// or three survivors. Walls keep at least 1.4 m between each other so that
// every part stays passable.
#include <fmt/format.h>

#include <cmath>

#include "sim_hal/world/generator_parts.hpp"

namespace dvlc::sim::gen {

namespace {

constexpr double kPi = 3.141592653589793;

Vec2 round_pt(Vec2 p) { return {snap_to(p.x, 0.01), snap_to(p.y, 0.01)}; }

class RuinLayout {
 public:
  RuinLayout(double side, Vec2 start) : side_(side), start_(start) {}

  // True when the polyline stays inside the map, away from the start and
  // `gap` from every wall already placed.
  bool fits(const std::vector<Vec2>& pts, double gap) const {
    for (auto p : pts)
      if (p.x < 1.2 || p.y < 1.2 || p.x > side_ - 1.2 || p.y > side_ - 1.2) return false;
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
      if (point_segment_distance(start_, pts[i], pts[i + 1]) < 3.5) return false;
      for (const auto& s : placed_)
        if (segment_segment_distance(pts[i], pts[i + 1], s.a, s.b) < gap) return false;
    }
    return true;
  }
  void add(Scenario& s, const std::vector<Vec2>& pts) {
    s.walls.push_back({pts, {}});
    for (size_t i = 0; i + 1 < pts.size(); ++i) placed_.push_back({pts[i], pts[i + 1]});
  }

 private:
  double side_;
  Vec2 start_;
  std::vector<Segment> placed_;
};

// A hall: a turned rectangle with a breach in most of its sides.
bool add_hall(GeneratorRng& rng, Scenario& s, RuinLayout& layout, int index) {
  const double S = s.size.x;
  for (int t = 0; t < 30; ++t) {
    const double w = rng.uniform(6, 9), d = rng.uniform(5, 8);
    const Vec2 c{rng.uniform(5, S - 5), rng.uniform(5, S - 5)};
    const auto raw = rectangle_corners(c, {w, d}, rng.uniform(0, kPi / 2));
    std::vector<Vec2> corners;
    for (auto p : raw) corners.push_back(round_pt(p));
    std::vector<Vec2> outline = corners;
    outline.push_back(corners[0]);
    if (!layout.fits(outline, 1.6)) continue;
    std::vector<std::vector<Vec2>> pieces;
    int breaches = 0;
    for (int k = 0; k < 4; ++k) {
      const Vec2 a = corners[k], b = corners[(k + 1) % 4];
      const double len = distance(a, b);
      const bool breach = rng.chance(0.7) || (k >= 2 && breaches < k - 1);
      if (!breach) {
        pieces.push_back({a, b});
        continue;
      }
      ++breaches;
      const double g = rng.uniform(1.4, 2.2);
      const double u0 = rng.uniform(0.8, len - 0.8 - g), u1 = u0 + g;
      const auto along = [&](double u) { return round_pt({a.x + (b.x - a.x) * u / len, a.y + (b.y - a.y) * u / len}); };
      pieces.push_back({a, along(u0)});
      pieces.push_back({along(u1), b});
    }
    for (const auto& p : pieces) layout.add(s, p);
    s.rooms.push_back({fmt::format("hall_{}", index), "Collapsed Hall", corners, {}});
    return true;
  }
  return false;
}

bool add_fragment(GeneratorRng& rng, Scenario& s, RuinLayout& layout) {
  const double S = s.size.x;
  for (int t = 0; t < 25; ++t) {
    std::vector<Vec2> pts{round_pt({rng.uniform(1.5, S - 1.5), rng.uniform(1.5, S - 1.5)})};
    double heading = rng.uniform(-kPi, kPi);
    const int segs = rng.uniform_int(1, 3);
    for (int k = 0; k < segs; ++k) {
      if (k > 0) heading += (rng.chance(0.5) ? 1 : -1) * rng.uniform(0.35, 1.6);
      const double len = rng.uniform(1.5, 5.0);
      pts.push_back(round_pt({pts.back().x + len * std::cos(heading), pts.back().y + len * std::sin(heading)}));
    }
    if (!layout.fits(pts, 1.4)) continue;
    layout.add(s, pts);
    return true;
  }
  return false;
}

}  // namespace

std::optional<Scenario> draw_ruins(GeneratorRng& rng) {
  Scenario s;
  const double S = snap_to(rng.uniform(28, 36), 0.5);
  s.size = {S, S};
  s.walls.push_back({{{0, 0}, {S, 0}, {S, S}, {0, S}, {0, 0}}, {}});
  const int corner = rng.uniform_int(0, 3);
  const Vec2 start{corner % 2 ? S - 2.6 : 2.6, corner / 2 ? S - 2.6 : 2.6};
  RuinLayout layout(S, start);
  const int halls = rng.uniform_int(1, 3);
  for (int h = 0; h < halls; ++h) add_hall(rng, s, layout, static_cast<int>(s.rooms.size()) + 1);
  if (s.rooms.empty()) return std::nullopt;
  const int fragments = rng.uniform_int(8, 15);
  for (int k = 0; k < fragments; ++k) add_fragment(rng, s, layout);

  const double yaw = std::atan2(S / 2 - start.y, S / 2 - start.x);
  place_robots(s, start, snap_to(yaw, 0.01));
  Furnisher f(s, rng);
  for (const auto& rb : s.robots) f.keep_clear({rb.x, rb.y}, 1.5);

  // Survivors first, so that rubble is strewn around them and not on them.
  const int survivors = rng.uniform_int(2, 3);
  for (int k = 0; k < survivors; ++k) {
    const std::string name = fmt::format("survivor_{}", k + 1);
    ObjectSpec spec{"person", 1.7, 0.5, 0.4};  // lying
    const int pose = rng.uniform_int(0, 2);
    if (pose == 1) spec = {"person", 0.6, 0.6, 1.0};  // sitting
    if (pose == 2) spec = {"person", 0.5, 0.5, 1.7};  // standing
    Box region{{1, 1}, {S - 1, S - 1}};
    if (k == 0) region = bounds_of(s.rooms[0].polygon);
    bool placed = false;
    for (int t = 0; t < 20 && !placed; ++t) {
      auto i = f.in_region(region, spec, 0.3, 1.0, name, 10);
      if (!i) continue;
      const Vec2 p = s.objects[*i].position;
      if (distance(p, start) < 8 || (k == 0 && !point_in_polygon(p, s.rooms[0].polygon))) {
        s.objects.erase(s.objects.begin() + static_cast<long>(*i));
        continue;
      }
      f.keep_clear(p, 1.2);
      placed = true;
    }
    if (!placed) return std::nullopt;
  }
  const int rubble = rng.uniform_int(14, 26);
  for (int k = 0; k < rubble; ++k) {
    const ObjectSpec spec{"rubble", snap_to(rng.uniform(0.4, 1.6), 0.05), snap_to(rng.uniform(0.4, 1.2), 0.05),
                          snap_to(rng.uniform(0.3, 1.2), 0.05)};
    f.in_region({{1, 1}, {S - 1, S - 1}}, spec, 0.25, 0.6, fmt::format("rubble_{}", k + 1));
  }
  for (const ObjectSpec& spec : {ObjectSpec{"barrel", 0.6, 0.6, 1.0}, ObjectSpec{"crate", 0.8, 0.8, 0.8},
                                 ObjectSpec{"crate", 0.8, 0.8, 0.8}, ObjectSpec{"backpack", 0.4, 0.3, 0.5}})
    if (rng.chance(0.7)) f.in_region({{1, 1}, {S - 1, S - 1}}, spec, 0.25, 0.6, f.fresh_name(spec.cls));

  Mission& m = s.mission;
  for (int k = 0; k < survivors; ++k) m.success.objects.push_back(fmt::format("survivor_{}", k + 1));
  static const std::vector<std::string> asks{
      "Search the ruins for survivors.", "Find all survivors.", "Locate every victim in the rubble.",
      "Find all the people trapped in the collapsed building.", "Look for survivors and report where they are.",
      "There are people trapped in here. Find all of them."};
  m.instruction = rng.chance(0.25) ? fmt::format("{} all {} {}.", search_verb(rng), survivors,
                                                 rng.pick(std::vector<std::string>{"survivors", "victims", "people"}))
                                   : rng.pick(asks);
  m.budget_s = 1200 + 50 * rng.uniform_int(0, 6);
  return s;
}

}  // namespace dvlc::sim::gen
