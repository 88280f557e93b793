#include "sim_hal/devices/sim_cia402_drive.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace dvlc::sim {

namespace co = drivers::canopen;
namespace c4 = drivers::cia402;
using c4::State;

namespace {
constexpr uint16_t kDeviceType = 0x1000, kErrorRegister = 0x1001, kConsumerHeartbeat = 0x1016,
                   kProducerHeartbeat = 0x1017, kIdentity = 0x1018, kRpdoComm = 0x1400, kRpdoMap = 0x1600,
                   kTpdoComm = 0x1800, kTpdoMap = 0x1A00;
constexpr uint32_t kPdoDisabled = 0x80000000u;
hal::Duration millis(uint32_t ms) { return std::chrono::milliseconds(ms); }
}  // namespace

SimDriveConfig SimDriveConfig::matching(const co::DriveConfig& d) {
  SimDriveConfig s;
  s.node = d.node;
  s.gear_ratio = d.gear_ratio;
  s.counts_per_rad = d.counts_per_rad;
  s.inverted = d.inverted;
  return s;
}

SimCia402Drive::SimCia402Drive(hal::CanBus& bus, const SimDriveConfig& cfg) : bus_(bus), cfg_(cfg), rng_(cfg.seed) {
  reset_application();
  pos_ = cfg_.initial_position * cfg_.gear_ratio * cfg_.counts_per_rad * (cfg_.inverted ? -1 : 1);
  pp_target_ = pos_;
}

void SimCia402Drive::reset_application() {
  const uint8_t n = cfg_.node;
  const double cpr = cfg_.gear_ratio * cfg_.counts_per_rad;
  auto counts = [&](double v) { return static_cast<uint32_t>(std::lround(v * cpr)); };
  od_ = ObjectDictionary{};
  od_.add(kDeviceType, 0, 0x00020192, 4, false);  // CiA 402 drive, servo
  od_.add(kErrorRegister, 0, 0, 1, false);
  od_.add(kIdentity, 0, 1, 1, false);
  od_.add(kIdentity, 1, 0x00D71C00u, 4, false);  // vendor id of the simulator
  od_.add(kConsumerHeartbeat, 0, 1, 1, false);
  od_.add(kConsumerHeartbeat, 1, 0, 4);
  od_.add(kProducerHeartbeat, 0, 100, 2);
  od_.add(kRpdoComm, 0, 5, 1, false);
  od_.add(kRpdoComm, 1, co::kRpdoBase[0] + n, 4);
  od_.add(kRpdoComm, 2, 255, 1);
  od_.add(kRpdoComm, 5, 0, 2);  // deadline monitoring, ms (0 = off)
  od_.add(kTpdoComm, 0, 5, 1, false);
  od_.add(kTpdoComm, 1, co::kTpdoBase[0] + n, 4);
  od_.add(kTpdoComm, 2, 255, 1);
  od_.add(kTpdoComm, 5, 0, 2);
  od_.add(kRpdoMap, 0, 2, 1);
  od_.add(kTpdoMap, 0, 2, 1);
  for (uint8_t s = 1; s <= 8; ++s) {
    od_.add(kRpdoMap, s, 0, 4);
    od_.add(kTpdoMap, s, 0, 4);
  }
  od_.set(kRpdoMap, 1, 0x60400010);
  od_.set(kRpdoMap, 2, 0x60FF0020);
  od_.set(kTpdoMap, 1, 0x60410010);
  od_.set(kTpdoMap, 2, 0x606C0020);
  od_.add(c4::kErrorCode, 0, 0, 2, false);
  od_.add(c4::kControlword, 0, 0, 2);
  od_.add(c4::kStatusword, 0, 0, 2, false);
  od_.add(c4::kModesOfOperation, 0, static_cast<uint8_t>(c4::Mode::ProfileVelocity), 1);
  od_.add(c4::kModesOfOperationDisplay, 0, static_cast<uint8_t>(c4::Mode::ProfileVelocity), 1, false);
  od_.add(c4::kPositionActual, 0, 0, 4, false);
  od_.add(c4::kVelocityActual, 0, 0, 4, false);
  od_.add(c4::kTargetPosition, 0, 0, 4);
  od_.add(c4::kProfileVelocity, 0, counts(1.0), 4);
  od_.add(c4::kProfileAcceleration, 0, counts(10.0), 4);
  od_.add(c4::kProfileDeceleration, 0, counts(10.0), 4);
  od_.add(c4::kQuickStopDeceleration, 0, counts(100.0), 4);
  od_.add(c4::kTargetVelocity, 0, 0, 4);
  od_.add(c4::kDigitalOutputs, 0, 1, 1, false);
  od_.add(c4::kDigitalOutputs, 1, 0, 4);
  nmt_ = co::NmtState::PreOperational;
  state_ = State::NotReadyToSwitchOn;
  booted_ = false;
  master_hb_seen_ = rpdo_seen_ = false;
  hb_timeout_latched_ = cmd_timeout_latched_ = false;
  last_cw_ = 0;
  setpoint_ack_ = false;
  pp_target_ = pos_;
}

