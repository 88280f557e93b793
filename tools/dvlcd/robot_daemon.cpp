#include "tools/dvlcd/robot_daemon.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include <unistd.h>

#include "drivers/camera/video_capture_camera.hpp"
#include "drivers/lidar/vlp16_lidar.hpp"
#include "drivers/odometry/udp_pose_source.hpp"
#include "onboard/daemon/saved_agent_state.hpp"
#include "tools/runner/mission_setup.hpp"
#include "tools/runner/reasoner_factory.hpp"

namespace dvlc::tools {

using nlohmann::json;
using drivers::SetupStatus;
using namespace std::chrono_literals;

namespace {

constexpr hal::Duration kAgentPeriod = 100ms;   // the agent's tick (as the in-process runner)
constexpr hal::Duration kStatusPeriod = 1s;     // status to the world (sim time)
constexpr auto kHelloPeriod = 1s;               // wall, until the world answers
constexpr auto kWorldSilence = 3s;              // wall without a tick: hello again

// The flight driver's settings from the robot YAML: its limits are the motion limits'.
drivers::MavlinkFlightConfig mavlink_config(const onboard::FlightSettings& f, const onboard::RobotConfig& cfg,
                                            const onboard::TeamMember* me) {
  drivers::MavlinkFlightConfig m;
  m.bind_address = f.bind;
  m.port = static_cast<uint16_t>(f.port);
  m.autopilot_address = f.autopilot_host;
  m.autopilot_port = static_cast<uint16_t>(f.autopilot_port);
  m.system_id = static_cast<uint8_t>(f.system_id);
  m.component_id = static_cast<uint8_t>(f.component_id);
  m.target_system = static_cast<uint8_t>(f.target_system);
  m.target_component = static_cast<uint8_t>(f.target_component);
  m.frame = f.frame == onboard::FlightFrame::BodyNed ? drivers::mavlink::SetpointFrame::BodyNed
                                                     : drivers::mavlink::SetpointFrame::LocalNed;
  m.setpoint_period = hal::from_seconds(1.0 / f.setpoint_rate_hz);
  m.heartbeat_timeout = std::chrono::milliseconds(f.heartbeat_timeout_ms);
  m.command_timeout = std::chrono::milliseconds(f.command_timeout_ms);
  m.max_speed = cfg.limits.max_speed > 0 ? cfg.limits.max_speed : (me ? me->max_speed : 1.0);
  m.max_yaw_rate = cfg.limits.max_yaw_rate;
  m.max_accel = me ? me->max_accel : 1.0;
  return m;
}

long long wall_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

RobotDaemon::RobotDaemon(onboard::RobotConfig cfg, onboard::TeamConfig team) : cfg_(std::move(cfg)), team_(std::move(team)) {
  const auto* me = team_.find(cfg_.id);
  drone_ = me && me->description.robot_type == "drone";
}

RobotDaemon::~RobotDaemon() {
  agent_.reset();
  link_.reset();
  auth_.reset();
  dds_.reset();
}

hal::Duration RobotDaemon::control_period() const { return cfg_.hal == onboard::HalBackend::Sim ? 1ms : 10ms; }

onboard::DaemonHooks RobotDaemon::hooks() {
  onboard::DaemonHooks h;
  h.configure = [this] { return configure(); };
  h.activate = [this] { return activate(); };
  h.step = [this](hal::Time now) { step(now); };
  h.quick_stop = [this] { quick_stop(); };
  h.tell_team = [this](const std::string& r) { tell_team(r); };
  h.save_state = [this](onboard::StateStore& s) { save_state(s); };
  h.restore_state = [this](const std::optional<json>& hist, const std::optional<std::vector<uint8_t>>& map) {
    restore_state(hist, map);
  };
  h.status = [this] { return status_line(); };
  // The watchdog is fed only while frames from the drives keep coming in too.
  // The limit in simulation outlasts the world's wait for a dead robot's ack
  // (3 s, during which no drive is stepped); the drives' own 10 ms PDOs and
  // 100 ms heartbeats make 0.5 s a stall on hardware.
  h.register_health = [this](onboard::Watchdog& w) {
    if (!can_) return;
    watchdog_clock_ = &w.clock();
    const auto limit = cfg_.hal == onboard::HalBackend::Sim ? std::chrono::milliseconds(5000) : std::chrono::milliseconds(500);
    w.add_check("can_rx", can_rx_beat_, limit);
    spdlog::info("{}: watchdog also checks the CAN receive path (frames within {} ms)", cfg_.name, limit.count());
  };
  return h;
}

SetupStatus RobotDaemon::configure() {
  const auto st = cfg_.hal == onboard::HalBackend::Sim ? configure_sim() : configure_hardware();
  if (!st) return st;
  try {
    reasoner_name_ = onboard::reasoner_backend_name(cfg_.reasoner.backend);
    reasoner_ = make_reasoner(reasoner_options(cfg_), cfg_.id, *clock_);
  } catch (const std::exception& e) {
    return SetupStatus::failure(cfg_.file + ": reasoner: " + e.what());
  }
  onboard::DdsTeamLinkConfig lc;
  lc.domain_id = cfg_.team.dds_domain;
  lc.self_id = cfg_.id;
  for (const auto& r : team_.robots) lc.team.push_back(r.description.id);
  lc.team.push_back(kOperatorId);
  lc.team.push_back(kStatusOperatorId);
  lc.cyclone_config = cfg_.team.cyclonedds_config;
  std::string err;
  dds_ = onboard::DdsTeamLink::open(lc, *clock_, &err);
  if (!dds_) return SetupStatus::failure(err);
  if (!cfg_.team.fleet_key_file.empty()) {
    onboard::AuthOptions ao;
    for (const auto& r : team_.robots) ao.team.push_back(r.description.id);
    ao.team.push_back(kOperatorId);  // dvlc mission / launch --fleet-key seal as the operator (dvlc status only listens)
    const hal::Clock& fleet_clock = cfg_.hal == onboard::HalBackend::Sim ? *clock_ : static_cast<const hal::Clock&>(realtime_);
    auth_ = onboard::AuthenticatedTeamLink::open(*dds_, cfg_.team.fleet_key_file, fleet_clock, ao, &err);
    if (!auth_) return SetupStatus::failure(cfg_.file + ": team.fleet_key_file: " + err);
    spdlog::info("{}: team messages authenticated (fleet key {}, {} clock, max age {} s)", cfg_.name,
                 auth_->fingerprint(), cfg_.hal == onboard::HalBackend::Sim ? "sim" : "system",
                 std::chrono::duration_cast<std::chrono::seconds>(ao.max_age).count());
  }
  // The operator's mission behind the authentication: with a fleet key only a sealed one is taken.
  onboard::TeamLink& checked = auth_ ? static_cast<onboard::TeamLink&>(*auth_) : *dds_;
  link_ = std::make_unique<OperatorTeamLink>(checked, [this](const std::string& m) {
    if (!agent_ || agent_->status().phase != onboard::Phase::WaitMission) return;
    spdlog::info("{}: mission from the operator: \"{}\"", cfg_.name, m);
    pending_mission_ = m;
  });
  agent_ = std::make_unique<onboard::Agent>(onboard::to_agent_config(cfg_, team_), hal_, *reasoner_, team_link(),
                                            [this](const onboard::AgentEvent& e) { on_event(e); });
  spdlog::info("{}: agent ready (team domain {}, {} teammates, reasoner {})", cfg_.name, lc.domain_id,
               team_.robots.size() - 1, reasoner_name_);
  apply_saved_state();
  if (remote_)
    hello_ = json{{"type", drone_ ? "drone" : "mobile_manipulator"}, {"pid", static_cast<int>(getpid())}, {"name", cfg_.name}}
                 .dump();
  return SetupStatus::success();
}

SetupStatus RobotDaemon::configure_sim() {
  const auto* me = team_.find(cfg_.id);
  sim::RemoteRobotConfig rc;
  rc.link.domain_id = cfg_.sim.dds_domain;
  rc.link.cyclone_config = cfg_.team.cyclonedds_config;
  rc.id = cfg_.id;
  rc.body = drone_ ? sim::RemoteBody::Drone : sim::RemoteBody::MobileManipulator;
  for (const auto& c : cfg_.sensors.cameras) rc.cameras.push_back(c.info());
  if (rc.cameras.empty())
    for (const char* n : {"front", "left", "back", "right"}) rc.cameras.push_back(hal::CameraInfo{n});
  rc.lidar_max_range = cfg_.sensors.lidar.max_range;
  rc.lidar_mount_height = cfg_.sensors.lidar.mount_height;
  rc.max_speed = cfg_.limits.max_speed > 0 ? cfg_.limits.max_speed : (me ? me->max_speed : 1.0);
  rc.max_accel = me ? me->max_accel : 1.0;
  rc.max_yaw_rate = cfg_.limits.max_yaw_rate;
  rc.body_radius = me ? me->radius : 0.3;
  rc.with_actuators = !cfg_.can.has_value();
  std::string err;
  remote_ = sim::RemoteRobot::open(rc, &err);
  if (!remote_) return SetupStatus::failure(err);
  clock_ = &remote_->clock();
  hal_ = remote_->hal();
  if (cfg_.can) {
    const auto can = onboard::effective_can_config(cfg_);
    auto opened = drivers::CanActuators::open(can, *clock_, /*enable_when_configured=*/false);  // enabled at activate
    if (!opened.actuators) return SetupStatus::failure(cfg_.file + ": can: " + opened.status.message);
    can_ = std::move(opened.actuators);
    hal_.base = can_->base();
    hal_.arm = can_->arm();
    if (can.arm) hal_.arm_model = can.arm->model;
    spdlog::info("{}: CAN actuators on {} ({})", cfg_.name, can.bus_uri, can_->status());
  } else if (!drone_) {
    spdlog::info("{}: base and arm over the simulator link (no can: section)", cfg_.name);
  }
  return SetupStatus::success();
}

SetupStatus RobotDaemon::configure_hardware() {
  clock_ = &steady_;
  hal_ = hal::RobotHal{};
  hal_.clock = &steady_;
  const auto* me = team_.find(cfg_.id);
  hal_.body_radius = me ? me->radius : 0.3;
  if (drone_) {  // the autopilot over MAVLink; the pose still comes from the odometry input below
    if (!cfg_.flight) return SetupStatus::failure(cfg_.file + ": flight: missing (a drone on hal: hardware needs it)");
    SetupStatus fs;
    flight_.reset();  // its port, before a second configure binds it again
    flight_ = drivers::MavlinkFlight::open(mavlink_config(*cfg_.flight, cfg_, me), steady_, fs, [this]() -> std::optional<double> {
      const auto p = pose_ ? pose_->latest() : std::nullopt;
      return p ? std::optional<double>(p->pose.yaw) : std::nullopt;
    });
    if (!flight_) return SetupStatus::failure(cfg_.file + ": " + fs.message);
    hal_.flight = flight_.get();
    spdlog::info("{}: {}", cfg_.name, flight_->status());
  }
  if (cfg_.can) {
    auto opened = drivers::CanActuators::open(onboard::effective_can_config(cfg_), steady_, /*enable_when_configured=*/false);
    if (!opened.actuators) return SetupStatus::failure(cfg_.file + ": can: " + opened.status.message);
    can_ = std::move(opened.actuators);
    hal_.base = can_->base();
    hal_.arm = can_->arm();
    if (cfg_.can->arm) hal_.arm_model = cfg_.can->arm->model;
  }
  const auto& ls = cfg_.sensors.lidar;
  if (ls.driver != onboard::LidarDriver::Vlp16) return SetupStatus::failure(cfg_.file + ": sensors.lidar.driver: hal: hardware needs vlp16");
  drivers::Vlp16LidarConfig lc;
  lc.bind_address = ls.bind;
  lc.port = static_cast<uint16_t>(ls.port);
  lc.min_range = ls.min_range;
  lc.max_range = ls.max_range;
  lc.mount_height = ls.mount_height;
  SetupStatus st;
  lidar_ = drivers::Vlp16Lidar::open(lc, steady_, st);
  if (!lidar_) return SetupStatus::failure(cfg_.file + ": sensors.lidar: " + st.message);
  hal_.lidar = lidar_.get();
  for (const auto& c : cfg_.sensors.cameras) {
    drivers::VideoCaptureConfig vc;
    vc.info = c.info();
    vc.source = c.source();
    auto cam = drivers::VideoCaptureCamera::open(vc, steady_, st);
    if (!cam) return SetupStatus::failure(cfg_.file + ": sensors.cameras." + c.name + ": " + st.message);
    hal_.cameras.push_back(cam.get());
    cameras_.push_back(std::move(cam));
  }
  const auto& os = cfg_.sensors.odometry;
  if (os.source != onboard::OdometrySource::Udp) return SetupStatus::failure(cfg_.file + ": sensors.odometry.source: hal: hardware needs udp");
  drivers::UdpPoseSourceConfig pc;
  pc.bind_address = os.bind;
  pc.port = static_cast<uint16_t>(os.port);
  pc.staleness = std::chrono::milliseconds(os.staleness_ms);
  pose_ = drivers::UdpPoseSource::open(pc, steady_, st);
  if (!pose_) return SetupStatus::failure(cfg_.file + ": sensors.odometry: " + st.message);
  hal_.pose = pose_.get();
  return SetupStatus::success();
}

SetupStatus RobotDaemon::activate() {
  started_wall_ = std::chrono::steady_clock::now();
  std::printf("LIFECYCLE robot=%d active wall_ms=%lld\n", cfg_.id, wall_ms());  // for the SIGTERM test
  std::fflush(stdout);
  // The CAN drives were configured (they report) but held disabled while
  // inactive; enabled now (at once, or as soon as their configuration ends).
  // The agent moves nothing before a mission.
  if (can_) {
    can_->enable();
    spdlog::info("{}: CAN drives enabled ({})", cfg_.name, can_->status());
  }
  return SetupStatus::success();
}

void RobotDaemon::cycle() {
  if (can_) poll_can();
  if (pending_mission_) {
    agent_->start_mission(*pending_mission_);
    pending_mission_.reset();
  }
  const bool was_done = agent_->done();
  agent_->tick();
  log_rejections();
  poll_teammates();
  if (remote_ && (clock_->now() >= next_status_ || agent_->done() != was_done)) {
    remote_->send_status(status_json(false).dump());
    next_status_ = clock_->now() + kStatusPeriod;
  }
}

void RobotDaemon::step(hal::Time now) {
  if (stopped_ || !agent_) return;
  // Teammates' health on every loop, not only when the world ticks (a world
  // waiting for a dead robot's ack must not delay noticing it).
  dds_->poll();
  poll_teammates();
  if (remote_) {
    // Hello until the world answers with ticks, and again when it falls
    // silent (a restarted world); it is waited for, not required at start.
    const auto wall = std::chrono::steady_clock::now();
    if (!remote_->ended() && wall - last_tick_wall_ > kWorldSilence && wall >= next_hello_wall_) {
      if (remote_->world_seen() && !silence_logged_) {
        spdlog::warn("{}: no tick from dvlc-world for {} s (sim domain {}): saying hello again", cfg_.name,
                     std::chrono::duration_cast<std::chrono::seconds>(kWorldSilence).count(), cfg_.sim.dds_domain);
        silence_logged_ = true;
      }
      remote_->hello(hello_);
      next_hello_wall_ = wall + kHelloPeriod;
      if (!remote_->world_seen() && wall - started_wall_ > std::chrono::duration<double>(cfg_.sim.world_timeout_s) &&
          !timeout_logged_) {
        spdlog::error("{}: no tick from dvlc-world on sim domain {} within {:.0f} s (is dvlc-world --scenario ... "
                      "running with the same Cyclone config?); still waiting",
                      cfg_.name, cfg_.sim.dds_domain, cfg_.sim.world_timeout_s);
        timeout_logged_ = true;
      }
    }
    int handled = 0;
    while (handled < 4 && remote_->next_tick(handled == 0 ? hal::Duration(20ms) : hal::Duration::zero())) {
      if (!remote_->world_seen() || handled == 0) last_tick_wall_ = std::chrono::steady_clock::now();
      if (remote_->stats().ticks == 1)
        spdlog::info("{}: world seen on sim domain {} (tick {}, sim {:.1f} s)", cfg_.name, cfg_.sim.dds_domain,
                     remote_->tick(), hal::to_seconds(clock_->now()));
      silence_logged_ = false;
      cycle();
      remote_->finish_tick();
      ++handled;
    }
    if (remote_->ended() && !final_sent_) {
      agent_->halt();
      remote_->send_status(status_json(true).dump());
      final_sent_ = true;
      spdlog::info("{}: the world ended the mission ({}); {} team bytes sent", cfg_.name, remote_->end_reason(),
                   dds_->stats().bytes_sent);
    }
    return;
  }
  if (can_) poll_can();
  if (flight_) poll_flight();
  if (now >= next_cycle_) {
    cycle();
    next_cycle_ = now + kAgentPeriod;
  }
}

void RobotDaemon::poll_can() {
  can_->poll();
  const uint64_t in = can_->master().stats().frames_in;
  if (in > can_frames_seen_ && watchdog_clock_) can_rx_beat_.beat(watchdog_clock_->now());
  can_frames_seen_ = in;
}

void RobotDaemon::poll_flight() {
  constexpr hal::Duration kFaultReminder = 30s;
  flight_->poll();
  const auto now = steady_.now();
  const std::string note = flight_->link_summary();
  const bool fault = flight_->state() == hal::ActuatorState::Fault;
  if (note == flight_note_ && !(fault && now - flight_warned_ >= kFaultReminder)) return;
  if (fault) spdlog::warn("{}: {}", cfg_.name, flight_->fault());
  else spdlog::info("{}: {}", cfg_.name, note);
  flight_note_ = note;
  flight_warned_ = now;
}

void RobotDaemon::poll_teammates() {
  for (const auto& e : dds_->take_teammate_events()) {
    if (e.robot == kOperatorId || e.robot == kStatusOperatorId) continue;
    spdlog::warn("{}: teammate {} {} (team link)", cfg_.name, e.robot, onboard::to_string(e.kind));
    std::printf("TEAMMATE robot=%d event=%s wall_ms=%lld sim_s=%.2f\n", e.robot, onboard::to_string(e.kind), wall_ms(),
                hal::to_seconds(clock_->now()));
    std::fflush(stdout);
    if (agent_ && e.kind != onboard::TeammateEvent::Kind::Joined) agent_->teammate_lost(e.robot);
  }
}

void RobotDaemon::on_event(const onboard::AgentEvent& e) {
  using K = onboard::AgentEventKind;
  if (e.kind == K::Discovery || e.kind == K::Termination || e.kind == K::DoorOpened || e.kind == K::AssistAccept)
    spdlog::info("{}: {} {} at ({:.1f}, {:.1f}), sim {:.1f} s", cfg_.name, onboard::to_string(e.kind), e.detail,
                 e.position.x, e.position.y, hal::to_seconds(e.time));
  if (remote_) remote_->send_event(event_to_json(e).dump());
}

void RobotDaemon::quick_stop() {
  if (stopped_) return;
  stopped_ = true;
  if (agent_) agent_->halt();
  if (hal_.flight) hal_.flight->hover();
  if (hal_.base) hal_.base->stop();
  if (hal_.arm) hal_.arm->stop();
  if (can_) can_->poll();
  if (flight_) flight_->poll();  // the hover goes out now
  if (remote_) {
    remote_->finish_tick();  // the hover/stop with the open tick, if any
    remote_->send_status(status_json(true).dump());
    remote_->send_bye("quick stop");
  }
}

void RobotDaemon::tell_team(const std::string& reason) {
  if (!dds_ || !agent_) return;
  onboard::RobotStateMsg s;
  const auto st = agent_->status();
  s.pose = st.pose;
  s.mode = "idle";
  s.steps = st.steps;
  team_link().publish(s);
  spdlog::info("{}: told the team it stops ({}); {} team bytes sent", cfg_.name, reason, dds_->stats().bytes_sent);
}

void RobotDaemon::restore_state(const std::optional<json>& hist, const std::optional<std::vector<uint8_t>>& map) {
  if (!hist || !hist->is_object()) return;
  restored_ = *hist;
  std::string err;
  saved_ = onboard::SavedAgentState::parse(*hist, map, &err);
  if (!saved_) spdlog::error("{}: saved state under {} not restored: {}", cfg_.name, cfg_.state_dir, err);
}

void RobotDaemon::apply_saved_state() {
  if (!saved_) return;
  std::string err;
  if (!saved_->apply(*agent_, &err)) spdlog::warn("{}: {}", cfg_.name, err);
  // What the agent holds now (not what the files said): the SIGTERM test compares it with the files.
  const std::string now = onboard::SavedAgentState::of(*agent_).summary();
  spdlog::info("{}: restored history, map and step count (start {}): {}", cfg_.name, restored_.value("starts", 0) + 1, now);
  std::printf("RESTORED robot=%d %s\n", cfg_.id, now.c_str());
  std::fflush(stdout);
  saved_.reset();
}

void RobotDaemon::save_state(onboard::StateStore& store) {
  json h = restored_.is_object() ? restored_ : json::object();
  h["robot"] = cfg_.id;
  h["starts"] = h.value("starts", 0) + 1;
  if (agent_) {
    const auto st = onboard::SavedAgentState::of(*agent_);
    const json saved = st.history_json();  // items() of a named object, not of a temporary
    for (const auto& [k, v] : saved.items()) h[k] = v;
    if (auto r = store.save_map(st.map_bytes()); !r) spdlog::error("{}", r.message);
    spdlog::info("{}: saved {}", cfg_.name, st.summary());
  }
  if (auto r = store.save_history(h); !r) spdlog::error("{}", r.message);
}

json RobotDaemon::status_json(bool final) const {
  const auto st = agent_->status();
  json j{{"robot", cfg_.id},
         {"name", cfg_.name},
         {"steps", st.steps},
         {"mode", onboard::to_string(st.mode)},
         {"phase", onboard::to_string(st.phase)},
         {"done", agent_->done()},
         {"mission_started_s", agent_->mission_started_s() ? json(*agent_->mission_started_s()) : json()},
         {"has_target", st.target.has_value()},
         {"bytes_sent", dds_->stats().bytes_sent},
         {"bytes_received", dds_->stats().bytes_received},
         {"reasoner", reasoner_name_},
         {"policy", cfg_.policy == onboard::Policy::Dvlc ? "dvlc" : "greedy"},
         {"live_teammates", dds_->live_teammates()},
         {"final", final}};
  json sent = json::object(), received = json::object();
  for (size_t i = 0; i < onboard::kTeamTopicCount; ++i) {
    const auto& c = dds_->dds_stats().by_topic[i];
    const char* name = onboard::topic_name(static_cast<onboard::TeamTopic>(i));
    sent[name] = c.bytes_sent;
    received[name] = c.bytes_received;
  }
  j["bytes_sent_by_topic"] = sent;
  j["bytes_received_by_topic"] = received;
  j.update(vlm_status_json(reasoner_->stats()));  // vlm_calls ... vlm_retries, reasoning_s (mission_setup.hpp)
  if (auth_) {
    const auto& a = auth_->auth_stats();
    j["auth"] = {{"accepted", a.accepted},   {"rejected", a.rejected()},   {"unsigned", a.unsigned_messages},
                 {"malformed", a.malformed}, {"bad_mac", a.bad_mac},       {"wrong_sender", a.wrong_sender},
                 {"replayed", a.replayed},   {"stale", a.stale}};
  }
  return j;
}

void RobotDaemon::log_rejections() {
  if (!auth_) return;
  const auto& a = auth_->auth_stats();
  if (a.rejected() == rejections_logged_) return;
  spdlog::warn("{}: AUTH rejected {} team message(s) (rejected={} unsigned={} malformed={} bad_mac={} wrong_sender={} "
               "replayed={} stale={}; last: {})",
               cfg_.name, a.rejected() - rejections_logged_, a.rejected(), a.unsigned_messages, a.malformed, a.bad_mac,
               a.wrong_sender, a.replayed, a.stale, a.last_rejection);
  rejections_logged_ = a.rejected();
}

std::string RobotDaemon::status_line() const {
  if (!agent_) return "configuring";
  const auto st = agent_->status();
  return fmt::format("{} {} steps={} team_bytes={} sim={:.0f}s", onboard::to_string(st.phase), onboard::to_string(st.mode),
                     st.steps, dds_ ? dds_->stats().bytes_sent : 0, hal::to_seconds(clock_->now())) +
         (flight_ ? std::string(" flight=") + hal::to_string(flight_->state()) : "");
}

}  // namespace dvlc::tools
