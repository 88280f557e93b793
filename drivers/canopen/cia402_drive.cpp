#include "drivers/canopen/cia402_drive.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace dvlc::drivers::canopen {

namespace {
uint32_t ms(hal::Duration d) {
  return static_cast<uint32_t>(std::chrono::duration_cast<std::chrono::milliseconds>(d).count());
}
uint32_t counts_u32(double v) { return static_cast<uint32_t>(static_cast<int32_t>(std::lround(v))); }
}  // namespace

const char* to_string(DrivePhase p) {
  switch (p) {
    case DrivePhase::Idle: return "idle";
    case DrivePhase::Configuring: return "configuring";
    case DrivePhase::Enabling: return "enabling";
    case DrivePhase::Enabled: return "enabled";
    case DrivePhase::QuickStopped: return "quick-stopped";
    case DrivePhase::Fault: return "fault";
  }
  return "?";
}

Cia402Drive::Cia402Drive(const DriveConfig& cfg, uint8_t master_node, hal::CanBus& bus, SdoClient& sdo,
                         hal::Duration send_deadline)
    : cfg_(cfg), master_node_(master_node), bus_(bus), sdo_(sdo), send_deadline_(send_deadline) {
  const bool pos = cfg_.mode == cia402::Mode::ProfilePosition;
  rpdo_map_ = {{cia402::kControlword, 0, 16}, {pos ? cia402::kTargetPosition : cia402::kTargetVelocity, 0, 32}};
  tpdo_map_ = {{cia402::kStatusword, 0, 16}, {pos ? cia402::kPositionActual : cia402::kVelocityActual, 0, 32}};
}

void Cia402Drive::configure(hal::Time now, bool enable_when_configured) {
  const uint8_t n = cfg_.node;
  enable_when_configured_ = enable_when_configured;
  phase_ = DrivePhase::Configuring;
  phase_since_ = now;
  fault_text_.clear();
  config_failed_ = false;
  nmt_started_ = false;
  have_tpdo_ = false;
  sdo_.cancel(n);
  bus_.send(encode_nmt(NmtCommand::EnterPreOperational, n), send_deadline_);

  const uint32_t rpdo_cob = kRpdoBase[0] + n, tpdo_cob = kTpdoBase[0] + n;
  const double cpr = std::abs(cfg_.counts_per_output_rad());
  struct W {
    uint16_t index;
    uint8_t sub;
    uint32_t value;
    uint8_t size;
  };
  std::vector<W> writes = {
      {cia402::kModesOfOperation, 0, static_cast<uint8_t>(cfg_.mode), 1},
      // RPDO1: disable, map, deadline, enable (CiA 301 PDO mapping procedure).
      {0x1400, 1, 0x80000000u | rpdo_cob, 4},
      {0x1600, 0, 0, 1},
  };
  for (std::size_t i = 0; i < rpdo_map_.size(); ++i)
    writes.push_back({0x1600, static_cast<uint8_t>(i + 1), rpdo_map_[i].mapping_value(), 4});
  writes.push_back({0x1600, 0, static_cast<uint32_t>(rpdo_map_.size()), 1});
  writes.push_back({0x1400, 2, 255, 1});                          // event-driven
  writes.push_back({0x1400, 5, ms(cfg_.command_timeout), 2});    // RPDO deadline monitoring
  writes.push_back({0x1400, 1, rpdo_cob, 4});
  writes.push_back({0x1800, 1, 0x80000000u | tpdo_cob, 4});
  writes.push_back({0x1A00, 0, 0, 1});
  for (std::size_t i = 0; i < tpdo_map_.size(); ++i)
    writes.push_back({0x1A00, static_cast<uint8_t>(i + 1), tpdo_map_[i].mapping_value(), 4});
  writes.push_back({0x1A00, 0, static_cast<uint32_t>(tpdo_map_.size()), 1});
  writes.push_back({0x1800, 2, 255, 1});
  writes.push_back({0x1800, 1, tpdo_cob, 4});
  writes.push_back({cia402::kProfileAcceleration, 0, counts_u32(cfg_.acceleration * cpr), 4});
  writes.push_back({cia402::kProfileDeceleration, 0, counts_u32(cfg_.acceleration * cpr), 4});
  writes.push_back({cia402::kQuickStopDeceleration, 0, counts_u32(cfg_.quick_stop_deceleration * cpr), 4});
  writes.push_back({cia402::kProfileVelocity, 0, counts_u32(cfg_.max_velocity * cpr), 4});
  writes.push_back({0x1016, 1, (uint32_t(master_node_) << 16) | ms(cfg_.heartbeat_timeout), 4});
  writes.push_back({0x1017, 0, ms(kHeartbeatPeriod), 2});

  config_pending_ = static_cast<int>(writes.size());
  for (const auto& w : writes)
    sdo_.write(n, w.index, w.sub, w.value, w.size, [this](const SdoResult& r) {
      --config_pending_;
      if (!r.ok && !config_failed_) {
        config_failed_ = true;
        // Not there yet: configure again when its heartbeat shows up.
        retry_on_heartbeat_ = r.abort_code == sdo_abort::kTimeout;
        set_fault("configuring: " + r.error);
        sdo_.cancel(cfg_.node);
      }
    });
}

