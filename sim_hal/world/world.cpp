#include "sim_hal/world/world.hpp"

#include <cctype>
#include <cmath>
#include <map>

#include "hal/object_vocabulary.hpp"

namespace dvlc::sim {

namespace {
constexpr double kJambWidth = 0.05;
double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }
}  // namespace

const char* to_string(BodyType t) { return t == BodyType::Drone ? "drone" : "mobile_manipulator"; }

std::string WorldEvent::describe() const {
  char buf[256];
  if (kind == Kind::DoorOpened)
    std::snprintf(buf, sizeof buf, "t=%.2fs door %s opened by robot %d", hal::to_seconds(t), door.c_str(), robot);
  else if (kind == Kind::Picked)
    std::snprintf(buf, sizeof buf, "t=%.2fs object %s picked up by robot %d", hal::to_seconds(t), what.c_str(), robot);
  else
    std::snprintf(buf, sizeof buf, "t=%.2fs robot %d collided with %s at (%.2f, %.2f)", hal::to_seconds(t), robot,
                  what.c_str(), where.x, where.y);
  return buf;
}

bool point_in_polygon(Vec2 p, const std::vector<Vec2>& poly) {
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 &a = poly[i], &b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

World::World(Scenario scenario, WorldOptions options) : scenario_(std::move(scenario)), options_(options) {
  for (size_t i = 0; i < scenario_.doors.size(); ++i)
    doors_.emplace_back(scenario_.doors[i], static_cast<int>(i), options_.door);
  place_open_leaves();
  build_obstacles();
}

// A door open in the scenario stands open on the side where its leaf is
// clear of walls and objects, into a room rather than a corridor when both are.
void World::place_open_leaves() {
  ObstacleMap probe;
  for (const auto& w : scenario_.walls)
    for (size_t i = 0; i + 1 < w.points.size(); ++i) {
      Primitive p;
      p.box = Box2::around_segment(w.points[i], w.points[i + 1], kWallThickness / 2);
      p.z1 = static_cast<float>(kWallHeight);
      probe.add(p);
    }
  for (const auto& o : scenario_.objects) {
    Primitive p;
    p.kind = kPrimObject;
    p.box = Box2::from_centre(o.position, o.yaw, o.size.x, o.size.y);
    p.z1 = static_cast<float>(kWallHeight);
    probe.add(p);
  }
  probe.finalize();
  auto is_corridor = [](const Room* r) {
    if (!r) return false;
    std::string t = r->type;
    for (auto& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return t.find("corridor") != std::string::npos || t.find("hall") != std::string::npos;
  };
  for (auto& d : doors_) {
    if (d.phase() != DoorPhase::Open) continue;
    int best = 1;
    double best_cost = 1e9;
    for (int side : {1, -1}) {
      double cost = 0;
      const Vec2 a = d.hinge(), n{d.normal().x * side, d.normal().y * side};
      for (double s = 0.15; s <= d.width(); s += 0.1)
        if (probe.first_overlap({a.x + n.x * s, a.y + n.y * s}, 0.03, 0, 2, kMaskSolid)) cost += 10;
      const Vec2 mid{(d.hinge().x + d.latch().x) / 2 + n.x * 0.5, (d.hinge().y + d.latch().y) / 2 + n.y * 0.5};
      if (is_corridor(room_at(mid))) cost += 1;
      if (cost < best_cost) {
        best_cost = cost;
        best = side;
      }
    }
    d.set_swing_side(best);
  }
}

void World::build_obstacles() {
  auto near_door_end = [&](Vec2 p) {
    for (const auto& d : scenario_.doors)
      if (dist(p, d.a) < 0.02 || dist(p, d.b) < 0.02) return true;
    return false;
  };
  const double ht = kWallThickness / 2;
  int seg = 0;
  for (const auto& w : scenario_.walls) {
    for (size_t i = 0; i + 1 < w.points.size(); ++i) {
      const Vec2 a = w.points[i], b = w.points[i + 1];
      if (dist(a, b) < 1e-6) continue;
      Primitive p;
      p.box = Box2::around_segment(a, b, ht, near_door_end(a) ? 0 : ht, near_door_end(b) ? 0 : ht);
      p.z0 = 0;
      p.z1 = static_cast<float>(kWallHeight);
      p.kind = kPrimWall;
      p.index = seg;
      p.instance = kWallIdBase + seg;
      obstacles_.add(p);
      ++seg;
    }
  }
  for (size_t i = 0; i < doors_.size(); ++i) {
    const DoorModel& d = doors_[i];
    Primitive p;
    p.kind = kPrimDoorPanel;
    p.index = static_cast<int>(i);
    p.instance = kDoorIdBase + static_cast<uint32_t>(i);
    p.box = d.panel_box();
    p.z0 = 0;
    p.z1 = static_cast<float>(options_.door.door_height);
    door_panel_prim_.push_back(obstacles_.add(p, d.swing_region()));
    // Frame: two jambs inside the doorway and the lintel above it.
    const Vec2 a = d.hinge(), b = d.latch(), u = d.axis();
    Primitive f = p;
    f.kind = kPrimDoorFrame;
    f.sub = 0;
    f.box = Box2::around_segment(a, {a.x + u.x * kJambWidth, a.y + u.y * kJambWidth}, ht);
    obstacles_.add(f);
    f.sub = 1;
    f.box = Box2::around_segment({b.x - u.x * kJambWidth, b.y - u.y * kJambWidth}, b, ht);
    obstacles_.add(f);
    f.sub = 2;
    f.box = Box2::around_segment(a, b, ht);
    f.z0 = static_cast<float>(options_.door.door_height);
    f.z1 = static_cast<float>(kWallHeight);
    obstacles_.add(f);
  }
  for (size_t i = 0; i < scenario_.objects.size(); ++i) {
    const Object& o = scenario_.objects[i];
    const hal::ObjectClass* cls = hal::find_object_class(o.cls);
    Primitive p;
    p.kind = kPrimObject;
    p.index = static_cast<int>(i);
    p.instance = kObjectIdBase + static_cast<uint32_t>(i);
    p.box = Box2::from_centre(o.position, o.yaw, std::max(o.size.x, 0.02), std::max(o.size.y, 0.02));
    const bool mounted = cls && cls->mounted;
    p.z1 = static_cast<float>(o.height);
    p.z0 = mounted ? static_cast<float>(std::max(0.0, o.height - cls->extent)) : 0.0f;
    obstacles_.add(p);
  }
  obstacles_.finalize();
}

void World::step() {
  const double dt = hal::to_seconds(options_.dt);
  for (auto& b : bodies_) b->step(dt, *this);
  clock_.advance(options_.dt);
  ++stats_.steps;
  for (auto& b : bodies_) {
    const auto ee = b->end_effector();
    if (!ee) continue;
    for (auto& d : doors_) {
      if (d.phase() != DoorPhase::Closed) continue;
      if (dist({ee->x, ee->y}, d.hinge()) > d.width() + 1.0) continue;
      if (d.observe_end_effector(b->robot_id(), *ee)) {
        const Vec3 h = d.handle_point(d.swing_side());
        events_.push_back({WorldEvent::Kind::DoorOpened, now(), b->robot_id(), d.id(), {h.x, h.y}, "door"});
        ++stats_.doors_opened;
      }
    }
  }
  for (size_t i = 0; i < doors_.size(); ++i)
    if (doors_[i].step(dt)) obstacles_.update_box(door_panel_prim_[i], doors_[i].panel_box());
  check_picks();
}

void World::check_picks() {
  constexpr double kGraspMargin = 0.06;  // m around an item's box the fingers still close on it
  picked_.resize(scenario_.objects.size(), false);
  for (auto& b : bodies_) {
    const bool closed = b->gripper_closed();
    bool& was = gripper_was_closed_[b->robot_id()];
    const bool closing = closed && !was;
    was = closed;
    const auto ee = b->end_effector();
    if (!closing || !ee) continue;
    int best = -1;
    double best_d = 1e9;
    for (size_t i = 0; i < scenario_.objects.size(); ++i) {
      const Object& o = scenario_.objects[i];
      const hal::ObjectClass* cls = hal::find_object_class(o.cls);
      if (picked_[i] || !cls || cls->kind != hal::ObjectKind::Item) continue;
      const double z0 = cls->mounted ? std::max(0.0, o.height - cls->extent) : 0.0;
      if (ee->z < z0 - kGraspMargin || ee->z > o.height + kGraspMargin) continue;
      // The end effector in the item's frame.
      const double c = std::cos(o.yaw), s = std::sin(o.yaw), dx = ee->x - o.position.x, dy = ee->y - o.position.y;
      const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
      if (std::abs(lx) > o.size.x / 2 + kGraspMargin || std::abs(ly) > o.size.y / 2 + kGraspMargin) continue;
      const double d = std::hypot(dx, dy);
      if (d < best_d) best_d = d, best = static_cast<int>(i);
    }
    if (best < 0) continue;
    picked_[best] = true;
    const Object& o = scenario_.objects[best];
    events_.push_back({WorldEvent::Kind::Picked, now(), b->robot_id(), "", o.position, o.name});
  }
}

void World::run_for(hal::Duration d) {
  const hal::Time end = now() + d;
  while (now() < end) step();
}

Body& World::add_body(std::unique_ptr<Body> body) {
  bodies_.push_back(std::move(body));
  return *bodies_.back();
}

Body* World::find_body(int robot_id) {
  for (auto& b : bodies_)
    if (b->robot_id() == robot_id) return b.get();
  return nullptr;
}

const DoorModel* World::find_door(const std::string& id) const {
  for (const auto& d : doors_)
    if (d.id() == id) return &d;
  return nullptr;
}

bool World::open_door(const std::string& id, int robot, int side) {
  for (auto& d : doors_) {
    if (d.id() != id || d.phase() != DoorPhase::Closed) continue;
    d.open(side);
    const Vec3 h = d.handle_point(d.swing_side());
    events_.push_back({WorldEvent::Kind::DoorOpened, now(), robot, d.id(), {h.x, h.y}, "door"});
    ++stats_.doors_opened;
    return true;
  }
  return false;
}

std::string World::describe_primitive(int prim) const {
  if (prim < 0 || prim >= static_cast<int>(obstacles_.prims().size())) return "nothing";
  return instance_name(obstacles_.prim(prim).instance);
}

std::string World::instance_name(uint32_t id) const {
  if (id == 0) return "floor";
  if (id >= kObjectIdBase) {
    const size_t i = id - kObjectIdBase;
    return i < scenario_.objects.size() ? "object " + scenario_.objects[i].name : "object ?";
  }
  if (id >= kDoorIdBase) {
    const size_t i = id - kDoorIdBase;
    return i < doors_.size() ? "door " + doors_[i].id() : "door ?";
  }
  return "wall " + std::to_string(id - kWallIdBase);
}

void World::record_collision(int robot, Vec2 where, int prim) {
  ++stats_.collisions;
  // One event per contact: a body pressing on for several steps logs once.
  auto it = last_contact_.find(robot);
  const bool continuing = it != last_contact_.end() && now() - it->second <= options_.dt * 2;
  last_contact_[robot] = now();
  if (continuing) return;
  events_.push_back({WorldEvent::Kind::Collision, now(), robot, "", where, describe_primitive(prim)});
}

const Room* World::room_at(Vec2 p) const {
  for (const auto& r : scenario_.rooms)
    if (point_in_polygon(p, r.polygon)) return &r;
  return nullptr;
}

}  // namespace dvlc::sim
