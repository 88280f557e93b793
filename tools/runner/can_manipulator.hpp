#pragma once
// The mobile manipulator of the in-process mission on CAN: the master side
// (drivers::CanActuators: CanopenMaster, CanBase, CanArm) and the device side
// (sim::SimCanDrives: eight simulated CiA 402 drives) on one memory bus, and
// the world body moved from the drives' outputs. attach() swaps the robot's
// hal::Base / hal::Arm for CanBase / CanArm, so the agent's commands go over
// CAN and nothing in onboard/ knows. It lives in tools/ because it joins the
// master (drivers/arm, drivers/base) and the world (sim_hal), which never see
// each other.
//
//   auto can = CanManipulator::attach(world, *robot);   // before the agent is built
//   bring_up(world, {can.manipulator.get()});           // NMT start, CiA 402 enable
//   loop: can->step(); world.step(); agent.tick();      // step() before every world step
//   agent.halt(); can->halt();                          // quick stop, drives at rest
//
// Each world step (20 ms) runs kCanCycle-long CAN cycles: master poll (RPDOs,
// heartbeat, SDO), drives step (motor model, TPDOs). Master and drives share
// a clock that equals the world's at every world step, so the heartbeat
// (300 ms) and command (250 ms) timeouts never trip in normal running.
//
// Fault injection (for `dvlc faults`), callable at any time after attach():
//   set_bus_off(true)          the whole bus goes bus-off: every send fails, nothing
//                              is delivered; the drives quick-stop on the missing
//                              master heartbeat, the master declares them lost
//                              (CanBase/CanArm report Fault). set_bus_off(false)
//                              recovers the bus; the next command re-enables.
//   inject_drive_fault(d)      drive d sends an EMCY and enters CiA 402 Fault now
//                              (its motor ramps down at the quick-stop rate).
//   inject_drive_fault_when_moving(d)   the same, armed: it fires at the first CAN
//                              cycle where drive d turns faster than min_speed
//                              (rad/s at the output; a drive that faults mid-motion).
//   With permanent = true the drive also refuses to enable again (a fault reset
//   does not bring it back); otherwise the master's fault reset recovers it.
//   fault_fired_at() tells when an armed fault fired.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivers/arm/can_actuators.hpp"
#include "drivers/can/setup_status.hpp"
#include "hal/manual_clock.hpp"
#include "sim_hal/devices/sim_can_drives.hpp"
#include "sim_hal/sim_robot.hpp"
#include "sim_hal/world/world.hpp"

namespace dvlc::tools {

using namespace std::chrono_literals;

// The eight drives of the manipulator, in bus order.
enum class CanDrive { LeftWheel, RightWheel, Joint1, Joint2, Joint3, Joint4, Joint5, Joint6 };
constexpr int kCanDrives = 8;
// "left_wheel", "right_wheel", "joint1".."joint6".
const char* to_string(CanDrive d);
std::optional<CanDrive> parse_can_drive(const std::string& name);

class CanManipulator {
 public:
  static constexpr hal::Duration kCanCycle = 5ms;         // master poll and drive step
  static constexpr hal::Duration kBringUpTimeout = 5s;    // sim time for configure + enable
  static constexpr hal::Duration kHaltSettle = 200ms;     // below the drives' command timeout
  static constexpr double kMovingThreshold = 0.2;         // rad/s at the output: "moving"
  static constexpr uint16_t kDefaultFaultCode = 0x2310;   // EMCY: output current too high

  struct Opened {
    std::unique_ptr<CanManipulator> manipulator;  // null on failure
    drivers::SetupStatus status;
  };
  // `robot` must be a mobile manipulator (ground body with an arm) in
  // `world`; both must outlive the result. bus_name "" = a unique
  // "memory:can-robot<ID>-<N>" for this process.
  static Opened attach(sim::World& world, sim::SimRobot& robot, std::string bus_name = "");
  ~CanManipulator();

  // Before every world.step(): one world dt of CAN cycles, then the body's
  // wheels and joints are set from the drives' outputs.
  void step();
  // Every drive in operation-enabled (and its master side too).
  bool ready();
  // Quick stop of every drive, and CAN cycles (without advancing the world)
  // until every output is at rest or kHaltSettle passed. True when at rest.
  bool halt();

  // Fault injection (see the header comment).
  void set_bus_off(bool off);
  void inject_drive_fault(CanDrive d, uint16_t emcy_code = kDefaultFaultCode, bool permanent = false);
  void inject_drive_fault_when_moving(CanDrive d, uint16_t emcy_code = kDefaultFaultCode, bool permanent = false,
                                      double min_speed = kMovingThreshold);
  std::optional<double> fault_fired_at() const { return fault_fired_s_; }

  // Counters for report.json's "can": frames sent/received/errors on the
  // master's and the drives' memberships, master, drive and timeout counters.
  nlohmann::json stats();
  std::string status() const;
  const std::string& bus_uri() const { return uri_; }
  std::optional<double> enabled_at() const { return enabled_s_; }
  drivers::CanActuators& actuators() { return *act_; }
  sim::SimCanDrives& drives() { return *sim_; }
  sim::SimCia402Drive& drive(CanDrive d);

 private:
  CanManipulator(sim::World& world, sim::SimRobot& robot) : world_(world), robot_(robot) {}
  void cycle(hal::Time t);
  void apply_outputs(double wheel_left, double wheel_right);
  bool at_rest() const;

  sim::World& world_;
  sim::SimRobot& robot_;
  hal::ManualClock clock_;  // the CAN side's clock: the world's, plus the cycle offset
  std::string uri_;
  drivers::canopen::CanConfig cfg_;
  std::unique_ptr<sim::SimCanDrives> sim_;      // device side (created first: it must hear the first NMT)
  std::unique_ptr<drivers::CanActuators> act_;  // master side
  hal::Base* direct_base_ = nullptr;            // what attach() replaced, for the record
  hal::Arm* direct_arm_ = nullptr;
  std::optional<double> enabled_s_;
  struct Armed {
    CanDrive drive;
    uint16_t code;
    bool permanent;
    double min_speed;
  };
  std::optional<Armed> armed_;
  std::optional<double> fault_fired_s_;
  bool halted_ = false, rest_after_halt_ = false;
};

// Steps the world, with every manipulator's CAN, until all drives are
// enabled; fails (with each drive's status) when `timeout` of sim time passes.
drivers::SetupStatus bring_up(sim::World& world, const std::vector<CanManipulator*>& all,
                              hal::Duration timeout = CanManipulator::kBringUpTimeout);

}  // namespace dvlc::tools