void Cia402Drive::enable(hal::Time now) {
  quick_stop_requested_ = false;
  if (node_lost_) return;  // nothing to enable until the drive is heard again
  if (phase_ == DrivePhase::Idle || config_failed_) {
    configure(now);
    return;
  }
  if (phase_ == DrivePhase::Configuring) {
    enable_when_configured_ = true;  // held drives: enabled as soon as configured
    return;
  }
  if (phase_ == DrivePhase::Enabled || phase_ == DrivePhase::Enabling) return;
  phase_ = DrivePhase::Enabling;
  phase_since_ = now;
  fault_text_.clear();
  if (!nmt_started_) {
    bus_.send(encode_nmt(NmtCommand::Start, cfg_.node), send_deadline_);
    nmt_started_ = true;
  }
  rpdo_sent_once_ = false;  // send at the next poll
}

void Cia402Drive::quick_stop() {
  quick_stop_requested_ = true;
  target_velocity_ = 0;
  if (phase_ == DrivePhase::Enabled || phase_ == DrivePhase::Enabling) phase_ = DrivePhase::QuickStopped;
  if (phase_ == DrivePhase::QuickStopped) rpdo_sent_once_ = false;  // immediately at the next poll
}

void Cia402Drive::set_target_velocity(double rad_s) {
  target_velocity_ = std::clamp(rad_s, -cfg_.max_velocity, cfg_.max_velocity);
  rpdo_sent_once_ = false;
}

void Cia402Drive::set_target_position(double rad) {
  target_position_ = rad;
  setpoint_counts_ = static_cast<int32_t>(std::lround(rad * cfg_.counts_per_output_rad()));
  setpoint_pending_ = true;
  rpdo_sent_once_ = false;
}

void Cia402Drive::set_digital_outputs(uint32_t bits) {
  sdo_.write(cfg_.node, cia402::kDigitalOutputs, 1, bits, 4, [this](const SdoResult& r) {
    if (!r.ok) fault_text_ = "digital outputs: " + r.error;
  });
}

bool Cia402Drive::target_reached() const {
  if (cfg_.mode != cia402::Mode::ProfilePosition) return std::abs(actual_velocity_ - target_velocity_) < 1e-3;
  return !setpoint_pending_ && !setpoint_raised_ && (statusword_ & cia402::kSwTargetReached);
}

void Cia402Drive::set_fault(std::string why) {
  if (phase_ != DrivePhase::Fault) ++stats_.faults;
  phase_ = DrivePhase::Fault;
  char buf[24];
  std::snprintf(buf, sizeof buf, "node %u: ", cfg_.node);
  fault_text_ = buf + why;
}

void Cia402Drive::handle_tpdo(const hal::CanFrame& f, hal::Time now) {
  const auto v = decode_pdo(f, tpdo_map_);
  if (!v) return;
  ++stats_.tpdo_received;
  statusword_ = static_cast<uint16_t>((*v)[0]);
  const double actual = sign_extend((*v)[1], 32) / cfg_.counts_per_output_rad();
  if (cfg_.mode == cia402::Mode::ProfilePosition)
    actual_position_ = actual;
  else
    actual_velocity_ = actual;
  have_tpdo_ = true;
  last_tpdo_ = now;
  // Answer the setpoint handshake without waiting for the command period.
  const bool acked = statusword_ & cia402::kSwSetpointAcknowledge;
  if ((setpoint_raised_ && acked) || (setpoint_pending_ && !setpoint_raised_ && !acked)) rpdo_sent_once_ = false;
}

void Cia402Drive::handle_emcy(const Emcy& e, hal::Time /*now*/) {
  ++stats_.emcy_received;
  if (e.error_code != 0) set_fault(emcy_text(e.error_code));
}

void Cia402Drive::handle_heartbeat(NmtState s, hal::Time now) {
  node_lost_ = false;
  if (retry_on_heartbeat_ && phase_ == DrivePhase::Fault) {
    retry_on_heartbeat_ = false;
    ++stats_.config_retries;
    configure(now, enable_when_configured_);  // a held drive stays held
    return;
  }
  if (s == NmtState::BootUp && (phase_ == DrivePhase::Enabled || phase_ == DrivePhase::Enabling))
    set_fault("drive restarted (boot-up heartbeat); reconfigure with enable()");
}

void Cia402Drive::node_lost(hal::Time /*now*/) {
  if (phase_ == DrivePhase::Idle) return;
  node_lost_ = true;
  actual_velocity_ = 0;  // no feedback: not reported as still turning
  set_fault("heartbeat lost: the drive is off the bus or bus-off");
}

