// MavlinkFlight on loopback against a fake autopilot (a UDP socket speaking
// MAVLink 2): our heartbeat, the setpoint stream and its ENU -> NED
// conversion, the clamp, hover, the command and heartbeat timeouts.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <numbers>

#include "drivers/flight/mavlink_flight.hpp"
#include "hal/manual_clock.hpp"

using namespace dvlc;
using namespace dvlc::drivers;
using namespace dvlc::drivers::mavlink;
using namespace std::chrono_literals;

namespace {

using Bytes = std::vector<uint8_t>;

// The autopilot's side: PX4 SITL's onboard link as a socket on loopback.
class FakeAutopilot {
 public:
  FakeAutopilot() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
  }
  ~FakeAutopilot() { ::close(fd_); }
  uint16_t port() const { return port_; }

  void send_to(uint16_t port, const Bytes& b) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    ASSERT_EQ(::sendto(fd_, b.data(), b.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a), ssize_t(b.size()));
  }
  // PX4, quadrotor, armed, OFFBOARD, from system `sysid` component 1.
  void heartbeat(uint16_t to, uint8_t sysid = 1, uint8_t type = 2, uint8_t autopilot = kMavAutopilotPx4) {
    Heartbeat hb;
    hb.type = type;
    hb.autopilot = autopilot;
    hb.base_mode = kModeFlagCustomModeEnabled | kModeFlagSafetyArmed;
    hb.custom_mode = uint32_t(kPx4MainModeOffboard) << 16;
    hb.system_status = kMavStateActive;
    send_to(to, encode({seq_++, sysid, 1}, hb));
  }
  // Every frame that arrives within `wait` of the last one.
  std::vector<Frame> receive(std::chrono::milliseconds wait = 30ms) {
    std::vector<Frame> out;
    for (;;) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(wait.count())) <= 0) break;
      uint8_t buf[512];
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) break;
      for (auto& f : parser_.push_datagram(std::span<const uint8_t>(buf, static_cast<size_t>(n)))) out.push_back(f);
    }
    return out;
  }
  const FrameParserStats& parser_stats() const { return parser_.stats(); }

 private:
  int fd_ = -1;
  uint16_t port_ = 0;
  uint8_t seq_ = 0;
  FrameParser parser_;
};

std::vector<SetPositionTargetLocalNed> setpoints(const std::vector<Frame>& frames) {
  std::vector<SetPositionTargetLocalNed> out;
  for (const auto& f : frames) {
    SetPositionTargetLocalNed s;
    if (unpack(f, s)) out.push_back(s);
  }
  return out;
}

std::vector<Heartbeat> heartbeats(const std::vector<Frame>& frames) {
  std::vector<Heartbeat> out;
  for (const auto& f : frames) {
    Heartbeat h;
    if (unpack(f, h)) out.push_back(h);
  }
  return out;
}

struct Rig {
  hal::ManualClock clock{hal::Time(5s)};
  FakeAutopilot ap;
  std::unique_ptr<MavlinkFlight> flight;

  explicit Rig(MavlinkFlightConfig cfg = {}, MavlinkFlight::HeadingSource heading = {}, bool configure_remote = true) {
    cfg.bind_address = "127.0.0.1";
    cfg.port = 0;
    if (configure_remote) {
      cfg.autopilot_address = "127.0.0.1";
      cfg.autopilot_port = ap.port();
    }
    SetupStatus st;
    flight = MavlinkFlight::open(cfg, clock, st, std::move(heading));
    EXPECT_TRUE(st.ok) << st.message;
  }
  // The fake's heartbeat, read by the driver.
  void beat() {
    ap.heartbeat(flight->port());
    ASSERT_TRUE(flight->wait_readable(500ms));
    flight->poll();
  }
  // Runs the driver for `d` in 10 ms steps (the daemon's loop), re-commanding
  // `v` every 100 ms (the agent's tick) when given.
  void run(hal::Duration d, std::optional<WorldVelocity> v = std::nullopt) {
    for (hal::Duration t{0}; t < d; t += 10ms) {
      if (v && t % 100ms == hal::Duration(0)) flight->command(v->vx, v->vy, v->vz, v->yaw_rate);
      flight->poll();
      clock.advance(10ms);
    }
  }
};

}  // namespace

