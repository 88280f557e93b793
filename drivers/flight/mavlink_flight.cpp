#include "drivers/flight/mavlink_flight.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>

namespace dvlc::drivers {

namespace {

long long ms(hal::Duration d) { return std::chrono::duration_cast<std::chrono::milliseconds>(d).count(); }

std::string seconds_text(hal::Duration d) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f s", hal::to_seconds(d));
  return b;
}

bool is_zero(const mavlink::WorldVelocity& v) { return v.vx == 0 && v.vy == 0 && v.vz == 0 && v.yaw_rate == 0; }

}  // namespace

std::unique_ptr<MavlinkFlight> MavlinkFlight::open(const MavlinkFlightConfig& cfg, const hal::Clock& clock,
                                                   SetupStatus& status, HeadingSource heading) {
  if (cfg.frame == mavlink::SetpointFrame::BodyNed && !heading) {
    status = SetupStatus::failure("flight: frame body_ned needs the robot's heading (a pose source)");
    return nullptr;
  }
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(cfg.port);
  if (::inet_pton(AF_INET, cfg.bind_address.c_str(), &addr.sin_addr) != 1) {
    status = SetupStatus::failure("flight: bind address '" + cfg.bind_address + "' is not an IPv4 address");
    return nullptr;
  }
  std::optional<sockaddr_in> remote;
  if (!cfg.autopilot_address.empty()) {
    sockaddr_in r{};
    r.sin_family = AF_INET;
    r.sin_port = htons(cfg.autopilot_port);
    if (::inet_pton(AF_INET, cfg.autopilot_address.c_str(), &r.sin_addr) != 1 || cfg.autopilot_port == 0) {
      status = SetupStatus::failure("flight: autopilot '" + cfg.autopilot_address + ":" +
                                    std::to_string(cfg.autopilot_port) + "' is not an IPv4 address and port");
      return nullptr;
    }
    remote = r;
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0) {
    status = SetupStatus::failure(std::string("flight: socket(): ") + std::strerror(errno));
    return nullptr;
  }
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    const int e = errno;
    ::close(fd);
    status = SetupStatus::failure("flight: cannot bind UDP " + cfg.bind_address + ":" + std::to_string(cfg.port) + ": " +
                                  std::strerror(e) +
                                  (e == EADDRINUSE ? " (another MAVLink client, e.g. MAVSDK or MAVROS, holds the port?)" : ""));
    return nullptr;
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  status = SetupStatus::success();
  std::unique_ptr<MavlinkFlight> f(new MavlinkFlight(cfg, clock, fd, ntohs(addr.sin_port), std::move(heading)));
  f->remote_ = remote;
  return f;
}

MavlinkFlight::MavlinkFlight(const MavlinkFlightConfig& cfg, const hal::Clock& clock, int fd, uint16_t port,
                             HeadingSource heading)
    : cfg_(cfg), clock_(clock), fd_(fd), port_(port), heading_(std::move(heading)), started_(clock.now()) {}

MavlinkFlight::~MavlinkFlight() {
  if (fd_ >= 0) ::close(fd_);
}

void MavlinkFlight::command(double vx, double vy, double vz, double yaw_rate) {
  if (!std::isfinite(vx) || !std::isfinite(vy) || !std::isfinite(vz) || !std::isfinite(yaw_rate)) {
    ++stats_.refused;
    hover();
    return;
  }
  bool clamped = false;
  if (const double n = std::hypot(vx, vy); n > cfg_.max_speed) {
    vx *= cfg_.max_speed / n;
    vy *= cfg_.max_speed / n;
    clamped = true;
  }
  auto clamp = [&clamped](double v, double lim) {
    if (std::abs(v) <= lim) return v;
    clamped = true;
    return std::copysign(lim, v);
  };
  vz = clamp(vz, cfg_.max_climb_rate);
  yaw_rate = clamp(yaw_rate, cfg_.max_yaw_rate);
  if (clamped) ++stats_.clamped;
  commanded_ = {vx, vy, vz, yaw_rate};
  commanded_at_ = clock_.now();
  timed_out_ = false;
}

