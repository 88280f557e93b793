#pragma once
// The scenario file of DESIGN.md, as data. Field names follow the YAML
// contract one to one; `line` fields remember where each element was written
// so that later checks can name the place in the file.
#include <optional>
#include <string>
#include <vector>

#include "hal/types.hpp"

namespace dvlc::sim {

using hal::Vec2;

constexpr double kWallThickness = 0.15;  // metres, every wall
constexpr double kWallHeight = 2.6;      // metres, walls are full height

struct SourceRef {
  int line = 0;  // 1-based; 0 when the element was made in code
};

struct Wall {
  std::vector<Vec2> points;  // polyline
  SourceRef src;
};

enum class DoorState { Closed, Open };

struct Door {
  std::string id;
  Vec2 a, b;  // the doorway segment
  DoorState state = DoorState::Closed;
  SourceRef src;
};

struct Room {
  std::string name;
  std::string type;  // Living Room, Garage, Toilet, ... (free text, matched case-insensitively)
  std::vector<Vec2> polygon;
  SourceRef src;
};

struct Object {
  std::string name;
  std::string cls;     // a class of the object vocabulary
  Vec2 position;       // centre of the footprint
  Vec2 size{0.5, 0.5}; // footprint: x extent, y extent (before yaw)
  double height = 0.5; // top of the object above the floor
  double yaw = 0;      // optional, radians
  std::string color;   // optional attribute ("red"), for appearance tasks
  std::string shows;   // optional attribute (a clock's "10:10", drawn as hands), for reading tasks
  SourceRef src;
};

struct RobotStart {
  int id = 0;
  double x = 0, y = 0, yaw = 0;
  SourceRef src;
};

struct Success {
  std::vector<std::string> objects;       // object names
  std::vector<std::string> rooms;         // room names
  std::vector<std::string> doors_opened;  // door ids
  std::vector<std::string> picked;        // object names a manipulator must pick up (optional)
  std::vector<std::string> report_time;   // clock names whose shown time must be reported (optional)
};

struct Mission {
  std::string instruction;
  Success success;
  double budget_s = 900;
};

struct Scenario {
  std::string name;
  std::string file;  // where it was loaded from ("" when made in code)
  Vec2 size;
  std::vector<Wall> walls;
  std::vector<Door> doors;
  std::vector<Room> rooms;
  std::vector<Object> objects;
  std::vector<RobotStart> robots;
  Mission mission;

  const Door* find_door(const std::string& id) const;
  const Room* find_room(const std::string& name) const;
  const Object* find_object(const std::string& name) const;
};

}  // namespace dvlc::sim
