#pragma once
// Hand-made scenarios for the sim sensor and body tests.
#include "sim_hal/world/scenario.hpp"

namespace dvlc::sim::test {

// A 10 x 6 m box room, no doors.
inline Scenario box_room() {
  Scenario s;
  s.name = "box";
  s.size = {10, 6};
  s.walls.push_back({{{0, 0}, {10, 0}, {10, 6}, {0, 6}, {0, 0}}, {}});
  s.rooms.push_back({"hall", "Living Room", {{0, 0}, {10, 0}, {10, 6}, {0, 6}}, {}});
  s.robots.push_back({0, 2, 3, 0, {}});
  return s;
}

// Two rooms split by a wall at x = 5 with a 1 m door from (5, 2.5) to (5, 3.5).
inline Scenario two_rooms(DoorState state = DoorState::Closed) {
  Scenario s;
  s.name = "two_rooms";
  s.size = {10, 6};
  s.walls.push_back({{{0, 0}, {10, 0}, {10, 6}, {0, 6}, {0, 0}}, {}});
  s.walls.push_back({{{5, 0}, {5, 2.5}}, {}});
  s.walls.push_back({{{5, 3.5}, {5, 6}}, {}});
  s.doors.push_back({"mid_door", {5, 2.5}, {5, 3.5}, state, {}});
  s.rooms.push_back({"west", "Living Room", {{0, 0}, {5, 0}, {5, 6}, {0, 6}}, {}});
  s.rooms.push_back({"east", "Garage", {{5, 0}, {10, 0}, {10, 6}, {5, 6}}, {}});
  s.robots.push_back({0, 2, 3, 0, {}});
  s.robots.push_back({1, 3, 3, 0, {}});
  return s;
}

inline Object make_object(std::string name, std::string cls, Vec2 pos, Vec2 size, double height) {
  Object o;
  o.name = std::move(name);
  o.cls = std::move(cls);
  o.position = pos;
  o.size = size;
  o.height = height;
  return o;
}

}  // namespace dvlc::sim::test