bool SimCia402Drive::drop() {
  if (drop_rate_ <= 0) return false;
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < drop_rate_;
}

void SimCia402Drive::send(const hal::CanFrame& f) {
  if (bus_off_) return;
  bus_.send(f, std::chrono::milliseconds(2));
}

void SimCia402Drive::poll_bus() {
  hal::CanFrame f;
  for (int i = 0; i < 512 && bus_.receive(f, hal::Duration::zero()) == hal::IoResult::Ok; ++i) handle_frame(f);
}

void SimCia402Drive::handle_frame(const hal::CanFrame& f) {
  if (bus_off_) {
    ++stats_.frames_ignored_bus_off;
    return;
  }
  if (f.extended || f.error || f.rtr) return;
  const uint8_t n = cfg_.node;
  if (auto nmt = co::decode_nmt(f)) {
    if (nmt->node != 0 && nmt->node != n) return;
    ++stats_.nmt_rx;
    const bool was_op = nmt_ == co::NmtState::Operational;
    switch (nmt->command) {
      case co::NmtCommand::Start: nmt_ = co::NmtState::Operational; break;
      case co::NmtCommand::Stop: nmt_ = co::NmtState::Stopped; break;
      case co::NmtCommand::EnterPreOperational: nmt_ = co::NmtState::PreOperational; break;
      case co::NmtCommand::ResetNode:
      case co::NmtCommand::ResetCommunication:
        if (state_ == State::OperationEnabled) quick_stop("NMT reset while enabled", 0);
        reset_application();
        return;
    }
    if (was_op && nmt_ != co::NmtState::Operational && state_ == State::OperationEnabled)
      quick_stop(std::string("NMT ") + co::to_string(nmt->command) + " while enabled", 0x8100);
    return;
  }
  if (f.id == co::kSdoRxBase + n) {
    if (nmt_ == co::NmtState::Stopped) return;
    ++stats_.sdo_rx;
    if (auto m = co::decode_sdo(f)) {
      handle_sdo(*m);
    } else if (f.len == 8) {
      ++stats_.sdo_aborts;
      const uint16_t index = static_cast<uint16_t>(f.data[1] | (f.data[2] << 8));
      send(co::encode_sdo_abort(n, index, f.data[3], co::sdo_abort::kBadCommand, true));
    }
    return;
  }
  const uint32_t consumer = od_.get(kConsumerHeartbeat, 1);
  const uint8_t master = static_cast<uint8_t>((consumer >> 16) & 0x7F);
  if (master != 0 && f.id == co::kHeartbeatBase + master && f.len == 1) {
    ++stats_.heartbeats_rx;
    master_hb_seen_ = true;
    last_master_hb_ = t_;
    hb_timeout_latched_ = false;
    return;
  }
  const uint32_t rpdo_cob = od_.get(kRpdoComm, 1);
  if (!(rpdo_cob & kPdoDisabled) && f.id == (rpdo_cob & hal::kCanSffMask)) handle_rpdo(f);
}

