// Homes: a rectangle split recursively into rooms; each split wall gets a
// door somewhere between the walls that meet it, which keeps the whole house
// connected (each half is connected by induction, the door joins them).
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "hal/object_vocabulary.hpp"
#include "sim_hal/world/generator_parts.hpp"

namespace dvlc::sim::gen {

namespace {

struct Split {
  bool vertical;  // x = at, from y lo to hi; else y = at, from x lo to hi
  double at, lo, hi;
};

struct HomeRoom {
  RectRoom r;
  std::string type, name;
  std::vector<size_t> doors;
};

constexpr double kMinRoom = 3.0;

void split_rect(GeneratorRng& rng, const RectRoom& r, std::vector<Split>& splits, std::vector<RectRoom>& leaves) {
  const double area = r.w() * r.h();
  const bool can_v = r.w() >= 2 * kMinRoom, can_h = r.h() >= 2 * kMinRoom;
  const bool small = std::max(r.w(), r.h()) <= 9 && area <= 60;
  if ((!can_v && !can_h) || area <= 28 || (small && rng.chance(0.8))) {
    leaves.push_back(r);
    return;
  }
  const bool vertical = can_v && (!can_h || r.w() > r.h() * 1.15 || (r.w() >= r.h() / 1.15 && rng.chance(0.5)));
  const double lo = (vertical ? r.x0 : r.y0) + kMinRoom, hi = (vertical ? r.x1 : r.y1) - kMinRoom;
  const double at = std::clamp(snap_to(rng.uniform(lo, hi), 0.1), lo, hi);
  if (vertical) {
    splits.push_back({true, at, r.y0, r.y1});
    split_rect(rng, {r.x0, r.y0, at, r.y1}, splits, leaves);
    split_rect(rng, {at, r.y0, r.x1, r.y1}, splits, leaves);
  } else {
    splits.push_back({false, at, r.x0, r.x1});
    split_rect(rng, {r.x0, r.y0, r.x1, at}, splits, leaves);
    split_rect(rng, {r.x0, at, r.x1, r.y1}, splits, leaves);
  }
}

// Wall lines with their doors: one door per split, sometimes a second.
std::vector<WallLine> door_lines(GeneratorRng& rng, const std::vector<Split>& splits) {
  std::vector<WallLine> lines;
  for (const auto& s : splits) {
    std::vector<double> cuts{s.lo, s.hi};
    for (const auto& t : splits)
      if (t.vertical != s.vertical && t.at > s.lo + 1e-6 && t.at < s.hi - 1e-6 &&
          (std::abs(t.lo - s.at) < 1e-6 || std::abs(t.hi - s.at) < 1e-6))
        cuts.push_back(t.at);
    std::sort(cuts.begin(), cuts.end());
    WallLine line{s.vertical, s.at, s.lo, s.hi, {}};
    std::vector<std::pair<double, double>> spans;
    for (size_t k = 0; k + 1 < cuts.size(); ++k)
      if (cuts[k + 1] - cuts[k] >= 1.2 + 2 * 0.5) spans.push_back({cuts[k], cuts[k + 1]});
    rng.shuffle(spans);
    const int doors = spans.size() >= 2 && rng.chance(0.3) ? 2 : 1;
    for (int d = 0; d < doors && d < static_cast<int>(spans.size()); ++d) {
      const double width = snap_to(rng.uniform(1.0, 1.2), 0.05);
      const double from = snap_to(rng.uniform(spans[d].first + 0.5, spans[d].second - 0.5 - width), 0.05);
      line.openings.push_back({from, from + width, "door", DoorState::Open});
    }
    lines.push_back(line);
  }
  return lines;
}

int room_at(const std::vector<HomeRoom>& rooms, Vec2 p) {
  for (size_t k = 0; k < rooms.size(); ++k)
    if (p.x > rooms[k].r.x0 && p.x < rooms[k].r.x1 && p.y > rooms[k].r.y0 && p.y < rooms[k].r.y1) return static_cast<int>(k);
  return -1;
}

bool touches_outline(const RectRoom& r, Vec2 size) {
  return r.x0 < 1e-6 || r.y0 < 1e-6 || r.x1 > size.x - 1e-6 || r.y1 > size.y - 1e-6;
}

struct Piece {
  ObjectSpec spec;
  bool wall;
};

std::vector<Piece> furniture_for(const std::string& type, const RectRoom& r) {
  const auto W = [](std::string c, double w, double d, double h) { return Piece{{std::move(c), w, d, h}, true}; };
  const auto F = [](std::string c, double w, double d, double h) { return Piece{{std::move(c), w, d, h}, false}; };
  if (type == "Living Room")
    return {W("sofa", 2.0, 0.9, 0.9), W("tv", 1.2, 0.1, 1.5), F("table", 1.0, 0.6, 0.45), W("bookshelf", 1.2, 0.4, 1.9),
            W("plant", 0.5, 0.5, 1.2), W("lamp", 0.4, 0.4, 1.6)};
  if (type == "Kitchen")
    return {W("refrigerator", 0.7, 0.7, 1.8), W("stove", 0.8, 0.6, 0.9), W("sink", 0.6, 0.5, 0.9),
            F("table", 1.4, 0.8, 0.75), F("chair", 0.45, 0.45, 0.9), F("chair", 0.45, 0.45, 0.9)};
  if (type == "Bedroom")
    return {W("bed", 1.6, 2.0, 0.6), W("wardrobe", 1.6, 0.6, 2.0), W("lamp", 0.4, 0.4, 0.6)};
  if (type == "Bathroom") {
    std::vector<Piece> v{W("toilet", 0.45, 0.7, 0.45), W("sink", 0.5, 0.45, 0.9)};
    if (r.w() * r.h() > 11) v.push_back(W("bathtub", 1.7, 0.75, 0.55));
    v.push_back(W("washing_machine", 0.6, 0.6, 0.9));
    return v;
  }
  if (type == "Office")
    return {W("desk", 1.4, 0.7, 0.75), F("chair", 0.5, 0.5, 0.9), W("bookshelf", 1.2, 0.4, 1.9), W("cabinet", 0.6, 0.5, 1.0)};
  if (type == "Garage") return {W("toolbox", 0.6, 0.35, 0.4), W("bicycle", 1.7, 0.6, 1.0)};
  if (type == "Dining Room")
    return {F("table", 1.8, 1.0, 0.75), F("chair", 0.45, 0.45, 0.9), F("chair", 0.45, 0.45, 0.9), W("plant", 0.5, 0.5, 1.2)};
  if (type == "Laundry Room") return {W("washing_machine", 0.6, 0.6, 0.9), W("cabinet", 0.8, 0.5, 1.0)};
  if (type == "Storage Room") return {W("cabinet", 0.8, 0.5, 1.8), W("crate", 0.8, 0.8, 0.8), W("crate", 0.8, 0.8, 0.8)};
  return {W("plant", 0.5, 0.5, 1.2)};  // Hallway
}

struct Target {
  std::string cls;
  std::vector<std::string> words;
  ObjectSpec spec;
  bool on_wall;
};

const std::vector<Target>& home_targets() {
  static const std::vector<Target> t{
      {"clock", {"clock", "wall clock"}, {"clock", 0.4, 0.1, 1.8}, true},
      {"backpack", {"backpack", "rucksack"}, {"backpack", 0.4, 0.3, 0.5}, false},
      {"laptop", {"laptop", "notebook computer"}, {"laptop", 0.35, 0.25, 0.8}, false},
      {"cup", {"cup", "mug"}, {"cup", 0.12, 0.12, 0.85}, false},
      {"book", {"book"}, {"book", 0.25, 0.2, 0.95}, false},
      {"fire_extinguisher", {"fire extinguisher"}, {"fire_extinguisher", 0.3, 0.3, 0.6}, true},
      {"plant", {"plant", "potted plant"}, {"plant", 0.5, 0.5, 1.2}, false},
  };
  return t;
}

}  // namespace

std::optional<Scenario> draw_home(GeneratorRng& rng) {
  Scenario s;
  s.size = {snap_to(rng.uniform(20, 28), 0.5), snap_to(rng.uniform(14, 20), 0.5)};
  std::vector<Split> splits;
  std::vector<RectRoom> leaves;
  split_rect(rng, {0, 0, s.size.x, s.size.y}, splits, leaves);
  if (leaves.size() < 5) return std::nullopt;

  s.walls.push_back({{{0, 0}, {s.size.x, 0}, {s.size.x, s.size.y}, {0, s.size.y}, {0, 0}}, {}});
  for (const auto& line : door_lines(rng, splits)) emit_wall_line(s, line);

  std::vector<HomeRoom> rooms;
  for (const auto& r : leaves) rooms.push_back({r, "", "", {}});
  for (size_t d = 0; d < s.doors.size(); ++d) {
    const Door& door = s.doors[d];
    const Vec2 m{(door.a.x + door.b.x) / 2, (door.a.y + door.b.y) / 2};
    const bool vertical = std::abs(door.a.x - door.b.x) < 1e-6;
    for (double side : {-0.3, 0.3}) {
      const int k = room_at(rooms, vertical ? Vec2{m.x + side, m.y} : Vec2{m.x, m.y + side});
      if (k >= 0) rooms[k].doors.push_back(d);
    }
  }

  // Room types: the largest is the living room, the smallest the bathroom.
  std::vector<size_t> order(rooms.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return rooms[a].r.w() * rooms[a].r.h() > rooms[b].r.w() * rooms[b].r.h();
  });
  const size_t living = order.front();
  rooms[living].type = "Living Room";
  int garage = -1;
  if (rng.chance(0.65)) {
    std::vector<size_t> cand;
    for (size_t k : order) {
      const RectRoom& r = rooms[k].r;
      if (k != living && rooms[k].doors.size() == 1 && touches_outline(r, s.size) && std::max(r.w(), r.h()) >= 5.6 &&
          std::min(r.w(), r.h()) >= 3.2)
        cand.push_back(k);
    }
    if (!cand.empty()) garage = static_cast<int>(rng.pick(cand)), rooms[garage].type = "Garage";
  }
  rooms[order.back()].type = rooms[order.back()].type.empty() ? "Bathroom" : rooms[order.back()].type;
  std::vector<std::string> pool{"Kitchen", "Bedroom", "Bedroom", "Office", "Dining Room", "Bedroom", "Laundry Room",
                                "Storage Room", "Office"};
  size_t next = 0;
  for (size_t k : order) {
    if (!rooms[k].type.empty()) continue;
    const RectRoom& r = rooms[k].r;
    if (std::max(r.w(), r.h()) / std::min(r.w(), r.h()) > 2.3 && rooms[k].doors.size() >= 2) rooms[k].type = "Hallway";
    else rooms[k].type = next < pool.size() ? pool[next++] : "Bedroom";
  }
  std::map<std::string, int> count, seen;
  for (const auto& r : rooms) ++count[r.type];
  for (auto& r : rooms) {
    const std::string base = slug(r.type);
    r.name = count[r.type] > 1 ? fmt::format("{}_{}", base, ++seen[r.type]) : base;
    s.rooms.push_back({r.name, r.type, r.r.polygon(), {}});
  }
  // Door ids after the rooms they join.
  for (size_t d = 0; d < s.doors.size(); ++d) s.doors[d].id = fmt::format("door_{}", d + 1);
  if (garage >= 0) s.doors[rooms[garage].doors[0]].id = "garage_door";