uint16_t Cia402Drive::mode_bits() {
  if (cfg_.mode != cia402::Mode::ProfilePosition) return 0;
  const bool acked = statusword_ & cia402::kSwSetpointAcknowledge;
  if (setpoint_raised_ && acked) {
    setpoint_raised_ = false;  // drive took it: drop bit 4
    ++stats_.setpoints_acknowledged;
  }
  if (setpoint_pending_ && !setpoint_raised_ && !acked) {
    commanded_counts_ = setpoint_counts_;
    setpoint_pending_ = false;
    setpoint_raised_ = true;
  }
  return setpoint_raised_ ? (cia402::kCwNewSetpoint | cia402::kCwChangeSetImmediately) : 0;
}

void Cia402Drive::send_rpdo(hal::Time now) {
  uint16_t cw = cia402::kCwDisableVoltage;
  const auto st = state();
  switch (phase_) {
    case DrivePhase::Enabling:
      cw = cia402::controlword_toward_enabled(st);
      // A fault reset needs a rising edge of bit 7: alternate while in fault.
      if (st == cia402::State::Fault && stats_.rpdo_sent % 2) cw = cia402::kCwDisableVoltage;
      break;
    case DrivePhase::Enabled: cw = cia402::kCwEnableOperation | mode_bits(); break;
    case DrivePhase::QuickStopped: cw = cia402::kCwQuickStop; break;
    default: cw = cia402::kCwDisableVoltage; break;
  }
  uint32_t target = 0;
  if (cfg_.mode == cia402::Mode::ProfilePosition)
    target = static_cast<uint32_t>(commanded_counts_);
  else if (phase_ == DrivePhase::Enabled)
    target = counts_u32(target_velocity_ * cfg_.counts_per_output_rad());
  const uint32_t values[2] = {cw, target};
  const auto f = encode_pdo(kRpdoBase[0] + cfg_.node, rpdo_map_, values);
  if (f && bus_.send(*f, send_deadline_) == hal::IoResult::Ok) {
    ++stats_.rpdo_sent;
    last_rpdo_ = now;
    rpdo_sent_once_ = true;
  } else {
    ++stats_.send_failures;
  }
}

void Cia402Drive::poll(hal::Time now) {
  if (phase_ == DrivePhase::Configuring && config_pending_ == 0 && !config_failed_) {
    bus_.send(encode_nmt(NmtCommand::Start, cfg_.node), send_deadline_);
    nmt_started_ = true;
    phase_ = enable_when_configured_ ? DrivePhase::Enabling : DrivePhase::QuickStopped;
    phase_since_ = now;
    rpdo_sent_once_ = false;
    if (cfg_.mode == cia402::Mode::ProfilePosition) commanded_counts_ = 0;
  }
  if (phase_ == DrivePhase::Enabling) {
    if (have_tpdo_ && state() == cia402::State::OperationEnabled) {
      phase_ = DrivePhase::Enabled;
      ++stats_.enables;
      if (cfg_.mode == cia402::Mode::ProfilePosition && !setpoint_pending_) {
        // Hold where the joint is until a target is given.
        commanded_counts_ = static_cast<int32_t>(std::lround(actual_position_ * cfg_.counts_per_output_rad()));
        target_position_ = actual_position_;
      }
    } else if (now - phase_since_ > cfg_.enable_timeout) {
      set_fault("did not reach operation-enabled within " + std::to_string(ms(cfg_.enable_timeout)) +
                " ms (stuck in " + cia402::to_string(state()) + (have_tpdo_ ? ")" : ", no TPDO received)"));
    }
  } else if (phase_ == DrivePhase::Enabled && have_tpdo_) {
    const auto st = state();
    if (st == cia402::State::Fault || st == cia402::State::FaultReactionActive)
      set_fault(std::string("drive in ") + cia402::to_string(st) + (fault_text_.empty() ? "" : ": " + fault_text_));
    else if (st != cia402::State::OperationEnabled)
      set_fault(std::string("drive left operation-enabled on its own (now ") + cia402::to_string(st) + ")");
  }
  if (phase_ == DrivePhase::Idle || phase_ == DrivePhase::Configuring) return;
  if (!rpdo_sent_once_ || now - last_rpdo_ >= cfg_.command_period) send_rpdo(now);
}

std::string Cia402Drive::status() const {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "node %u %s phase=%s state=%s sw=0x%04X vel=%.3f rad/s pos=%.4f rad rpdo=%llu tpdo=%llu emcy=%llu%s%s",
                cfg_.node, cfg_.mode == cia402::Mode::ProfilePosition ? "pp" : "pv", to_string(phase_),
                cia402::to_string(state()), statusword_, actual_velocity_, actual_position_,
                static_cast<unsigned long long>(stats_.rpdo_sent), static_cast<unsigned long long>(stats_.tpdo_received),
                static_cast<unsigned long long>(stats_.emcy_received), fault_text_.empty() ? "" : " fault=",
                fault_text_.c_str());
  return buf;
}

}  // namespace dvlc::drivers::canopen
