#pragma once
// The device side of one CiA 402 drive on any hal::CanBus: NMT slave,
// expedited SDO server over its object dictionary, RPDO1/TPDO1 with the
// mappings the master writes, the power state machine, and a motor model
// (velocity ramp in profile velocity mode; limited-speed, limited-accel move
// in profile position mode). It consumes the master's heartbeat (0x1016) and
// monitors its RPDO (0x1400:05): when either is missing for longer than set,
// it performs a quick stop. Faults can be injected: EMCY + fault state,
// bus-off (deaf and mute), lost PDOs, refusing to enable.
//
// The world moves the wheel or joint from output_velocity()/output_position()
// after each step(dt); time inside the drive is the sum of the dt it is given.
#include <cstdint>
#include <random>
#include <string>

#include "drivers/canopen/can_config.hpp"
#include "drivers/canopen/canopen_codec.hpp"
#include "drivers/canopen/cia402.hpp"
#include "hal/can_bus.hpp"
#include "sim_hal/devices/object_dictionary.hpp"

namespace dvlc::sim {

using namespace std::chrono_literals;

struct SimDriveConfig {
  uint8_t node = 1;
  double gear_ratio = 1.0;  // motor radians per output radian
  double counts_per_rad = drivers::canopen::kDefaultCountsPerRad;
  bool inverted = false;    // motor turns the other way round
  hal::Duration tpdo_period = 10ms;
  hal::Duration physics_step = 1ms;  // motor model sub-step
  uint32_t seed = 1;                 // for the PDO loss injection
  double initial_position = 0.0;     // rad at the output

  // The physical twin of a drive the master is configured for.
  static SimDriveConfig matching(const drivers::canopen::DriveConfig& d);
};

struct SimDriveStats {
  uint64_t rpdo_rx = 0, tpdo_tx = 0, sdo_rx = 0, sdo_aborts = 0, nmt_rx = 0, heartbeats_rx = 0;
  uint64_t quick_stops = 0, heartbeat_timeouts = 0, command_timeouts = 0, emcy_tx = 0;
  uint64_t pdo_dropped = 0, frames_ignored_bus_off = 0;
};

class SimCia402Drive {
 public:
  SimCia402Drive(hal::CanBus& bus, const SimDriveConfig& cfg);

  // Every frame seen on the bus (frames for other nodes are ignored).
  void handle_frame(const hal::CanFrame& f);
  // Reads every pending frame of its bus (when the drive has a bus of its own).
  void poll_bus();
  void step(hal::Duration dt);

  // At the output shaft (after the gear), in the world's sign convention.
  double output_velocity() const;
  double output_position() const;
  void set_output_position(double rad);

  // Fault injection.
  void inject_emcy(uint16_t error_code);
  void set_bus_off(bool off);
  void set_pdo_drop_rate(double p);
  void set_refuse_enable(bool refuse) { refuse_enable_ = refuse; }

  uint8_t node() const { return cfg_.node; }
  drivers::cia402::State state() const { return state_; }
  drivers::canopen::NmtState nmt_state() const { return nmt_; }
  uint16_t statusword() const;
  int8_t mode() const { return static_cast<int8_t>(od_.get(drivers::cia402::kModesOfOperation, 0)); }
  uint32_t digital_outputs() const { return od_.get(drivers::cia402::kDigitalOutputs, 1); }
  bool bus_off() const { return bus_off_; }
  hal::Duration time() const { return t_; }
  const std::string& last_stop_reason() const { return stop_reason_; }
  const ObjectDictionary& object_dictionary() const { return od_; }
  const SimDriveStats& stats() const { return stats_; }
  std::string status() const;

 private:
  void reset_application();
  void send(const hal::CanFrame& f);
  void handle_sdo(const drivers::canopen::SdoMessage& m);
  uint32_t check_mapping_write(uint16_t index, uint8_t sub, uint32_t value) const;
  void handle_rpdo(const hal::CanFrame& f);
  void apply_controlword(uint16_t cw);
  void quick_stop(const std::string& why, uint16_t emcy_code);
  void integrate(double dt_s);
  void send_tpdo();
  bool drop();

  hal::CanBus& bus_;
  SimDriveConfig cfg_;
  ObjectDictionary od_;
  drivers::canopen::NmtState nmt_ = drivers::canopen::NmtState::PreOperational;
  drivers::cia402::State state_ = drivers::cia402::State::NotReadyToSwitchOn;
  bool booted_ = false;
  hal::Duration t_{0};
  hal::Duration physics_left_{0};
  hal::Duration last_tpdo_{0}, last_heartbeat_tx_{0};
  hal::Duration last_master_hb_{0}, last_rpdo_{0};
  bool master_hb_seen_ = false, rpdo_seen_ = false;
  bool hb_timeout_latched_ = false, cmd_timeout_latched_ = false;
  uint16_t last_cw_ = 0;
  // Motor, in encoder counts of the motor.
  double pos_ = 0, vel_ = 0;
  double pp_target_ = 0;
  bool setpoint_ack_ = false, target_reached_ = true;
  // Injection.
  bool bus_off_ = false, refuse_enable_ = false;
  double drop_rate_ = 0;
  std::mt19937 rng_;
  std::string stop_reason_;
  SimDriveStats stats_;
};

}  // namespace dvlc::sim