  // Robots in the living room.
  const RectRoom& lr = rooms[living].r;
  const Vec2 c{snap_to(lr.centre().x + rng.uniform(-0.2, 0.2) * (lr.w() - 3), 0.05),
               snap_to(lr.centre().y + rng.uniform(-0.2, 0.2) * (lr.h() - 3), 0.05)};
  place_robots(s, c, snap_to(rng.uniform(-3.1, 3.1), 0.01));
  Furnisher f(s, rng);
  for (const auto& rb : s.robots) f.keep_clear({rb.x, rb.y}, 0.8);

  // The target: an object class nobody else has, in a room away from the start.
  const Target& target = rng.pick(home_targets());
  std::vector<size_t> far, near;
  for (size_t k = 0; k < rooms.size(); ++k) {
    if (k == living || static_cast<int>(k) == garage) continue;
    bool adjacent = false;
    for (size_t d : rooms[k].doors)
      for (size_t e : rooms[living].doors) adjacent = adjacent || d == e;
    (adjacent ? near : far).push_back(k);
  }
  const size_t target_room = !far.empty() ? rng.pick(far) : (!near.empty() ? rng.pick(near) : living);
  std::optional<size_t> placed = target.on_wall ? f.against_wall(rooms[target_room].r, target.spec, -1, target.cls, 60)
                                                : f.free_standing(rooms[target_room].r, target.spec, 0.4, target.cls, 60);
  if (!placed) return std::nullopt;
  if (target.cls == "clock" && rng.chance(0.5)) s.objects[*placed].shows = rng.pick(std::vector<std::string>{"10:10", "3:45", "7:20"});
  f.keep_clear(s.objects[*placed].position, 0.7);

