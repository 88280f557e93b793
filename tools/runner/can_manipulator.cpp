#include "tools/runner/can_manipulator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "drivers/arm/can_arm.hpp"
#include "drivers/can/memory_can_bus.hpp"

namespace dvlc::tools {

namespace co = drivers::canopen;
using nlohmann::json;

namespace {

constexpr const char* kDriveNames[kCanDrives] = {"left_wheel", "right_wheel", "joint1", "joint2",
                                                 "joint3",     "joint4",      "joint5", "joint6"};

// The master's view of the robot's actuators, matched to the world body: the
// base's speed limits are the body's, and the wheel ramps are no steeper than
// the body can follow (linear and yaw acceleration), so in normal running the
// body moves exactly as the drives report. A quick stop keeps the drives'
// steep ramp (the body then stops as fast as it can). The arm's joints move at
// the model's velocity limits.
co::CanConfig manipulator_config(const sim::SimRobot& robot, const sim::DiffDriveBody& body, std::string uri) {
  co::CanConfig c;
  c.bus_uri = std::move(uri);
  co::BaseConfig b = co::BaseConfig::defaults();
  const auto& p = body.params();
  b.max_speed = p.max_speed;
  b.max_yaw_rate = p.max_yaw_rate;
  const double r = b.wheel_radius, half = b.track_width / 2.0;
  const double wheel_accel = std::min(p.max_accel / r, p.max_yaw_accel * half / r);
  for (co::DriveConfig* d : {&b.left, &b.right}) {
    d->max_velocity = (p.max_speed + p.max_yaw_rate * half) / r;
    d->acceleration = wheel_accel;
  }
  c.base = b;
  co::ArmConfig a = co::ArmConfig::defaults();
  a.model = robot.config().arm;
  for (int i = 0; i < hal::kArmJoints; ++i) a.joints[i].max_velocity = a.model.joints[i].max_velocity;
  c.arm = a;
  return c;
}

std::atomic<int> g_bus_counter{0};

json bus_json(const hal::CanBusStats& s) {
  return {{"frames_sent", s.tx},       {"frames_received", s.rx},   {"errors", s.errors},
          {"dropped", s.dropped},      {"would_block", s.would_block}, {"bus_off_count", s.bus_off_count}};
}

}  // namespace

const char* to_string(CanDrive d) { return kDriveNames[static_cast<int>(d)]; }

std::optional<CanDrive> parse_can_drive(const std::string& name) {
  for (int i = 0; i < kCanDrives; ++i)
    if (name == kDriveNames[i]) return static_cast<CanDrive>(i);
  return std::nullopt;
}

CanManipulator::Opened CanManipulator::attach(sim::World& world, sim::SimRobot& robot, std::string bus_name) {
  Opened r;
  sim::DiffDriveBody* body = robot.ground();
  if (!body || !body->arm() || !robot.hal().base || !robot.hal().arm) {
    r.status = drivers::SetupStatus::failure(
        fmt::format("robot {}: CAN actuators need a mobile manipulator (ground base with an arm)", robot.config().id));
    return r;
  }
  if (bus_name.empty()) bus_name = fmt::format("can-robot{}-{}", robot.config().id, g_bus_counter++);
  std::unique_ptr<CanManipulator> m(new CanManipulator(world, robot));
  m->clock_.set(world.now());
  m->uri_ = "memory:" + bus_name;
  m->cfg_ = manipulator_config(robot, *body, m->uri_);
  auto sim = sim::SimCanDrives::open(m->cfg_, m->clock_, body->arm()->joints());
  if (!sim.drives) {
    r.status = sim.status;
    return r;
  }
  m->sim_ = std::move(sim.drives);
  auto act = drivers::CanActuators::open(m->cfg_, m->clock_);
  if (!act.actuators) {
    r.status = act.status;
    return r;
  }
  m->act_ = std::move(act.actuators);
  m->direct_base_ = robot.hal().base;
  m->direct_arm_ = robot.hal().arm;
  robot.hal().base = m->act_->base();
  robot.hal().arm = m->act_->arm();
  r.manipulator = std::move(m);
  return r;
}

CanManipulator::~CanManipulator() {
  // Leave the robot's hal as it was: nothing may point into a gone master.
  if (act_ && robot_.hal().base == act_->base()) robot_.hal().base = direct_base_;
  if (act_ && robot_.hal().arm == act_->arm()) robot_.hal().arm = direct_arm_;
}

sim::SimCia402Drive& CanManipulator::drive(CanDrive d) {
  const int i = static_cast<int>(d);
  return i < 2 ? *sim_->wheel(i) : *sim_->joint(i - 2);
}

void CanManipulator::cycle(hal::Time t) {
  clock_.set(t);
  act_->poll(t);
  sim_->step(kCanCycle);
  if (armed_ && std::abs(drive(armed_->drive).output_velocity()) > armed_->min_speed) {
    const Armed a = *armed_;
    armed_.reset();
    inject_drive_fault(a.drive, a.code, a.permanent);
  }
}

void CanManipulator::step() {
  const hal::Time t0 = world_.now();
  const hal::Duration dt = world_.dt();
  const int n = std::max<int>(1, static_cast<int>(dt / kCanCycle));
  double left = 0, right = 0;
  for (int k = 0; k < n; ++k) {
    cycle(t0 + k * kCanCycle);
    left += sim_->wheel(0)->output_velocity();
    right += sim_->wheel(1)->output_velocity();
  }
  clock_.set(t0 + dt);
  apply_outputs(left / n, right / n);
  if (!enabled_s_ && ready()) enabled_s_ = hal::to_seconds(t0 + dt);
}

void CanManipulator::apply_outputs(double wheel_left, double wheel_right) {
  // The twist of the mean wheel speeds over the coming world step.
  const auto tw = drivers::base_forward_kinematics(*cfg_.base, {wheel_left, wheel_right});
  sim::DiffDriveBody& body = *robot_.ground();
  body.command(tw.v, tw.omega);
  sim::ArmBody& arm = *body.arm();
  hal::JointVector q{};
  for (int i = 0; i < hal::kArmJoints; ++i) {
    const auto& j = arm.model().joints[i];
    // Encoder quantisation may put a joint at its limit a count beyond it.
    q[i] = std::clamp(sim_->joint(i)->output_position(), j.lower, j.upper);
  }
  arm.set_targets(q);
  arm.set_gripper(sim_->joint(hal::kArmJoints - 1)->digital_outputs() & drivers::kGripperOutputBit);
}

bool CanManipulator::ready() {
  for (int i = 0; i < 2; ++i)
    if (sim_->wheel(i)->state() != drivers::cia402::State::OperationEnabled) return false;
  for (int i = 0; i < hal::kArmJoints; ++i)
    if (sim_->joint(i)->state() != drivers::cia402::State::OperationEnabled) return false;
  auto& a = *act_;
  if (!a.base()->left().enabled() || !a.base()->right().enabled()) return false;
  for (int i = 0; i < hal::kArmJoints; ++i)
    if (!a.arm()->joint(i).enabled()) return false;
  return true;
}

bool CanManipulator::at_rest() const {
  for (int i = 0; i < 2; ++i)
    if (std::abs(sim_->wheel(i)->output_velocity()) > 1e-6) return false;
  for (int i = 0; i < hal::kArmJoints; ++i)
    if (std::abs(sim_->joint(i)->output_velocity()) > 1e-6) return false;
  return true;
}

bool CanManipulator::halt() {
  act_->base()->stop();
  act_->arm()->stop();
  halted_ = true;
  // The world is over; the CAN side's clock runs on alone so the quick stop
  // reaches the drives and their ramps finish, with the heartbeat still alive.
  hal::Time t = clock_.now();
  for (hal::Duration waited{0}; waited < kHaltSettle; waited += kCanCycle) {
    cycle(t);
    t += kCanCycle;
    if (at_rest()) break;
  }
  clock_.set(t);
  rest_after_halt_ = at_rest();
  return rest_after_halt_;
}

void CanManipulator::set_bus_off(bool off) {
  drivers::MemoryCanHub::get(uri_.substr(std::string("memory:").size()))
      ->set_state(off ? hal::CanBusState::BusOff : hal::CanBusState::ErrorActive);
}

void CanManipulator::inject_drive_fault(CanDrive d, uint16_t emcy_code, bool permanent) {
  auto& drv = drive(d);
  if (permanent) drv.set_refuse_enable(true);
  drv.inject_emcy(emcy_code);
  if (!fault_fired_s_) fault_fired_s_ = hal::to_seconds(clock_.now());
}

void CanManipulator::inject_drive_fault_when_moving(CanDrive d, uint16_t emcy_code, bool permanent,
                                                    double min_speed) {
  armed_ = Armed{d, emcy_code, permanent, min_speed};
}

json CanManipulator::stats() {
  auto& a = *act_;
  auto& s = *sim_;
  json j = bus_json(a.bus().stats());
  j["bus"] = uri_;
  j["enabled_at_s"] = enabled_s_ ? json(std::round(*enabled_s_ * 1000) / 1000) : json();
  const auto& ms = a.master().stats();
  j["master"] = {{"heartbeats_sent", ms.heartbeats_sent}, {"emcy_received", ms.emcy}, {"nodes_lost", ms.nodes_lost},
                 {"send_failures", ms.send_failures}, {"sdo_timeouts", a.master().sdo().stats().timeouts},
                 {"sdo_aborted", a.master().sdo().stats().aborted}};
  json drives = bus_json(s.drive_bus().bus().stats());
  uint64_t hb = 0, cmd = 0, qs = 0, emcy = 0, rpdo = 0, tpdo = 0;
  json per = json::object();
  for (int i = 0; i < kCanDrives; ++i) {
    auto& d = drive(static_cast<CanDrive>(i));
    const auto& ds = d.stats();
    hb += ds.heartbeat_timeouts;
    cmd += ds.command_timeouts;
    qs += ds.quick_stops;
    emcy += ds.emcy_tx;
    rpdo += ds.rpdo_rx;
    tpdo += ds.tpdo_tx;
    per[kDriveNames[i]] = drivers::cia402::to_string(d.state());
  }
  drives["rpdo_received"] = rpdo;
  drives["tpdo_sent"] = tpdo;
  drives["heartbeat_timeouts"] = hb;
  drives["command_timeouts"] = cmd;
  drives["quick_stops"] = qs;
  drives["emcy_sent"] = emcy;
  drives["state"] = per;
  j["drives"] = drives;
  const auto& bs = a.base()->stats();
  const auto& as = a.arm()->stats();
  j["base"] = {{"state", hal::to_string(a.base()->state())}, {"commands", bs.commands}, {"stops", bs.stops},
               {"enables", bs.enables}, {"clamped", bs.clamped}};
  j["arm"] = {{"state", hal::to_string(a.arm()->state())}, {"commands", as.commands}, {"refused", as.refused},
              {"stops", as.stops}};
  if (halted_) j["at_rest_after_halt"] = rest_after_halt_;
  if (fault_fired_s_) j["fault_injected_at_s"] = std::round(*fault_fired_s_ * 1000) / 1000;
  return j;
}

std::string CanManipulator::status() const {
  return act_->status() + "\n" + sim_->status();
}

drivers::SetupStatus bring_up(sim::World& world, const std::vector<CanManipulator*>& all, hal::Duration timeout) {
  const hal::Time until = world.now() + timeout;
  auto ready = [&] { return std::all_of(all.begin(), all.end(), [](CanManipulator* m) { return m->ready(); }); };
  while (!ready()) {
    if (world.now() >= until) {
      std::string msg = fmt::format("CAN drives not enabled within {:.1f} s of sim time:", hal::to_seconds(timeout));
      for (auto* m : all)
        if (!m->ready()) msg += "\n" + m->status();
      return drivers::SetupStatus::failure(msg);
    }
    for (auto* m : all) m->step();
    world.step();
  }
  return drivers::SetupStatus::success();
}

}  // namespace dvlc::tools