void MavlinkFlight::hover() {
  const bool was_moving = !is_zero(commanded_);
  commanded_ = {};
  commanded_at_.reset();
  timed_out_ = false;
  if (was_moving) send_now_ = true;  // the stop goes out at the next poll, not a period later
}

bool MavlinkFlight::alive_at(hal::Time now) const {
  return last_autopilot_heartbeat_ && now - *last_autopilot_heartbeat_ <= cfg_.heartbeat_timeout;
}

bool MavlinkFlight::autopilot_alive() const { return alive_at(clock_.now()); }

mavlink::WorldVelocity MavlinkFlight::streamed_at(hal::Time now) const {
  if (!commanded_at_ || !alive_at(now)) return {};
  if (now - *commanded_at_ > cfg_.command_timeout) return {};
  return commanded_;
}

mavlink::WorldVelocity MavlinkFlight::streamed() const { return streamed_at(clock_.now()); }

hal::ActuatorState MavlinkFlight::state() const {
  const auto now = clock_.now();
  if (!alive_at(now)) return hal::ActuatorState::Fault;
  return is_zero(streamed_at(now)) ? hal::ActuatorState::Ready : hal::ActuatorState::Moving;
}

std::string MavlinkFlight::endpoint() const { return "udp " + cfg_.bind_address + ":" + std::to_string(port_); }

std::string MavlinkFlight::fault() const {
  const auto now = clock_.now();
  if (alive_at(now)) return {};
  const std::string who = "the autopilot (system " + std::to_string(cfg_.target_system) + ")";
  if (!last_autopilot_heartbeat_)
    return "no HEARTBEAT from " + who + " on " + endpoint() + " in " + seconds_text(now - started_) +
           ": is PX4 / ArduPilot (or mavlink-router / MAVProxy) sending to this port, with this system id?";
  return "HEARTBEAT from " + who + " lost: the last one " + seconds_text(now - *last_autopilot_heartbeat_) +
         " ago (limit " + std::to_string(ms(cfg_.heartbeat_timeout)) + " ms)";
}

void MavlinkFlight::poll(hal::Time now) {
  receive(now);
  if (!remote_) return;  // nowhere to send yet (the autopilot's address is learnt from its heartbeat)
  if (!next_heartbeat_ || now >= *next_heartbeat_) {
    mavlink::Heartbeat hb;
    hb.type = mavlink::kMavTypeOnboardController;
    hb.autopilot = mavlink::kMavAutopilotInvalid;
    hb.system_status = mavlink::kMavStateActive;
    send(mavlink::encode({seq_++, cfg_.system_id, cfg_.component_id}, hb));
    ++stats_.heartbeats_sent;
    next_heartbeat_ = next_heartbeat_ && now - *next_heartbeat_ < kMavlinkHeartbeatPeriod
                          ? *next_heartbeat_ + kMavlinkHeartbeatPeriod
                          : now + kMavlinkHeartbeatPeriod;
  }
  const bool due = !next_setpoint_ || now >= *next_setpoint_;
  if (send_now_ || due) {
    send_setpoint(now);
    send_now_ = false;
    if (due)  // on the period's grid; a late poll restarts it
      next_setpoint_ = next_setpoint_ && now - *next_setpoint_ < cfg_.setpoint_period ? *next_setpoint_ + cfg_.setpoint_period
                                                                                     : now + cfg_.setpoint_period;
  }
}

void MavlinkFlight::send_setpoint(hal::Time now) {
  mavlink::WorldVelocity v = streamed_at(now);
  if (commanded_at_ && !is_zero(commanded_) && now - *commanded_at_ > cfg_.command_timeout && !timed_out_) {
    ++stats_.command_timeouts;
    timed_out_ = true;
  }
  double heading = 0;
  if (cfg_.frame == mavlink::SetpointFrame::BodyNed) {
    const auto h = heading_();
    if (h && std::isfinite(*h)) {
      heading = *h;
    } else if (!is_zero(v)) {
      ++stats_.no_heading;
      v = {};
    }
  }
  const auto boot_ms = static_cast<uint32_t>(ms(now - started_));
  const auto sp = mavlink::velocity_setpoint(v, cfg_.frame, heading, {cfg_.target_system, cfg_.target_component}, boot_ms);
  send(mavlink::encode({seq_++, cfg_.system_id, cfg_.component_id}, sp));
  ++stats_.setpoints_sent;
}

