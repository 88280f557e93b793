#pragma once
// The simulated world at run time: the scenario, the doors' states, the
// bodies, the obstacles for rays and collisions, the sim clock and an event
// log. step() advances everything by one fixed dt; nothing here reads a wall
// clock, so a run is as fast as the CPU allows and repeatable for a seed.
//
//   World world(scenario);                     // doors as the scenario says
//   auto& drone = world.add_body(std::make_unique<DroneBody>(0, start));
//   drone_cast.command(...); world.run_for(1s);
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hal/manual_clock.hpp"
#include "sim_hal/world/body.hpp"
#include "sim_hal/world/door_model.hpp"
#include "sim_hal/world/obstacle_map.hpp"
#include "sim_hal/world/scenario.hpp"

namespace dvlc::sim {

using namespace std::chrono_literals;

struct WorldOptions {
  hal::Duration dt = 20ms;  // fixed step
  uint64_t seed = 1;        // sensors derive their noise streams from it
  DoorParams door;
};

struct WorldEvent {
  enum class Kind { DoorOpened, Collision, Picked };
  Kind kind = Kind::Collision;
  hal::Time t{0};
  int robot = -1;
  std::string door;   // DoorOpened: door id
  Vec2 where;         // Collision: body centre at the stop; DoorOpened: handle
  std::string what;   // Collision: what was hit ("wall 3", "door garage_door", "object sofa"); Picked: object name
  std::string describe() const;
};

struct WorldStats {
  uint64_t steps = 0;
  int doors_opened = 0;
  int collisions = 0;
};

class World {
 public:
  explicit World(Scenario scenario, WorldOptions options = {});
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const Scenario& scenario() const { return scenario_; }
  const WorldOptions& options() const { return options_; }
  const hal::Clock& clock() const { return clock_; }
  hal::Time now() const { return clock_.now(); }
  double time_s() const { return hal::to_seconds(clock_.now()); }
  hal::Duration dt() const { return options_.dt; }
  uint64_t seed() const { return options_.seed; }

  // One fixed step: bodies move, arms operate doors, doors swing, time advances.
  void step();
  // Steps until at least `d` of sim time has passed.
  void run_for(hal::Duration d);

  Body& add_body(std::unique_ptr<Body> body);
  Body* find_body(int robot_id);
  const std::vector<std::unique_ptr<Body>>& bodies() const { return bodies_; }

  const std::vector<DoorModel>& doors() const { return doors_; }
  const DoorModel* find_door(const std::string& id) const;
  // Scripted opening (tests, oracle); records the event for `robot`.
  bool open_door(const std::string& id, int robot, int side = 1);

  // The pick rule: a gripper closing with its end effector at a small item
  // (ObjectKind::Item) picks it up; each item is picked once.
  bool picked(size_t object_index) const { return object_index < picked_.size() && picked_[object_index]; }

  // Obstacles for rays and collisions; version() changes when a door moves.
  const ObstacleMap& obstacles() const { return obstacles_; }
  // First solid primitive a vertical cylinder overlaps, or nullopt.
  std::optional<int> collides(Vec2 centre, double radius, double z0, double z1) const {
    return obstacles_.first_overlap(centre, radius, z0, z1, kMaskSolid);
  }
  std::string describe_primitive(int prim) const;
  // Called by bodies when they stop against an obstacle.
  void record_collision(int robot, Vec2 where, int prim);

  const std::vector<WorldEvent>& events() const { return events_; }
  const WorldStats& stats() const { return stats_; }
  // Room containing a point, or nullptr.
  const Room* room_at(Vec2 p) const;
  // Instance id of a primitive's owner, and a readable name for an id.
  std::string instance_name(uint32_t id) const;

 private:
  void build_obstacles();
  void place_open_leaves();
  void check_picks();

  Scenario scenario_;
  WorldOptions options_;
  hal::ManualClock clock_;
  std::vector<DoorModel> doors_;
  std::vector<int> door_panel_prim_;
  std::vector<std::unique_ptr<Body>> bodies_;
  ObstacleMap obstacles_;
  std::vector<WorldEvent> events_;
  std::map<int, hal::Time> last_contact_;
  std::map<int, bool> gripper_was_closed_;
  std::vector<bool> picked_;
  WorldStats stats_;
};

// Point-in-polygon (even-odd), for rooms.
bool point_in_polygon(Vec2 p, const std::vector<Vec2>& poly);

}  // namespace dvlc::sim