uint32_t SimCia402Drive::check_mapping_write(uint16_t index, uint8_t sub, uint32_t value) const {
  if (index != kRpdoMap && index != kTpdoMap) return 0;
  if (sub != 0) return od_.get(index, 0) == 0 ? 0 : co::sdo_abort::kDeviceState;
  if (value > 8) return co::sdo_abort::kPdoTooLong;
  unsigned bits = 0;
  for (uint8_t s = 1; s <= value; ++s) {
    const auto e = co::PdoEntry::from_mapping_value(od_.get(index, s));
    const auto* obj = od_.find(e.index, e.subindex);
    if (!obj || e.bits != obj->size * 8) return co::sdo_abort::kNotMappable;
    bits += e.bits;
  }
  return bits > 64 ? co::sdo_abort::kPdoTooLong : 0;
}

void SimCia402Drive::handle_sdo(const co::SdoMessage& m) {
  const uint8_t n = cfg_.node;
  if (m.from_server) return;
  od_.set(c4::kStatusword, 0, statusword());
  if (m.kind == co::SdoKind::UploadRequest) {
    uint32_t v = 0;
    uint8_t size = 0;
    if (const uint32_t a = od_.sdo_read(m.index, m.subindex, v, size)) {
      ++stats_.sdo_aborts;
      send(co::encode_sdo_abort(n, m.index, m.subindex, a, true));
    } else {
      send(co::encode_sdo_upload_response(n, m.index, m.subindex, v, size));
    }
    return;
  }
  if (m.kind != co::SdoKind::DownloadRequest) return;
  uint32_t a = od_.sdo_check_write(m.index, m.subindex, m.size);
  if (!a) a = check_mapping_write(m.index, m.subindex, m.value);
  if (!a && m.index == c4::kModesOfOperation && m.value != 1 && m.value != 3) a = co::sdo_abort::kInvalidValue;
  if (a) {
    ++stats_.sdo_aborts;
    send(co::encode_sdo_abort(n, m.index, m.subindex, a, true));
    return;
  }
  od_.set(m.index, m.subindex, m.value);
  if (m.index == c4::kModesOfOperation) od_.set(c4::kModesOfOperationDisplay, 0, m.value);
  send(co::encode_sdo_download_response(n, m.index, m.subindex));
  if (m.index == c4::kControlword) apply_controlword(static_cast<uint16_t>(m.value));
}

void SimCia402Drive::handle_rpdo(const hal::CanFrame& f) {
  if (nmt_ != co::NmtState::Operational) return;
  if (drop()) {
    ++stats_.pdo_dropped;
    return;
  }
  co::PdoMapping map;
  for (uint8_t s = 1; s <= od_.get(kRpdoMap, 0); ++s) map.push_back(co::PdoEntry::from_mapping_value(od_.get(kRpdoMap, s)));
  const auto values = co::decode_pdo(f, map);
  if (!values) return;
  ++stats_.rpdo_rx;
  for (std::size_t i = 0; i < map.size(); ++i) od_.set(map[i].index, map[i].subindex, (*values)[i]);
  last_rpdo_ = t_;
  rpdo_seen_ = true;
  cmd_timeout_latched_ = false;
  apply_controlword(static_cast<uint16_t>(od_.get(c4::kControlword, 0)));
}

void SimCia402Drive::apply_controlword(uint16_t cw) {
  const bool reset_edge = (cw & c4::kCwFaultReset) && !(last_cw_ & c4::kCwFaultReset);
  const auto cmd = c4::decode_controlword(cw, reset_edge);
  State next = c4::next_state(state_, cmd);
  if (state_ == State::Fault && next != State::Fault) {
    od_.set(c4::kErrorCode, 0, 0);
    od_.set(kErrorRegister, 0, 0);
    co::Emcy reset;
    reset.node = cfg_.node;
    send(co::encode_emcy(reset));  // error reset
    ++stats_.emcy_tx;
  }
  if (refuse_enable_ && next == State::OperationEnabled) next = state_;
  if (state_ == State::OperationEnabled && next == State::QuickStopActive) {
    ++stats_.quick_stops;
    stop_reason_ = "quick stop commanded by the master";
  }
  if (next == State::OperationEnabled && state_ != State::OperationEnabled) pp_target_ = pos_;  // hold position
  state_ = next;
  const bool pp = mode() == static_cast<int8_t>(c4::Mode::ProfilePosition);
  if (pp && state_ == State::OperationEnabled) {
    const bool rise = (cw & c4::kCwNewSetpoint) && !(last_cw_ & c4::kCwNewSetpoint);
    if (rise) {
      const double t = od_.get_signed(c4::kTargetPosition, 0);
      pp_target_ = (cw & c4::kCwRelative) ? pp_target_ + t : t;
      setpoint_ack_ = true;
      target_reached_ = false;
    }
  }
  if (!(cw & c4::kCwNewSetpoint)) setpoint_ack_ = false;
  last_cw_ = cw;
}

