// The manipulator of the in-process mission on CAN (issue 5, "what must be
// shown"): its Base and Arm go through the CANopen master and the simulated
// CiA 402 drives on the memory bus, and the world moves only from the drives'
// outputs. A short mission where it opens a door that way; the composition's
// bring-up, halt and fault injection on a bare world.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim_hal/world/scenario_loader.hpp"
#include "tools/runner/can_manipulator.hpp"
#include "tools/runner/mission_runner.hpp"

using namespace dvlc;
using namespace dvlc::tools;
using namespace std::chrono_literals;
using nlohmann::json;

namespace {

// A hall with the team, a closed door ahead of the drones, a store behind it
// holding the toolbox: the drones cannot open the door, the manipulator must.
const char* kScenario = R"(name: can_door
size: [11.0, 7.0]
walls:
  - [[0,0],[11,0],[11,7],[0,7],[0,0]]
  - [[6,0],[6,2.9]]
  - [[6,4.0],[6,7]]
doors:
  - {id: store_door, segment: [[6,2.9],[6,4.0]], state: closed}
rooms:
  - {name: hall, type: Living Room, polygon: [[0,0],[6,0],[6,7],[0,7]]}
  - {name: store, type: Garage, polygon: [[6,0],[11,0],[11,7],[6,7]]}
objects:
  - {name: toolbox, class: toolbox, position: [9.5, 5.5], size: [0.6, 0.35], height: 0.4}
  - {name: sofa, class: sofa, position: [1.5, 1.0], size: [2.0, 0.9], height: 0.9}
robots:
  - {id: 0, start: [3.0, 3.0, 0.0]}
  - {id: 1, start: [3.0, 4.2, 0.0]}
  - {id: 2, start: [2.0, 3.5, 0.0]}
mission:
  instruction: "Find the toolbox."
  success:
    objects: [toolbox]
    doors_opened: [store_door]
  budget_s: 400
)";

const std::filesystem::path kDir =
    std::filesystem::temp_directory_path() / ("dvlc_can_mission_" + std::to_string(::getpid()));
// The scenario's folder goes with the process (destroyed before kDir).
struct RemoveAtExit {
  ~RemoveAtExit() {
    std::error_code ec;
    std::filesystem::remove_all(kDir, ec);
  }
} remove_at_exit;

std::string write_scenario() {
  std::filesystem::create_directories(kDir);
  const auto path = kDir / "can_door.yaml";
  std::ofstream(path) << kScenario;
  return path.string();
}

Report run(bool direct) {
  RunOptions o;
  o.scenario = write_scenario();
  o.seed = 1;
  o.pictures = false;
  o.progress = false;
  o.reasoning_latency_s = 1.0;
  o.direct_actuators = direct;
  return run_mission(o);
}

std::string brief(const Report& r) {
  json b = r;
  b.erase("timeline");
  return b.dump(1);
}

// A bare world with the manipulator alone, on CAN.
struct Bench {
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::SimRobot> robot;
  std::unique_ptr<CanManipulator> can;
  explicit Bench() {
    auto r = sim::load_scenario_text(kScenario, "can_door.yaml");
    EXPECT_TRUE(r.ok()) << r.error_text();
    world = std::make_unique<sim::World>(r.scenario);
    robot = sim::SimRobot::create(*world, sim::SimRobotConfig::for_type(2, sim::BodyType::MobileManipulator));
    auto a = CanManipulator::attach(*world, *robot);
    EXPECT_TRUE(a.manipulator) << a.status.message;
    can = std::move(a.manipulator);
  }
  void run_for(hal::Duration d) {
    const hal::Time until = world->now() + d;
    while (world->now() < until) {
      can->step();
      world->step();
    }
  }
};

}  // namespace