void MavlinkFlight::send(const std::vector<uint8_t>& frame) {
  const ssize_t n = ::sendto(fd_, frame.data(), frame.size(), MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&*remote_),
                             sizeof(sockaddr_in));
  if (n < 0) {
    ++stats_.send_errors;
    last_send_errno_ = errno;
  }
}

void MavlinkFlight::receive(hal::Time now) {
  std::array<uint8_t, 2048> buf;
  for (;;) {
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t n = ::recvfrom(fd_, buf.data(), buf.size(), MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&from), &len);
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    ++stats_.datagrams_in;
    for (const auto& f : parser_.push_datagram(std::span<const uint8_t>(buf.data(), static_cast<size_t>(n))))
      handle(f, now, from);
  }
}

void MavlinkFlight::handle(const mavlink::Frame& f, hal::Time now, const sockaddr_in& from) {
  const bool from_target = f.sysid == cfg_.target_system && (cfg_.target_component == 0 || f.compid == cfg_.target_component);
  mavlink::Heartbeat hb;
  if (mavlink::unpack(f, hb)) {
    if (!from_target || !mavlink::is_flight_controller(hb)) {
      ++stats_.other_heartbeats;
      return;
    }
    ++stats_.autopilot_heartbeats;
    last_autopilot_heartbeat_ = now;
    mode_ = mavlink::describe(hb);
    if (cfg_.autopilot_address.empty()) remote_ = from;  // reply where the autopilot speaks from
    return;
  }
  mavlink::LocalPositionNed lp;
  if (from_target && mavlink::unpack(f, lp)) {
    ++stats_.local_positions;
    local_position_ = lp;
  }
}

bool MavlinkFlight::wait_readable(hal::Duration timeout) const {
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, static_cast<int>(ms(timeout))) > 0 && (p.revents & POLLIN);
}

std::string MavlinkFlight::link_summary() const {
  const auto now = clock_.now();
  const std::string sys = "autopilot system " + std::to_string(cfg_.target_system);
  if (!last_autopilot_heartbeat_) return "waiting for the HEARTBEAT of " + sys + " on " + endpoint();
  if (!alive_at(now)) return "HEARTBEAT of " + sys + " lost (limit " + std::to_string(ms(cfg_.heartbeat_timeout)) + " ms)";
  std::string s = sys + ": " + mavlink::summary(*mode_);
  if (const auto hint = mavlink::handover_hint(*mode_); !hint.empty()) s += " (" + hint + ")";
  else s += " (following dvlcd's setpoints)";
  return s;
}

std::string MavlinkFlight::status() const {
  const auto now = clock_.now();
  std::string to = "(autopilot address not known yet)";
  if (remote_) {
    char a[INET_ADDRSTRLEN] = {};
    ::inet_ntop(AF_INET, &remote_->sin_addr, a, sizeof a);
    to = std::string(a) + ":" + std::to_string(ntohs(remote_->sin_port));
  }
  const auto v = streamed_at(now);
  char vel[96];
  std::snprintf(vel, sizeof vel, "(%.2f, %.2f, %.2f) m/s yaw %.2f rad/s", v.vx, v.vy, v.vz, v.yaw_rate);
  std::string s = "flight mavlink " + endpoint() + " -> " + to + " frame=" + mavlink::setpoint_frame_name(cfg_.frame) +
                  " " + hal::to_string(state()) + " setpoint " + vel + " sent=" + std::to_string(stats_.setpoints_sent) +
                  " heartbeats in=" + std::to_string(stats_.autopilot_heartbeats) +
                  " out=" + std::to_string(stats_.heartbeats_sent);
  if (stats_.send_errors) s += " send_errors=" + std::to_string(stats_.send_errors) + " (" + std::strerror(last_send_errno_) + ")";
  if (parser_.stats().bad_checksum) s += " bad_crc=" + std::to_string(parser_.stats().bad_checksum);
  s += "; " + (state() == hal::ActuatorState::Fault ? fault() : link_summary());
  return s;
}

}  // namespace dvlc::drivers