  // Furniture by room type; pieces that do not fit are left out.
  for (size_t k = 0; k < rooms.size(); ++k) {
    const RectRoom& r = rooms[k].r;
    if (static_cast<int>(k) == garage) {
      const bool along_x = r.w() >= r.h();
      const ObjectSpec car{"car", along_x ? 4.5 : 1.9, along_x ? 1.9 : 4.5, 1.4};
      if (!f.free_standing(r, car, 0.3, "car", 60, 0.0)) return std::nullopt;
    }
    for (const auto& p : furniture_for(rooms[k].type, r)) {
      if (p.spec.cls == target.cls) continue;
      if (p.wall) f.against_wall(r, p.spec);
      else f.free_standing(r, p.spec, 0.5);
    }
  }

  // Closed doors: the garage's, and up to two more.
  if (garage >= 0) s.doors[rooms[garage].doors[0]].state = DoorState::Closed;
  const int extra_closed = rng.uniform_int(0, 2);
  for (int k = 0; k < extra_closed; ++k) s.doors[rng.uniform_int(0, static_cast<int>(s.doors.size()) - 1)].state = DoorState::Closed;
  // A closed door must not shut a robot in at the start.
  for (auto& d : s.doors)
    for (const auto& rb : s.robots)
      if (point_segment_distance({rb.x, rb.y}, d.a, d.b) < 1.0) d.state = DoorState::Open;