TEST(CanMission, ManipulatorOpensTheDoorThroughTheCanDrives) {
  const Report r = run(false);
  EXPECT_EQ(r["actuators"], "can");
  bool opened_by_2 = false;
  for (const auto& d : r["doors_opened"]) opened_by_2 = opened_by_2 || (d["door"] == "store_door" && d["by"] == 2);
  EXPECT_TRUE(opened_by_2) << brief(r);
  EXPECT_TRUE(r["success"].get<bool>()) << brief(r);
  ASSERT_TRUE(r["can"].contains("2")) << brief(r);
  const json& c = r["can"]["2"];
  EXPECT_GT(c["frames_sent"].get<uint64_t>(), 1000u) << c.dump(1);
  EXPECT_GT(c["frames_received"].get<uint64_t>(), 1000u);
  EXPECT_GT(c["drives"]["frames_sent"].get<uint64_t>(), 1000u);
  EXPECT_GT(c["drives"]["rpdo_received"].get<uint64_t>(), 1000u);
  EXPECT_EQ(c["errors"].get<uint64_t>(), 0u);
  // The drives ran all mission long on the master's heartbeat and commands.
  EXPECT_EQ(c["drives"]["heartbeat_timeouts"].get<uint64_t>(), 0u) << c.dump(1);
  EXPECT_EQ(c["drives"]["command_timeouts"].get<uint64_t>(), 0u);
  EXPECT_EQ(c["master"]["nodes_lost"].get<uint64_t>(), 0u);
  EXPECT_GT(c["arm"]["commands"].get<uint64_t>(), 10u);
  EXPECT_EQ(c["arm"]["refused"].get<uint64_t>(), 0u);
  EXPECT_GT(c["base"]["commands"].get<uint64_t>(), 100u);
  EXPECT_TRUE(c["at_rest_after_halt"].get<bool>());
  EXPECT_LT(c["enabled_at_s"].get<double>(), 2.0);
}

TEST(CanManipulator, CommandsReachTheWorldOnlyThroughTheDrives) {
  Bench b;
  ASSERT_TRUE(b.can);
  hal::RobotHal& h = b.robot->hal();
  EXPECT_NE(dynamic_cast<drivers::CanBase*>(h.base), nullptr) << "hal base is not the CAN base";
  EXPECT_NE(dynamic_cast<drivers::CanArm*>(h.arm), nullptr);
  ASSERT_TRUE(bring_up(*b.world, {b.can.get()}));
  EXPECT_TRUE(b.can->ready());
  const hal::Pose p0 = b.robot->body().pose();
  const hal::JointVector q0 = b.robot->ground()->arm()->joints();
  hal::JointVector q = q0;
  q[1] += 0.4;
  q[2] -= 0.3;
  ASSERT_TRUE(h.arm->command_joints(q));
  h.base->command(0.4, 0.0);
  b.run_for(2s);
  const auto qw = b.robot->ground()->arm()->joints();
  EXPECT_NEAR(qw[1], q[1], 0.01);
  EXPECT_NEAR(qw[2], q[2], 0.01);
  EXPECT_NEAR(h.arm->joints()[1], q[1], 0.01) << "the master reads the joint back";
  const double moved = b.robot->body().pose().x - p0.x;
  EXPECT_GT(moved, 0.5);
  EXPECT_NEAR(b.robot->ground()->speed(), 0.4, 0.02);
  // The body follows the wheels the drives report, nothing else.
  EXPECT_NEAR(b.can->drive(CanDrive::LeftWheel).output_velocity() * 0.1, b.robot->ground()->speed(), 0.02);
  // Halt: quick stop, every drive at rest, the heartbeat alive throughout.
  h.base->stop();
  b.run_for(1s);
  EXPECT_NEAR(b.robot->ground()->speed(), 0.0, 1e-6);
  EXPECT_TRUE(b.can->halt());
  const json s = b.can->stats();
  EXPECT_EQ(s["drives"]["heartbeat_timeouts"].get<uint64_t>(), 0u) << s.dump(1);
  EXPECT_EQ(s["drives"]["command_timeouts"].get<uint64_t>(), 0u);
}

