// Hospitals: a corridor spine across the building with a row of rooms on
// each side, one door from every room to the corridor (a few rooms also open
// into their neighbour). The robots start in the reception at one end.
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "sim_hal/world/generator_parts.hpp"

namespace dvlc::sim::gen {

namespace {

struct WardRoom {
  RectRoom r;
  bool south;  // below the corridor
  std::string type, name;
  std::vector<size_t> doors;
};

// Splits [0, width] into room widths between lo and hi metres.
std::vector<double> row_cuts(GeneratorRng& rng, double width, double lo, double hi) {
  std::vector<double> cuts{0};
  double x = 0;
  while (width - x > hi) {
    x = snap_to(x + rng.uniform(lo, hi), 0.1);
    if (width - x < lo) break;
    cuts.push_back(x);
  }
  cuts.push_back(width);
  return cuts;
}

struct Piece {
  ObjectSpec spec;
  bool wall;
};

std::vector<Piece> furniture_for(const std::string& type) {
  const auto W = [](std::string c, double w, double d, double h) { return Piece{{std::move(c), w, d, h}, true}; };
  const auto F = [](std::string c, double w, double d, double h) { return Piece{{std::move(c), w, d, h}, false}; };
  if (type == "Ward")
    return {W("hospital_bed", 1.0, 2.1, 0.8), W("hospital_bed", 1.0, 2.1, 0.8), W("hospital_bed", 1.0, 2.1, 0.8),
            F("iv_stand", 0.4, 0.4, 1.8), W("medical_cart", 0.8, 0.5, 1.0), W("monitor", 0.4, 0.3, 1.4)};
  if (type == "Office")
    return {W("desk", 1.6, 0.8, 0.75), F("chair", 0.5, 0.5, 0.9), W("bookshelf", 1.2, 0.4, 1.9), W("cabinet", 0.8, 0.5, 1.0)};
  if (type == "Storage Room")
    return {W("cabinet", 1.2, 0.6, 1.8), W("crate", 0.8, 0.8, 0.8), W("crate", 0.8, 0.8, 0.8), F("barrel", 0.6, 0.6, 1.0)};
  if (type == "Meeting Room")
    return {F("table", 2.4, 1.2, 0.75), W("whiteboard", 1.6, 0.1, 2.0), W("chair", 0.5, 0.5, 0.9), W("chair", 0.5, 0.5, 0.9)};
  if (type == "Waiting Room")
    return {W("chair", 0.5, 0.5, 0.9), W("chair", 0.5, 0.5, 0.9), W("chair", 0.5, 0.5, 0.9), W("plant", 0.5, 0.5, 1.2),
            F("table", 1.2, 0.6, 0.5)};
  if (type == "Reception") return {W("desk", 2.0, 0.8, 0.9), W("plant", 0.5, 0.5, 1.2), W("chair", 0.5, 0.5, 0.9)};
  if (type == "Toilet") return {W("toilet", 0.45, 0.7, 0.45), W("sink", 0.5, 0.45, 0.9)};
  return {W("cabinet", 0.8, 0.5, 1.0)};
}

struct Target {
  std::string cls;
  std::vector<std::string> words;
  ObjectSpec spec;
};

}  // namespace

std::optional<Scenario> draw_hospital(GeneratorRng& rng) {
  Scenario s;
  s.size = {snap_to(rng.uniform(36, 50), 0.5), snap_to(rng.uniform(18, 26), 0.5)};
  const double cw = snap_to(rng.uniform(2.4, 3.2), 0.1);
  const double c0 = snap_to((s.size.y - cw) / 2 + rng.uniform(-1.5, 1.5), 0.1), c1 = c0 + cw;
  if (c0 < 6 || s.size.y - c1 < 6) return std::nullopt;
  s.walls.push_back({{{0, 0}, {s.size.x, 0}, {s.size.x, s.size.y}, {0, s.size.y}, {0, 0}}, {}});

  std::vector<WardRoom> rooms;
  WallLine south{false, c0, 0, s.size.x, {}}, north{false, c1, 0, s.size.x, {}};
  for (bool is_south : {true, false}) {
    const auto cuts = row_cuts(rng, s.size.x, 4.5, 7.5);
    WallLine& line = is_south ? south : north;
    for (size_t k = 0; k + 1 < cuts.size(); ++k) {
      const RectRoom r = is_south ? RectRoom{cuts[k], 0, cuts[k + 1], c0} : RectRoom{cuts[k], c1, cuts[k + 1], s.size.y};
      rooms.push_back({r, is_south, "", "", {}});
      if (k > 0) s.walls.push_back({{{cuts[k], is_south ? 0.0 : c1}, {cuts[k], is_south ? c0 : s.size.y}}, {}});
      const double width = snap_to(rng.uniform(1.1, 1.3), 0.05);
      const double from = snap_to(rng.uniform(cuts[k] + 0.6, cuts[k + 1] - 0.6 - width), 0.05);
      line.openings.push_back({from, from + width, "door", DoorState::Open});
    }
  }
  // The reception (first south room, at the west or east end) opens widely onto the corridor.
  const bool west = rng.chance(0.5);
  size_t reception = 0;
  for (size_t k = 0; k < rooms.size(); ++k)
    if (rooms[k].south && (west ? rooms[k].r.x0 < 1e-6 : rooms[k].r.x1 > s.size.x - 1e-6)) reception = k;
  rooms[reception].type = "Reception";
  {
    const RectRoom& r = rooms[reception].r;
    Opening& o = south.openings[west ? 0 : south.openings.size() - 1];
    o.door_id.clear();
    o.from = snap_to(r.x0 + r.w() / 2 - 1.25, 0.05);
    o.to = o.from + 2.5;
  }
  emit_wall_line(s, south);
  emit_wall_line(s, north);
  // Doors between neighbours of a row, now and then.
  for (size_t k = 0; k + 1 < rooms.size(); ++k) {
    const RectRoom &a = rooms[k].r, &b = rooms[k + 1].r;
    if (rooms[k].south != rooms[k + 1].south || k == reception || k + 1 == reception || !rng.chance(0.2)) continue;
    const double x = a.x1;
    const double from = snap_to(rng.uniform(a.y0 + 0.8, a.y1 - 0.8 - 1.1), 0.05);
    WallLine partition{true, x, a.y0, a.y1, {{from, from + 1.1, "door", DoorState::Open}}};
    // Replace the plain partition wall at x with one that has the door.
    std::erase_if(s.walls, [&](const Wall& w) {
      return w.points.size() == 2 && std::abs(w.points[0].x - x) < 1e-9 && std::abs(w.points[1].x - x) < 1e-9 &&
             std::abs(w.points[0].y - a.y0) < 1e-9;
    });
    emit_wall_line(s, partition);
    (void)b;
  }
  for (size_t d = 0; d < s.doors.size(); ++d) {
    const Door& door = s.doors[d];
    const Vec2 m{(door.a.x + door.b.x) / 2, (door.a.y + door.b.y) / 2};
    const bool vertical = std::abs(door.a.x - door.b.x) < 1e-6;
    for (double side : {-0.3, 0.3}) {
      const Vec2 p = vertical ? Vec2{m.x + side, m.y} : Vec2{m.x, m.y + side};
      for (size_t k = 0; k < rooms.size(); ++k)
        if (p.x > rooms[k].r.x0 && p.x < rooms[k].r.x1 && p.y > rooms[k].r.y0 && p.y < rooms[k].r.y1) rooms[k].doors.push_back(d);
    }
  }

  // Room types: one restroom away from the reception, the rest drawn.
  std::vector<size_t> others;
  for (size_t k = 0; k < rooms.size(); ++k)
    if (k != reception) others.push_back(k);
  rng.shuffle(others);
  std::stable_sort(others.begin(), others.end(), [&](size_t a, size_t b) {
    const double da = std::abs(rooms[a].r.centre().x - rooms[reception].r.centre().x);
    const double db = std::abs(rooms[b].r.centre().x - rooms[reception].r.centre().x);
    return (da > 10) > (db > 10);
  });
  rooms[others[0]].type = "Toilet";
  static const std::vector<std::string> pool{"Ward", "Ward", "Ward", "Office", "Storage Room", "Ward",
                                             "Meeting Room", "Waiting Room", "Office", "Ward", "Storage Room"};
  for (size_t k = 1; k < others.size(); ++k) rooms[others[k]].type = rng.pick(pool);
  std::map<std::string, int> count, seen;
  for (const auto& r : rooms) ++count[r.type];
  for (auto& r : rooms) {
    const std::string base = r.type == "Toilet" ? "restroom" : slug(r.type);
    r.name = count[r.type] > 1 ? fmt::format("{}_{}", base, ++seen[r.type]) : base;
    s.rooms.push_back({r.name, r.type, r.r.polygon(), {}});
  }
  s.rooms.push_back({"corridor", "Corridor", {{0, c0}, {s.size.x, c0}, {s.size.x, c1}, {0, c1}}, {}});
  for (size_t d = 0; d < s.doors.size(); ++d) s.doors[d].id = fmt::format("door_{}", d + 1);
  for (auto& r : rooms)
    if (r.doors.size() == 1) s.doors[r.doors[0]].id = r.name + "_door";

  // Robots in the reception, facing the corridor.
  const RectRoom& rr = rooms[reception].r;
  place_robots(s, {snap_to(rr.centre().x, 0.05), snap_to(c0 - 2.0, 0.05)}, 1.571);
  Furnisher f(s, rng);
  for (const auto& rb : s.robots) f.keep_clear({rb.x, rb.y}, 0.8);

  // Mission: the restroom, or one special object.
  static const std::vector<Target> targets{
      {"stretcher", {"stretcher", "gurney"}, {"stretcher", 0.6, 2.0, 0.9}},
      {"wheelchair", {"wheelchair"}, {"wheelchair", 0.6, 0.7, 0.9}},
      {"fire_extinguisher", {"fire extinguisher"}, {"fire_extinguisher", 0.3, 0.3, 0.6}},
      {"backpack", {"backpack", "bag"}, {"backpack", 0.4, 0.3, 0.5}},
  };
  Mission& m = s.mission;
  const size_t toilet_room = others[0];
  std::string avoid;  // class kept unique
  if (rng.chance(0.5)) {
    if (!f.against_wall(rooms[toilet_room].r, {"toilet", 0.45, 0.7, 0.45}, -1, "toilet", 60)) return std::nullopt;
    static const std::vector<std::string> asks{"Find a restroom.", "Locate the restroom.", "Find a toilet.",
                                               "Look for a washroom.", "Where is the nearest toilet? Find it.",
                                               "Search for a bathroom the patients can use.", "Locate a WC."};
    m.instruction = rng.pick(asks);
    m.success.objects = {"toilet"};
    m.success.rooms = {rooms[toilet_room].name};
    avoid = "toilet";
  } else {
    const Target& t = rng.pick(targets);
    std::vector<size_t> cand;
    for (size_t k = 0; k < rooms.size(); ++k)
      if (k != reception && std::abs(rooms[k].r.centre().x - rr.centre().x) > 8) cand.push_back(k);
    if (cand.empty()) return std::nullopt;
    const size_t k = rng.pick(cand);
    if (!f.free_standing(rooms[k].r, t.spec, 0.4, t.cls, 60)) return std::nullopt;
    m.instruction = fmt::format("{} the {}.", search_verb(rng), rng.pick(t.words));
    m.success.objects = {t.cls};
    avoid = t.cls;
  }
  f.keep_clear(s.find_object(m.success.objects[0])->position, 0.7);

  for (size_t k = 0; k < rooms.size(); ++k)
    for (const auto& p : furniture_for(rooms[k].type)) {
      if (p.spec.cls == avoid) continue;
      if (p.wall) f.against_wall(rooms[k].r, p.spec);
      else f.free_standing(rooms[k].r, p.spec, 0.5);
    }
  // A few things along the corridor walls, never a second target.
  const RectRoom corridor{0, c0, s.size.x, c1};
  for (const ObjectSpec& spec : {ObjectSpec{"wheelchair", 0.6, 0.7, 0.9}, ObjectSpec{"medical_cart", 0.8, 0.5, 1.0},
                                 ObjectSpec{"fire_extinguisher", 0.3, 0.3, 0.6}, ObjectSpec{"plant", 0.5, 0.5, 1.2}})
    if (spec.cls != avoid && rng.chance(0.6)) f.against_wall(corridor, spec);

  // One or two closed doors, never the reception's.
  const int closed = rng.uniform_int(0, 2);
  for (int k = 0; k < closed; ++k) s.doors[rng.uniform_int(0, static_cast<int>(s.doors.size()) - 1)].state = DoorState::Closed;
  for (const auto& room : rooms) {
    const bool holds_target = room.r.x0 <= s.find_object(m.success.objects[0])->position.x &&
                              s.find_object(m.success.objects[0])->position.x <= room.r.x1 &&
                              room.r.y0 <= s.find_object(m.success.objects[0])->position.y &&
                              s.find_object(m.success.objects[0])->position.y <= room.r.y1;
    if (holds_target && room.doors.size() == 1 && s.doors[room.doors[0]].state == DoorState::Closed)
      m.success.doors_opened = {s.doors[room.doors[0]].id};
  }
  m.budget_s = 1000 + 50 * rng.uniform_int(0, 10);
  return s;
}

}  // namespace dvlc::sim::gen