TEST(MavlinkFlight, WithoutAutopilotItFaultsAndSaysWhy) {
  Rig r;
  r.flight->poll();
  EXPECT_EQ(r.flight->state(), hal::ActuatorState::Fault);
  EXPECT_NE(r.flight->fault().find("no HEARTBEAT from the autopilot (system 1)"), std::string::npos) << r.flight->fault();
  EXPECT_NE(r.flight->fault().find("mavlink-router"), std::string::npos);
  // Our heartbeat and a zero setpoint go out anyway (PX4 needs the stream
  // before it accepts OFFBOARD); a command is not passed on while faulted.
  r.flight->command(1, 0, 0, 0);
  r.run(200ms);
  const auto frames = r.ap.receive();
  const auto hbs = heartbeats(frames);
  ASSERT_EQ(hbs.size(), 1u);
  EXPECT_EQ(hbs[0].type, kMavTypeOnboardController);
  EXPECT_EQ(hbs[0].autopilot, kMavAutopilotInvalid);
  EXPECT_EQ(frames[0].sysid, 1);
  EXPECT_EQ(frames[0].compid, kCompIdOnboardComputer);
  const auto sps = setpoints(frames);
  ASSERT_GE(sps.size(), 4u);
  for (const auto& s : sps) EXPECT_EQ(s.vy, 0.0f);
  EXPECT_NE(r.flight->status().find("no HEARTBEAT"), std::string::npos);
}

TEST(MavlinkFlight, StreamsHeartbeatAndNedSetpointsAtTheConfiguredRates) {
  Rig r;
  r.beat();
  EXPECT_EQ(r.flight->state(), hal::ActuatorState::Ready);
  EXPECT_EQ(r.flight->fault(), "");
  ASSERT_TRUE(r.flight->autopilot().has_value());
  EXPECT_EQ(mavlink::summary(*r.flight->autopilot()), "PX4 armed OFFBOARD");
  EXPECT_NE(r.flight->link_summary().find("following dvlcd's setpoints"), std::string::npos);
  // East 0.6 m/s, north 0.8 m/s, climbing 0.2 m/s, turning left 0.3 rad/s, for 1 s of the daemon's loop.
  for (int i = 0; i < 2; ++i) {
    r.run(500ms, WorldVelocity{0.6, 0.8, 0.2, 0.3});
    r.ap.heartbeat(r.flight->port());
  }
  EXPECT_EQ(r.flight->state(), hal::ActuatorState::Moving);
  const auto frames = r.ap.receive();
  const auto sps = setpoints(frames);
  EXPECT_EQ(sps.size(), 20u);  // 20 Hz: at 5.00 s (first poll), 5.05, ..., 5.95
  EXPECT_EQ(sps.front().vx, 0.0f);  // before the first command
  EXPECT_EQ(heartbeats(frames).size(), 1u);  // 1 Hz
  const auto& s = sps.back();
  EXPECT_EQ(s.coordinate_frame, kMavFrameLocalNed);
  EXPECT_EQ(s.type_mask, kTypeMaskVelocityYawRate);
  EXPECT_EQ(s.target_system, 1);
  EXPECT_EQ(s.target_component, 1);
  EXPECT_FLOAT_EQ(s.vx, 0.8f);   // north
  EXPECT_FLOAT_EQ(s.vy, 0.6f);   // east
  EXPECT_FLOAT_EQ(s.vz, -0.2f);  // down
  EXPECT_FLOAT_EQ(s.yaw_rate, -0.3f);
  EXPECT_GT(s.time_boot_ms, sps.front().time_boot_ms);
  EXPECT_EQ(r.ap.parser_stats().bad_checksum, 0u);
  // Sequence numbers go up by one per frame.
  for (size_t i = 1; i < frames.size(); ++i) EXPECT_EQ(uint8_t(frames[i].seq), uint8_t(frames[i - 1].seq + 1));
}

