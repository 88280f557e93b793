#pragma once
// A FaultPlan applied to one in-process mission (issue 9): the runner calls
// these hooks at the points where the fault enters (world options, team bus,
// reasoner stack, sensors, the tick loop) and asks for the fault's section of
// the report at the end: what was injected, when it was detected, what was
// lost. Robots not named by the plan are untouched.
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include <nlohmann/json.hpp>

#include "hal/robot_hal.hpp"
#include "onboard/agent/agent.hpp"
#include "onboard/reasoning/reasoner.hpp"
#include "onboard/team/memory_team_link.hpp"
#include "sim_hal/world/scenario.hpp"
#include "sim_hal/world/world.hpp"
#include "tools/runner/fault_plan.hpp"

namespace dvlc::tools {

class VlmFaultReasoner;
class DropoutLidar;
class BlackCamera;

class FaultSession {
 public:
  FaultSession(FaultPlan plan, uint64_t seed);
  ~FaultSession();
  const FaultPlan& plan() const { return plan_; }

  void configure_world(sim::WorldOptions& w) const;
  void configure_bus(onboard::MemoryTeamBus& bus, double base_latency_s) const;
  // The robot's reasoner, under the fault (model faults: validated, with the
  // built-in reasoner as fallback, as a deployed robot's HTTP stack is).
  std::unique_ptr<onboard::Reasoner> wrap_reasoner(int robot, std::unique_ptr<onboard::Reasoner> r,
                                                   const hal::Clock& clock);
  // The robot's HAL with its faulty sensors.
  hal::RobotHal wrap_hal(int robot, hal::RobotHal hal, const hal::Clock& clock);

  // Kill and restart, called before every tick with the sim time.
  struct TeamControl {
    std::function<void(int robot)> kill;     // halt the agent, silence its link
    std::function<void(int robot)> restart;  // a fresh agent, link back up
    // The manipulator's CAN: bus-off (false) or a drive faulting mid-motion
    // (true); false when no robot is on CAN.
    std::function<bool(bool drive)> can_fault;
  };
  void step(double t_s, const TeamControl& control);
  bool down(int robot) const { return down_.count(robot) > 0; }
  // Robots that must not count for "all done" (killed for good).
  bool dead(int robot) const { return dead_.count(robot) > 0; }

  // The report's "fault" section, from the timeline and the agents at the end.
  nlohmann::json report(const nlohmann::json& timeline, const sim::Scenario& sc, const sim::World& world,
                        const std::map<int, const onboard::Agent*>& agents,
                        const onboard::MemoryTeamBus& bus) const;

 private:
  FaultPlan plan_;
  uint64_t seed_;
  std::set<int> down_, dead_;
  double struck_s_ = -1, revived_s_ = -1;
  bool can_injected_ = false;
  std::map<int, VlmFaultReasoner*> vlm_;          // owned by the robots' reasoner stacks
  std::vector<std::unique_ptr<DropoutLidar>> lidars_;
  std::vector<std::unique_ptr<BlackCamera>> cameras_;
};

}  // namespace dvlc::tools