TEST(CanManipulator, BusOffStopsTheWheelsAndTheMasterReportsAFault) {
  Bench b;
  ASSERT_TRUE(b.can);
  ASSERT_TRUE(bring_up(*b.world, {b.can.get()}));
  hal::Base& base = *b.robot->hal().base;
  base.command(0.6, 0.0);
  b.run_for(1500ms);
  ASSERT_GT(b.robot->ground()->speed(), 0.5);
  const double t_off = b.world->time_s();
  b.can->set_bus_off(true);
  double stopped_at = -1;
  for (int i = 0; i < 100 && stopped_at < 0; ++i) {
    base.command(0.6, 0.0);  // the agent keeps commanding: nothing gets through
    b.run_for(20ms);
    if (std::abs(b.can->drive(CanDrive::LeftWheel).output_velocity()) < 1e-6 &&
        std::abs(b.can->drive(CanDrive::RightWheel).output_velocity()) < 1e-6)
      stopped_at = b.world->time_s();
  }
  ASSERT_GT(stopped_at, 0) << b.can->status();
  EXPECT_LT(stopped_at - t_off, 0.4) << "drives quick-stop on the missing heartbeat (300 ms) and ramp down";
  // Lost drives (350 ms), or a re-enable that cannot finish (1 s): a fault.
  b.run_for(1500ms);
  EXPECT_EQ(base.state(), hal::ActuatorState::Fault) << b.can->status();
  EXPECT_NEAR(b.robot->ground()->speed(), 0.0, 1e-6);
  const json s = b.can->stats();
  EXPECT_GT(s["errors"].get<uint64_t>(), 0u);
  EXPECT_GE(s["bus_off_count"].get<uint64_t>(), 1u);
  EXPECT_GE(s["drives"]["heartbeat_timeouts"].get<uint64_t>(), 2u);
  // Recovered bus: the next command re-enables and the wheels turn again.
  b.can->set_bus_off(false);
  for (int i = 0; i < 150; ++i) {
    base.command(0.3, 0.0);
    b.run_for(20ms);
  }
  EXPECT_NEAR(b.robot->ground()->speed(), 0.3, 0.05) << b.can->status();
}

TEST(CanManipulator, DriveFaultMidMotionStopsTheJointAndFaultsTheArm) {
  Bench b;
  ASSERT_TRUE(b.can);
  ASSERT_TRUE(bring_up(*b.world, {b.can.get()}));
  hal::Arm& arm = *b.robot->hal().arm;
  b.can->inject_drive_fault_when_moving(CanDrive::Joint2, CanManipulator::kDefaultFaultCode, /*permanent=*/true,
                                        /*min_speed=*/0.5);
  hal::JointVector q = b.robot->ground()->arm()->joints();
  const double start = q[1];
  q[1] += 1.0;
  ASSERT_TRUE(arm.command_joints(q));
  b.run_for(3s);
  ASSERT_TRUE(b.can->fault_fired_at()) << b.can->status();
  const double at_fault = b.robot->ground()->arm()->joints()[1];  // where it came to rest
  EXPECT_GT(at_fault, start + 0.01) << "the fault fired mid-motion, after the joint moved";
  EXPECT_LT(at_fault, q[1] - 0.3) << "the joint stopped short of its target";
  EXPECT_NEAR(b.can->drive(CanDrive::Joint2).output_velocity(), 0.0, 1e-9);
  EXPECT_EQ(arm.state(), hal::ActuatorState::Fault) << b.can->status();
  // Permanent: a new command (fault reset) does not bring it back.
  EXPECT_FALSE(arm.command_joints(q));
  b.run_for(2s);
  EXPECT_NEAR(b.robot->ground()->arm()->joints()[1], at_fault, 1e-3);
  EXPECT_GE(b.can->stats()["master"]["emcy_received"].get<uint64_t>(), 1u);
}
