#pragma once
// A small simulated building with the default team (two drones, one mobile
// manipulator) and real onboard::Agents, for the security tests: forged team
// messages and adversarial model replies. Each robot's reasoner and team link
// are chosen by the test; the world steps at the runner's control rate.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "onboard/agent/agent.hpp"
#include "onboard/daemon/team_config.hpp"
#include "onboard/team/memory_team_link.hpp"
#include "sim_hal/sim_robot.hpp"
#include "sim_hal/world/scenario.hpp"
#include "sim_hal/world/world.hpp"

namespace dvlc::sectest {

// 12 x 8 m: a west room and an east hall joined by a closed door and an
// open passage, a clock in the west room, a cup on a table in the hall.
sim::Scenario small_building();
onboard::TeamConfig default_team();

struct Robot {
  int id = 0;
  bool drone = false;
  std::unique_ptr<sim::SimRobot> sim;
  std::unique_ptr<onboard::Reasoner> reasoner;
  std::unique_ptr<onboard::MemoryTeamLink> raw_link;
  std::unique_ptr<onboard::TeamLink> link;  // what the agent talks through (raw_link if null)
  std::unique_ptr<onboard::Agent> agent;
  std::vector<onboard::AgentEvent> events;
};

struct SecurityWorldOptions {
  // Operating area given to every agent ({} = the building plus 0.5 m).
  std::optional<onboard::Geofence> geofence;
  // Reasoner for robot `id` (default: the built-in reasoner, immediate).
  std::function<std::unique_ptr<onboard::Reasoner>(int id, const hal::Clock&)> reasoner;
  // Wraps robot `id`'s raw link (default: none).
  std::function<std::unique_ptr<onboard::TeamLink>(int id, onboard::MemoryTeamLink&, const hal::Clock&)> wrap_link;
  // Called with each robot before its agent is built: the agent gets what is
  // in robot.sim->hal() afterwards (actuators on CAN, a faulty LiDAR, ...).
  std::function<void(sim::World&, Robot&)> before_agent;
  // Called before every world step (CAN cycles of a manipulator on CAN).
  std::function<void()> before_world_step;
  // The world's physics (door parameters: a sticky latch).
  sim::WorldOptions world;
};

class SecurityWorld {
 public:
  explicit SecurityWorld(SecurityWorldOptions opt = {});
  void start_mission();
  // One control period (0.1 s): world steps, then every agent ticks; `check`
  // runs after each tick.
  void tick(const std::function<void()>& check = {});
  void run_for(double seconds, const std::function<void()>& check = {});
  double time_s() const { return world_->time_s(); }
  const hal::Clock& clock() const { return world_->clock(); }
  onboard::MemoryTeamBus& bus() { return *bus_; }
  sim::World& world() { return *world_; }
  std::vector<Robot>& robots() { return robots_; }
  Robot& robot(int id);
  const sim::Scenario& scenario() const { return scenario_; }
  const onboard::Geofence& geofence() const { return geofence_; }

 private:
  sim::Scenario scenario_;
  onboard::TeamConfig team_;
  onboard::Geofence geofence_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<onboard::MemoryTeamBus> bus_;
  std::vector<Robot> robots_;
  int steps_per_tick_ = 1;
  std::function<void()> before_world_step_;
};

}  // namespace dvlc::sectest