  // The mission.
  const std::string what = rng.pick(target.words);
  Mission& m = s.mission;
  m.success.objects = {target.cls};
  const auto room_needs_door = [&](size_t k) {
    if (rooms[k].doors.size() == 1 && s.doors[rooms[k].doors[0]].state == DoorState::Closed)
      m.success.doors_opened.push_back(s.doors[rooms[k].doors[0]].id);
  };
  if (garage >= 0 && rng.chance(0.8)) {
    static const std::vector<std::string> tails{"and check the garage", "and then check the garage",
                                                "and look inside the garage", "and make sure someone checks the garage"};
    m.instruction = fmt::format("{} the {} {}.", search_verb(rng), what, rng.pick(tails));
    m.success.rooms = {rooms[garage].name};
    room_needs_door(static_cast<size_t>(garage));
  } else if (rng.chance(0.5)) {
    std::vector<size_t> unique_rooms;
    for (size_t k = 0; k < rooms.size(); ++k)
      if (count[rooms[k].type] == 1 && k != living && rooms[k].type != "Hallway") unique_rooms.push_back(k);
    if (unique_rooms.empty()) return std::nullopt;
    const size_t k = rng.pick(unique_rooms);
    std::string type = rooms[k].type;
    std::transform(type.begin(), type.end(), type.begin(), [](unsigned char ch) { return std::tolower(ch); });
    m.instruction = fmt::format("{} the {} and check the {}.", search_verb(rng), what, type);
    m.success.rooms = {rooms[k].name};
    room_needs_door(k);
  } else {
    static const std::vector<std::string> ends{".", " somewhere in the house.", ", it should be in one of the rooms."};
    m.instruction = fmt::format("{} the {}{}", search_verb(rng), what, rng.pick(ends));
  }
  m.budget_s = 900 + 50 * rng.uniform_int(0, 12);
  return s;
}

}  // namespace dvlc::sim::gen