void SimCia402Drive::quick_stop(const std::string& why, uint16_t emcy_code) {
  stop_reason_ = why;
  if (state_ == State::OperationEnabled) {
    state_ = State::QuickStopActive;
    ++stats_.quick_stops;
  }
  if (emcy_code != 0) {
    co::Emcy e;
    e.node = cfg_.node;
    e.error_code = emcy_code;
    e.error_register = 0x10;  // communication error
    send(co::encode_emcy(e));
    ++stats_.emcy_tx;
  }
}

void SimCia402Drive::integrate(double dt) {
  const bool enabled = state_ == State::OperationEnabled;
  const bool pp = mode() == static_cast<int8_t>(c4::Mode::ProfilePosition);
  const double accel = std::max<double>(1.0, od_.get(c4::kProfileAcceleration, 0));
  const double decel = std::max<double>(1.0, od_.get(c4::kProfileDeceleration, 0));
  const double qs = std::max<double>(1.0, od_.get(c4::kQuickStopDeceleration, 0));
  double v_des = 0, rate = qs;
  if (enabled && !pp) {
    v_des = od_.get_signed(c4::kTargetVelocity, 0);
    rate = (std::abs(v_des) > std::abs(vel_) && v_des * vel_ >= 0) ? accel : decel;
  } else if (enabled && pp) {
    const double err = pp_target_ - pos_;
    const double vmax = std::max<double>(1.0, od_.get(c4::kProfileVelocity, 0));
    v_des = std::copysign(std::min(vmax, std::sqrt(2.0 * decel * std::abs(err))), err);
    rate = std::abs(v_des) > std::abs(vel_) ? accel : decel;
  }
  const double dv = std::clamp(v_des - vel_, -rate * dt, rate * dt);
  vel_ += dv;
  const double before = pp_target_ - pos_;
  pos_ += vel_ * dt;
  if (enabled && pp) {
    const double after = pp_target_ - pos_;
    if (std::abs(after) < 0.5 || (before != 0 && std::signbit(after) != std::signbit(before))) {
      pos_ = pp_target_;
      vel_ = 0;
    }
    target_reached_ = pos_ == pp_target_;
  } else if (enabled) {
    target_reached_ = std::abs(vel_ - v_des) < 1.0;
  }
}

void SimCia402Drive::step(hal::Duration dt) {
  if (!booted_) {
    booted_ = true;
    send(co::encode_heartbeat(cfg_.node, co::NmtState::BootUp));
    if (state_ == State::NotReadyToSwitchOn) state_ = State::SwitchOnDisabled;
  }
  t_ += dt;
  const uint32_t consumer_ms = od_.get(kConsumerHeartbeat, 1) & 0xFFFF;
  if (consumer_ms && master_hb_seen_ && !hb_timeout_latched_ && t_ - last_master_hb_ > millis(consumer_ms)) {
    hb_timeout_latched_ = true;
    ++stats_.heartbeat_timeouts;
    quick_stop("master heartbeat missing for more than " + std::to_string(consumer_ms) + " ms", 0x8130);
  }
  const uint32_t deadline_ms = od_.get(kRpdoComm, 5);
  if (deadline_ms && rpdo_seen_ && !cmd_timeout_latched_ && t_ - last_rpdo_ > millis(deadline_ms)) {
    cmd_timeout_latched_ = true;
    ++stats_.command_timeouts;
    quick_stop("no RPDO command for more than " + std::to_string(deadline_ms) + " ms", 0x8250);
  }
  physics_left_ += dt;
  const double h = hal::to_seconds(cfg_.physics_step);
  while (physics_left_ >= cfg_.physics_step) {
    integrate(h);
    physics_left_ -= cfg_.physics_step;
  }
  if (nmt_ == co::NmtState::Operational && t_ - last_tpdo_ >= cfg_.tpdo_period) {
    last_tpdo_ = t_;
    send_tpdo();
  }
  const uint32_t hb_ms = od_.get(kProducerHeartbeat, 0);
  if (hb_ms && t_ - last_heartbeat_tx_ >= millis(hb_ms)) {
    last_heartbeat_tx_ = t_;
    send(co::encode_heartbeat(cfg_.node, nmt_));
  }
}