TEST(MavlinkFlight, ClampsToItsLimits) {
  MavlinkFlightConfig cfg;
  cfg.max_speed = 1.5;
  cfg.max_climb_rate = 0.5;
  cfg.max_yaw_rate = 1.0;
  Rig r(cfg);
  r.beat();
  r.flight->command(3.0, 4.0, 2.0, -5.0);  // 5 m/s horizontally
  EXPECT_EQ(r.flight->stats().clamped, 1u);
  r.ap.receive(5ms);
  r.run(60ms);
  const auto sps = setpoints(r.ap.receive());
  ASSERT_FALSE(sps.empty());
  const auto& s = sps.back();
  EXPECT_FLOAT_EQ(s.vy, 0.9f);   // east: 3 * 1.5 / 5
  EXPECT_FLOAT_EQ(s.vx, 1.2f);   // north: 4 * 1.5 / 5
  EXPECT_FLOAT_EQ(s.vz, -0.5f);
  EXPECT_FLOAT_EQ(s.yaw_rate, 1.0f);
  EXPECT_NEAR(std::hypot(s.vx, s.vy), 1.5, 1e-6);
  EXPECT_EQ(r.flight->max_speed(), 1.5);
  // A non-finite command is refused: hover.
  r.flight->command(std::nan(""), 0, 0, 0);
  EXPECT_EQ(r.flight->stats().refused, 1u);
  EXPECT_EQ(r.flight->state(), hal::ActuatorState::Ready);
}

TEST(MavlinkFlight, HoverSendsZeroVelocityAtOnce) {
  Rig r;
  r.beat();
  r.run(200ms, WorldVelocity{1.0, 0, 0, 0});
  r.flight->poll();  // what is due at this instant goes out now
  r.ap.receive(5ms);
  r.flight->hover();
  r.flight->poll();  // no time passes: the stop does not wait for the next period
  const auto sps = setpoints(r.ap.receive());
  ASSERT_EQ(sps.size(), 1u);
  EXPECT_EQ(sps[0].vx, 0.0f);
  EXPECT_EQ(sps[0].vy, 0.0f);
  EXPECT_EQ(sps[0].type_mask, kTypeMaskVelocityYawRate);  // a velocity setpoint, still streamed
  EXPECT_EQ(r.flight->state(), hal::ActuatorState::Ready);
  r.run(200ms);
  for (const auto& s : setpoints(r.ap.receive())) EXPECT_EQ(s.vy, 0.0f);
}

TEST(MavlinkFlight, StalledCommandsDecayToHover) {
  Rig r;
  r.beat();
  r.flight->command(0, 1.0, 0, 0);
  r.run(400ms);
  EXPECT_EQ(r.flight->state(), hal::ActuatorState::Moving);
  r.run(200ms);  // 600 ms since the command, limit 500 ms
  EXPECT_EQ(r.flight->state(), hal::ActuatorState::Ready);
  EXPECT_EQ(r.flight->stats().command_timeouts, 1u);
  const auto sps = setpoints(r.ap.receive());
  ASSERT_GE(sps.size(), 10u);
  EXPECT_FLOAT_EQ(sps[2].vx, 1.0f);
  EXPECT_EQ(sps.back().vx, 0.0f);
}

TEST(MavlinkFlight, HeartbeatTimeoutIsAFaultAndStopsTheCommand) {
  Rig r;
  r.beat();
  r.run(1400ms, WorldVelocity{0.5, 0, 0, 0});
  EXPECT_EQ(r.flight->state(), hal::ActuatorState::Moving);
  r.run(200ms, WorldVelocity{0.5, 0, 0, 0});  // 1.6 s without a heartbeat, limit 1.5 s
  EXPECT_EQ(r.flight->state(), hal::ActuatorState::Fault);
  EXPECT_NE(r.flight->fault().find("lost"), std::string::npos) << r.flight->fault();
  EXPECT_NE(r.flight->fault().find("1500 ms"), std::string::npos);
  EXPECT_NE(r.flight->link_summary().find("lost"), std::string::npos);
  r.ap.receive(5ms);
  r.run(100ms, WorldVelocity{0.5, 0, 0, 0});
  for (const auto& s : setpoints(r.ap.receive())) EXPECT_EQ(s.vy, 0.0f);  // zero while faulted
  r.beat();  // back
  r.run(100ms, WorldVelocity{0.5, 0, 0, 0});
  EXPECT_EQ(r.flight->state(), hal::ActuatorState::Moving);
  EXPECT_EQ(r.flight->fault(), "");
  const auto sps = setpoints(r.ap.receive());
  ASSERT_FALSE(sps.empty());
  EXPECT_FLOAT_EQ(sps.back().vy, 0.5f);
}

