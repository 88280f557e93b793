#pragma once
// The master's view of one CiA 402 drive: configures it over SDO (mode,
// PDO mappings, ramps, heartbeat consumer, RPDO deadline), starts it with NMT,
// walks the power state machine to operation-enabled over RPDO1, and keeps
// sending its command every command period. RPDO1 = controlword + target
// velocity (0x60FF) or target position (0x607A); TPDO1 = statusword + actual
// velocity (0x606C) or actual position (0x6064). Units at this interface are
// radians of the output shaft; the drive sees encoder counts of the motor.
// A drive that does not answer while configuring is configured again as
// soon as its heartbeat (boot-up) appears. Driven by CanopenMaster::poll();
// never blocks.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "drivers/canopen/can_config.hpp"
#include "drivers/canopen/canopen_codec.hpp"
#include "drivers/canopen/cia402.hpp"
#include "drivers/canopen/sdo_client.hpp"
#include "hal/can_bus.hpp"

namespace dvlc::drivers::canopen {

enum class DrivePhase { Idle, Configuring, Enabling, Enabled, QuickStopped, Fault };
const char* to_string(DrivePhase p);

struct DriveStats {
  uint64_t rpdo_sent = 0, tpdo_received = 0, emcy_received = 0, send_failures = 0, setpoints_acknowledged = 0;
  uint64_t enables = 0, faults = 0, config_retries = 0;
};

class Cia402Drive {
 public:
  Cia402Drive(const DriveConfig& cfg, uint8_t master_node, hal::CanBus& bus, SdoClient& sdo, hal::Duration send_deadline);

  // Starts the SDO configuration and NMT start; enable follows automatically,
  // unless enable_when_configured is false: then the configured drive reports
  // (TPDOs) but holds disabled (quick-stop controlword, phase QuickStopped)
  // until enable() (a daemon's drives stay disabled until it is active).
  void configure(hal::Time now, bool enable_when_configured = true);
  // Leave quick stop or fault (fault reset) and return to operation-enabled.
  void enable(hal::Time now);
  // Quick stop: the drive decelerates at its quick-stop ramp and holds.
  void quick_stop();
  void set_target_velocity(double rad_s);  // profile velocity mode
  void set_target_position(double rad);    // profile position mode (new-setpoint handshake)
  void set_digital_outputs(uint32_t bits); // 0x60FE:01 by SDO

  DrivePhase phase() const { return phase_; }
  cia402::State state() const { return cia402::decode_statusword(statusword_); }
  uint16_t statusword() const { return statusword_; }
  bool enabled() const { return phase_ == DrivePhase::Enabled && state() == cia402::State::OperationEnabled; }
  bool fault() const { return phase_ == DrivePhase::Fault; }
  const std::string& fault_text() const { return fault_text_; }
  bool target_reached() const;
  bool has_feedback() const { return have_tpdo_; }
  double actual_velocity() const { return actual_velocity_; }  // rad/s, output
  double actual_position() const { return actual_position_; }  // rad, output
  double target_position() const { return target_position_; }
  hal::Time last_feedback() const { return last_tpdo_; }
  const DriveConfig& config() const { return cfg_; }
  const DriveStats& stats() const { return stats_; }
  std::string status() const;

  // From CanopenMaster.
  void handle_tpdo(const hal::CanFrame& f, hal::Time now);
  void handle_emcy(const Emcy& e, hal::Time now);
  void handle_heartbeat(NmtState s, hal::Time now);
  void node_lost(hal::Time now);
  void poll(hal::Time now);

 private:
  void set_fault(std::string why);
  void send_rpdo(hal::Time now);
  uint16_t mode_bits();

  DriveConfig cfg_;
  uint8_t master_node_;
  hal::CanBus& bus_;
  SdoClient& sdo_;
  hal::Duration send_deadline_;
  PdoMapping rpdo_map_, tpdo_map_;

  DrivePhase phase_ = DrivePhase::Idle;
  bool enable_when_configured_ = true;
  std::string fault_text_;
  int config_pending_ = 0;
  bool config_failed_ = false;
  bool retry_on_heartbeat_ = false;
  bool nmt_started_ = false;
  hal::Time phase_since_{0};
  hal::Time last_rpdo_{0};
  bool rpdo_sent_once_ = false;
  bool quick_stop_requested_ = false;
  // The master lost the drive's heartbeat (bus-off, cable): it stays in Fault,
  // and enable() does nothing, until a heartbeat is heard again (its last
  // statusword and velocities are stale meanwhile).
  bool node_lost_ = false;

  uint16_t statusword_ = 0;
  bool have_tpdo_ = false;
  hal::Time last_tpdo_{0};
  double actual_velocity_ = 0, actual_position_ = 0;
  double target_velocity_ = 0, target_position_ = 0;
  // Profile position handshake: a setpoint waiting, and bit 4 raised.
  bool setpoint_pending_ = false;
  bool setpoint_raised_ = false;
  int32_t setpoint_counts_ = 0;
  int32_t commanded_counts_ = 0;
  DriveStats stats_;
};

}  // namespace dvlc::drivers::canopen