void SimCia402Drive::send_tpdo() {
  const uint32_t cob = od_.get(kTpdoComm, 1);
  if (cob & kPdoDisabled) return;
  od_.set(c4::kStatusword, 0, statusword());
  od_.set(c4::kPositionActual, 0, static_cast<uint32_t>(static_cast<int32_t>(std::lround(pos_))));
  od_.set(c4::kVelocityActual, 0, static_cast<uint32_t>(static_cast<int32_t>(std::lround(vel_))));
  co::PdoMapping map;
  std::vector<uint32_t> values;
  for (uint8_t s = 1; s <= od_.get(kTpdoMap, 0); ++s) {
    map.push_back(co::PdoEntry::from_mapping_value(od_.get(kTpdoMap, s)));
    values.push_back(od_.get(map.back().index, map.back().subindex));
  }
  const auto f = co::encode_pdo(cob & hal::kCanSffMask, map, values);
  if (!f) return;
  if (drop()) {
    ++stats_.pdo_dropped;
    return;
  }
  send(*f);
  ++stats_.tpdo_tx;
}

uint16_t SimCia402Drive::statusword() const {
  uint16_t sw = c4::encode_statusword(state_) | c4::kSwRemote;
  if (target_reached_) sw |= c4::kSwTargetReached;
  if (setpoint_ack_ && mode() == static_cast<int8_t>(c4::Mode::ProfilePosition)) sw |= c4::kSwSetpointAcknowledge;
  return sw;
}

double SimCia402Drive::output_velocity() const {
  return vel_ / (cfg_.gear_ratio * cfg_.counts_per_rad) * (cfg_.inverted ? -1 : 1);
}

double SimCia402Drive::output_position() const {
  return pos_ / (cfg_.gear_ratio * cfg_.counts_per_rad) * (cfg_.inverted ? -1 : 1);
}

void SimCia402Drive::set_output_position(double rad) {
  pos_ = rad * cfg_.gear_ratio * cfg_.counts_per_rad * (cfg_.inverted ? -1 : 1);
  pp_target_ = pos_;
}

void SimCia402Drive::inject_emcy(uint16_t code) {
  od_.set(c4::kErrorCode, 0, code);
  od_.set(kErrorRegister, 0, 0x01);
  if (state_ == State::OperationEnabled) ++stats_.quick_stops;
  state_ = State::Fault;
  stop_reason_ = "fault injected: " + co::emcy_text(code);
  co::Emcy e;
  e.node = cfg_.node;
  e.error_code = code;
  e.error_register = 0x01;
  send(co::encode_emcy(e));
  ++stats_.emcy_tx;
}

void SimCia402Drive::set_bus_off(bool off) { bus_off_ = off; }

void SimCia402Drive::set_pdo_drop_rate(double p) { drop_rate_ = std::clamp(p, 0.0, 1.0); }

std::string SimCia402Drive::status() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "sim drive %u nmt=%s state=%s mode=%d vel=%.3f rad/s pos=%.4f rad rpdo=%llu tpdo=%llu qs=%llu%s%s%s",
                cfg_.node, co::to_string(nmt_), c4::to_string(state_), mode(), output_velocity(), output_position(),
                static_cast<unsigned long long>(stats_.rpdo_rx), static_cast<unsigned long long>(stats_.tpdo_tx),
                static_cast<unsigned long long>(stats_.quick_stops), bus_off_ ? " BUS-OFF" : "",
                stop_reason_.empty() ? "" : " last_stop=", stop_reason_.c_str());
  return buf;
}

}  // namespace dvlc::sim