TEST(MavlinkFlight, OnlyTheTargetAutopilotsHeartbeatCounts) {
  Rig r;
  r.ap.heartbeat(r.flight->port(), 255, kMavTypeGcs, kMavAutopilotInvalid);  // QGroundControl
  r.ap.heartbeat(r.flight->port(), 2);                                      // another vehicle
  r.ap.heartbeat(r.flight->port(), 1, kMavTypeOnboardController, kMavAutopilotGeneric);  // another companion
  Bytes corrupt;
  {
    Heartbeat hb;
    hb.type = 2;
    hb.autopilot = kMavAutopilotPx4;
    corrupt = encode({0, 1, 1}, hb);
    corrupt[14] ^= 0x01;  // bad checksum
  }
  r.ap.send_to(r.flight->port(), corrupt);
  for (int i = 0; i < 4 && r.flight->stats().other_heartbeats + r.flight->parser_stats().bad_checksum < 4; ++i) {
    r.flight->wait_readable(200ms);
    r.flight->poll();
  }
  EXPECT_EQ(r.flight->stats().other_heartbeats, 3u);
  EXPECT_EQ(r.flight->parser_stats().bad_checksum, 1u);
  EXPECT_EQ(r.flight->stats().autopilot_heartbeats, 0u);
  EXPECT_EQ(r.flight->state(), hal::ActuatorState::Fault);
  r.beat();
  EXPECT_EQ(r.flight->state(), hal::ActuatorState::Ready);
}

TEST(MavlinkFlight, LearnsWhereTheAutopilotSpeaksFrom) {
  Rig r({}, {}, /*configure_remote=*/false);
  r.run(100ms);
  EXPECT_TRUE(r.ap.receive(20ms).empty());  // nowhere to send yet
  r.beat();
  r.run(100ms);
  const auto frames = r.ap.receive();
  EXPECT_EQ(heartbeats(frames).size(), 1u);
  EXPECT_GE(setpoints(frames).size(), 2u);
}

TEST(MavlinkFlight, BodyFrameRotatesByTheHeading) {
  MavlinkFlightConfig cfg;
  cfg.frame = SetpointFrame::BodyNed;
  std::optional<double> heading = std::numbers::pi / 2;  // facing north
  Rig r(cfg, [&heading] { return heading; });
  r.beat();
  r.ap.receive(5ms);
  r.run(100ms, WorldVelocity{1.0, 0, 0, 0});  // east: to the right
  auto sps = setpoints(r.ap.receive());
  ASSERT_FALSE(sps.empty());
  EXPECT_EQ(sps.back().coordinate_frame, kMavFrameBodyNed);
  EXPECT_NEAR(sps.back().vx, 0.0, 1e-6);
  EXPECT_NEAR(sps.back().vy, 1.0, 1e-6);
  heading.reset();  // odometry stale: no heading, no motion
  r.run(100ms, WorldVelocity{1.0, 0, 0, 0});
  sps = setpoints(r.ap.receive());
  ASSERT_FALSE(sps.empty());
  EXPECT_EQ(sps.back().vy, 0.0f);
  EXPECT_GT(r.flight->stats().no_heading, 0u);
  // Without a heading source the body frame cannot be opened.
  SetupStatus st;
  EXPECT_EQ(MavlinkFlight::open(cfg, r.clock, st), nullptr);
  EXPECT_NE(st.message.find("body_ned"), std::string::npos);
}

TEST(MavlinkFlight, OpenReportsBadAddressesAndBusyPorts) {
  hal::ManualClock clock;
  SetupStatus st;
  MavlinkFlightConfig cfg;
  cfg.bind_address = "localhost";
  EXPECT_EQ(MavlinkFlight::open(cfg, clock, st), nullptr);
  EXPECT_NE(st.message.find("not an IPv4 address"), std::string::npos);
  cfg.bind_address = "127.0.0.1";
  cfg.port = 0;
  auto a = MavlinkFlight::open(cfg, clock, st);
  ASSERT_TRUE(a) << st.message;
  cfg.port = a->port();
  EXPECT_EQ(MavlinkFlight::open(cfg, clock, st), nullptr);
  EXPECT_NE(st.message.find("cannot bind UDP 127.0.0.1:" + std::to_string(a->port())), std::string::npos) << st.message;
  cfg.port = 0;
  cfg.autopilot_address = "10.0.0.300";
  cfg.autopilot_port = 14580;
  EXPECT_EQ(MavlinkFlight::open(cfg, clock, st), nullptr);
  EXPECT_NE(st.message.find("autopilot"), std::string::npos);
}
