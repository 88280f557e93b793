#include "tools/dvlc-world/world_server.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <thread>

#include "drivers/arm/can_arm.hpp"
#include "drivers/can/steady_clock.hpp"
#include "onboard/daemon/sd_notify.hpp"
#include "onboard/daemon/watchdog.hpp"
#include "onboard/daemon/robot_config.hpp"
#include "sim_hal/devices/sim_can_drives.hpp"
#include "sim_hal/world/world.hpp"
#include "tools/dvlc-world/drive_trace.hpp"
#include "tools/runner/mission_runner.hpp"
#include "tools/runner/mission_setup.hpp"

namespace dvlc::tools {

namespace fs = std::filesystem;
using nlohmann::json;
using Steady = std::chrono::steady_clock;

namespace {

double secs(Steady::duration d) { return std::chrono::duration<double>(d).count(); }

struct Slot {
  int id = 0;
  std::unique_ptr<sim::SimRobot> robot;
  std::unique_ptr<sim::SimCanDrives> can;
  double wheel_radius = 0.1, track_width = 0.5;
  bool connected = false, live = false;
  uint64_t acked = 0;
  uint64_t dead_at_tick = 0;  // the tick at which it was last presumed dead
  std::vector<hal::Time> camera_sent;
  json status = json::object();
  bool final_status = false;
  int deaths = 0, rejoins = 0;
};

class WorldServer {
 public:
  explicit WorldServer(const WorldServerOptions& opt) : opt_(opt) {}
  int run();

 private:
  void setup();
  void handle(const sim::SimMessage& m);
  void send_frame(Slot& s, uint64_t tick);
  void step_world();
  void hold(Slot& s);
  bool all_done() const;
  void progress(bool force);
  json report(double wall_s);

  WorldServerOptions opt_;
  sim::Scenario sc_;
  onboard::TeamConfig team_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<sim::SimLink> link_;
  std::unique_ptr<DriveTrace> trace_;
  std::vector<Slot> slots_;
  MissionTimeline tl_;
  uint64_t tick_ = 0;
  double budget_ = 0;
  std::optional<double> mission_start_;  // sim s: the first robot that took up the mission
  Steady::time_point wall0_, next_progress_;
  // systemd (Type=notify): READY once the link is up; the watchdog is fed
  // while the main loop beats (it stalls only if the process hangs: waiting
  // for acks is bounded by ack_timeout).
  drivers::SteadyClock steady_;
  onboard::SdNotifier notifier_ = onboard::SdNotifier::from_environment(true);
  onboard::Heartbeat loop_beat_;
  std::unique_ptr<onboard::Watchdog> watchdog_;
};

Slot* find_slot(std::vector<Slot>& v, int id) {
  for (auto& s : v)
    if (s.id == id) return &s;
  return nullptr;
}

void WorldServer::setup() {
  sc_ = load_mission_scenario(opt_.scenario);
  team_ = load_mission_team(opt_.team_file);
  budget_ = opt_.budget_s.value_or(sc_.mission.budget_s);
  sim::WorldOptions wopt;
  wopt.seed = opt_.seed;
  world_ = std::make_unique<sim::World>(sc_, wopt);
  std::map<int, drivers::canopen::CanConfig> cans;
  for (const auto& f : opt_.robot_configs) {
    onboard::RobotConfigOptions ro;
    ro.require_environment = false;
    const auto r = onboard::load_robot_config(f, ro);
    if (!r.ok()) {
      std::string msg = "robot config " + f + " is invalid:";
      for (const auto& e : r.errors) msg += "\n  " + e;
      throw std::runtime_error(msg);
    }
    if (r.config.can) cans[r.config.id] = onboard::effective_can_config(r.config);
  }
  std::vector<int> ids;
  for (const auto& start : sc_.robots) {
    const auto* me = team_.find(start.id);
    if (!me) throw std::runtime_error(fmt::format("scenario robot {} is not in the team file {}", start.id, team_.file));
    Slot s;
    s.id = start.id;
    auto scfg = mission_robot_config(*me, start.id);
    s.robot = sim::SimRobot::create(*world_, scfg);
    s.camera_sent.assign(s.robot->hal().cameras.size(), hal::Time(-1));
    if (auto it = cans.find(start.id); it != cans.end()) {
      auto opened = sim::SimCanDrives::open(it->second, world_->clock(), scfg.arm_start);
      if (!opened.drives)
        throw std::runtime_error(fmt::format("robot {}: simulated drives on {}: {}", start.id, it->second.bus_uri,
                                             opened.status.message));
      s.can = std::move(opened.drives);
      if (it->second.base) {
        s.wheel_radius = it->second.base->wheel_radius;
        s.track_width = it->second.base->track_width;
      }
      std::fprintf(stderr, "[dvlc-world] robot %d: simulated CiA 402 drives on %s\n", start.id, it->second.bus_uri.c_str());
    }
    ids.push_back(start.id);
    slots_.push_back(std::move(s));
  }
  trace_ = std::make_unique<DriveTrace>(opt_.drive_trace);
  std::string err;
  link_ = sim::SimLink::open_world(opt_.link, ids, &err);
  if (!link_) throw std::runtime_error(err);
}

void WorldServer::hold(Slot& s) {
  hal::RobotHal& h = s.robot->hal();
  if (h.flight) h.flight->hover();
  if (!s.can) {
    if (h.base) h.base->stop();
    if (h.arm) h.arm->stop();
  } else if (auto* g = s.robot->ground()) {
    g->stop();
  }
}

void WorldServer::handle(const sim::SimMessage& m) {
  Slot* s = find_slot(slots_, m.robot);
  if (!s) return;
  hal::RobotHal& h = s->robot->hal();
  switch (m.kind) {
    case sim::SimKind::Hello:
      if (s->connected && s->live) break;  // a repeated hello
      if (s->connected) ++s->rejoins;
      std::fprintf(stderr, "\n[dvlc-world] robot %d connected (%s)\n", s->id, sim::decode_text(m.payload).c_str());
      s->connected = s->live = true;
      s->final_status = false;
      s->acked = tick_;  // waited for from the next tick on
      std::fill(s->camera_sent.begin(), s->camera_sent.end(), hal::Time(-1));
      break;
    case sim::SimKind::Ack:
      s->acked = std::max(s->acked, m.seq);
      if (s->connected && !s->live && m.seq > s->dead_at_tick) {  // acks a probe: back
        s->live = true;
        std::fprintf(stderr, "\n[dvlc-world] robot %d acks again\n", s->id);
      }
      break;
    case sim::SimKind::Flight:
      if (auto c = sim::decode_flight(m.payload); c && h.flight) {
        if (c->hover) h.flight->hover();
        else h.flight->command(c->vx, c->vy, c->vz, c->yaw_rate);
      }
      break;
    case sim::SimKind::Base:
      if (auto c = sim::decode_base(m.payload); c && h.base && !s->can) {
        if (c->stop) h.base->stop();
        else h.base->command(c->v, c->omega);
      }
      break;
    case sim::SimKind::Arm:
      if (auto c = sim::decode_arm(m.payload); c && h.arm && !s->can) {
        if (c->stop) h.arm->stop();
        if (c->has_target) h.arm->command_joints(c->target);
        h.arm->set_gripper(c->gripper_closed);
      }
      break;
    case sim::SimKind::Event:
      try {
        if (auto e = event_from_json(json::parse(sim::decode_text(m.payload)))) tl_.record(*e);
      } catch (const std::exception&) {
      }
      break;
    case sim::SimKind::Status:
      try {
        s->status = json::parse(sim::decode_text(m.payload));
        if (s->status.value("final", false)) s->final_status = true;
        if (const auto it = s->status.find("mission_started_s"); it != s->status.end() && it->is_number())
          mission_start_ = std::min(mission_start_.value_or(it->get<double>()), it->get<double>());
      } catch (const std::exception&) {
      }
      break;
    case sim::SimKind::Bye:
      std::fprintf(stderr, "\n[dvlc-world] robot %d left (%s)\n", s->id, sim::decode_text(m.payload).c_str());
      s->live = false;
      s->connected = false;
      hold(*s);
      break;
    default: break;
  }
}

void WorldServer::send_frame(Slot& s, uint64_t tick) {
  const hal::Time t = world_->now();
  hal::RobotHal& h = s.robot->hal();
  sim::BodyState b;
  b.pose = h.pose->latest()->pose;
  b.moving = h.flight ? h.flight->state() == hal::ActuatorState::Moving
                      : (s.robot->ground() && (std::abs(s.robot->ground()->speed()) > 1e-3 ||
                                               std::abs(s.robot->ground()->yaw_rate()) > 1e-3));
  if (auto* g = s.robot->ground(); g && g->arm()) {
    b.has_arm = true;
    b.joints = g->arm()->joints();
    b.arm_moving = g->arm()->moving();
    b.gripper_closed = g->arm()->gripper_closed();
  }
  link_->send(s.id, sim::SimKind::Body, t, tick, sim::encode(b));
  if (auto scan = h.lidar->poll()) {
    sim::LidarFrame f{h.lidar->max_range(), h.lidar->mount_height(), std::move(*scan)};
    link_->send(s.id, sim::SimKind::Lidar, t, tick, sim::encode(f));
  }
  if (s.live)
    for (size_t i = 0; i < h.cameras.size(); ++i) {
      auto img = h.cameras[i]->latest();
      if (!img || img->stamp == s.camera_sent[i]) continue;
      s.camera_sent[i] = img->stamp;
      sim::CameraFrame f{static_cast<int>(i), h.cameras[i]->info(), std::move(*img)};
      link_->send(s.id, sim::SimKind::Camera, t, tick, sim::encode(f));
    }
  link_->send(s.id, sim::SimKind::Tick, t, tick, {});
}

void WorldServer::step_world() {
  const double dt = hal::to_seconds(world_->dt());
  for (auto& s : slots_) {
    if (!s.can) continue;
    s.can->step(world_->dt());
    auto* g = s.robot->ground();
    if (!g) continue;
    if (s.live) {
      auto* l = s.can->wheel(0);
      auto* r = s.can->wheel(1);
      if (l && r) {
        const double wl = l->output_velocity(), wr = r->output_velocity();
        g->command(s.wheel_radius * (wl + wr) / 2.0, s.wheel_radius * (wr - wl) / s.track_width);
      }
    } else {
      g->stop();
    }
    if (auto* arm = g->arm(); arm && s.can->joint(0)) {
      hal::JointVector q{};
      bool all = true;
      for (int j = 0; j < hal::kArmJoints; ++j) {
        if (auto* d = s.can->joint(j)) q[j] = d->output_position();
        else all = false;
      }
      if (all) arm->set_targets(q);
      if (auto* d = s.can->joint(hal::kArmJoints - 1)) arm->set_gripper(d->digital_outputs() & drivers::kGripperOutputBit);
    }
  }
  (void)dt;
  world_->step();
}

bool WorldServer::all_done() const {
  int live = 0;
  for (const auto& s : slots_) {
    if (!s.live) continue;
    ++live;
    if (!s.status.value("done", false)) return false;
  }
  return live > 0;
}

void WorldServer::progress(bool force) {
  if (!opt_.progress) return;
  const auto now = Steady::now();
  if (!force && now < next_progress_) return;
  next_progress_ = now + std::chrono::seconds(2);
  const double wall = secs(now - wall0_);
  std::string robots;
  for (const auto& s : slots_)
    robots += fmt::format(" r{}:{}/{}", s.id, s.live ? s.status.value("mode", "?") : (s.connected ? "DEAD" : "-"),
                          s.status.value("steps", 0));
  std::fprintf(stderr, "\r[dvlc-world] %s sim %6.1f/%4.0f s  %5.1fx  found %zu %s   ", sc_.name.c_str(),
               world_->time_s(), budget_, world_->time_s() / std::max(1e-9, wall), tl_.evidence.reports.size(),
               robots.c_str());
  std::fflush(stderr);
}

json WorldServer::report(double wall_s) {
  for (const auto& e : world_->events())
    if (e.kind == sim::WorldEvent::Kind::DoorOpened) tl_.evidence.doors.push_back({e.door, e.robot, hal::to_seconds(e.t)});
  tl_.evidence.door_help_attempted = tl_.door_jobs;
  tl_.evidence.team_out_of_targets = std::all_of(slots_.begin(), slots_.end(), [](const Slot& s) {
    return s.status.value("mode", "") == "explore" && !s.status.value("has_target", false);
  });
  MissionReportInput in;
  in.scenario = &sc_;
  in.seed = opt_.seed;
  in.budget_s = budget_;
  in.score = sim::score_mission(sc_, tl_.evidence);
  for (const auto& s : slots_) {
    RobotTally t;
    t.id = s.id;
    t.steps = s.status.value("steps", 0);
    t.bytes_sent = s.status.value("bytes_sent", uint64_t{0});
    read_vlm_status(s.status, t);
    if (s.status.contains("reasoner")) in.reasoner = s.status["reasoner"].get<std::string>();
    if (s.status.contains("policy")) in.policy = s.status["policy"].get<std::string>();
    in.robots.push_back(std::move(t));
  }
  in.sim_time_s = world_->time_s();
  in.mission_start_s = mission_start_.value_or(0.0);
  in.wall_time_s = wall_s;
  in.collisions = world_->stats().collisions;
  in.timeline = tl_.events;
  json r = mission_report(in);
  r["mode"] = "multiprocess";
  json bps = json::object(), team = json::object(), deaths = json::object();
  for (const auto& s : slots_) {
    const std::string id = std::to_string(s.id);
    const double b = s.status.value("bytes_sent", 0.0);
    bps[id] = std::round(b / std::max(1e-9, world_->time_s()) * 10) / 10;
    team[id] = s.status;
    deaths[id] = {{"presumed_dead", s.deaths}, {"rejoined", s.rejoins}};
  }
  r["team_bytes_per_sim_s"] = bps;
  r["robot_status"] = team;
  r["robot_liveness"] = deaths;
  r["sim_link"] = {{"bytes_sent", link_->stats().bytes_sent}, {"bytes_received", link_->stats().bytes_received}};
  return r;
}

int WorldServer::run() {
  try {
    setup();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dvlc-world: %s\n", e.what());
    return 1;
  }
  wall0_ = Steady::now();
  std::fprintf(stderr, "[dvlc-world] %s: waiting for %zu robots on sim domain %d\n", sc_.name.c_str(), slots_.size(),
               opt_.link.domain_id);
  const auto connect_end = wall0_ + std::chrono::duration_cast<Steady::duration>(std::chrono::duration<double>(opt_.connect_timeout_s));
  auto connected = [&] {
    return std::count_if(slots_.begin(), slots_.end(), [](const Slot& s) { return s.connected; });
  };
  if (const auto period = onboard::watchdog_period_from_environment()) {
    watchdog_ = std::make_unique<onboard::Watchdog>(notifier_, steady_, *period);
    // The longest a healthy loop goes without a beat: one ack wait and a tick.
    watchdog_->add_check("world_loop", loop_beat_, hal::from_seconds(opt_.ack_timeout_s + 2.0));
    watchdog_->start();
  }
  loop_beat_.beat(steady_.now());
  notifier_.ready(fmt::format("{}: waiting for {} robots", sc_.name, slots_.size()));
  while (connected() < static_cast<long>(slots_.size()) && Steady::now() < connect_end) {
    loop_beat_.beat(steady_.now());
    link_->wait(std::chrono::milliseconds(100));
    for (auto& m : link_->take()) handle(m);
  }
  if (connected() == 0) {
    notifier_.stopping("no robot connected");
    std::fprintf(stderr, "dvlc-world: no robot connected within %.0f s (dvlcd --config ROBOT.yaml with hal: sim, sim.dds_domain %d)\n",
                 opt_.connect_timeout_s, opt_.link.domain_id);
    return 2;
  }
  std::printf("dvlc-world: running %s with %ld of %zu robots\n", sc_.name.c_str(), connected(), slots_.size());
  std::fflush(stdout);
  const int steps_per_tick = std::max(1, static_cast<int>(std::lround(opt_.control_period_s / hal::to_seconds(world_->dt()))));
  const auto ack_timeout = std::chrono::duration_cast<Steady::duration>(std::chrono::duration<double>(opt_.ack_timeout_s));
  const auto run0 = Steady::now();
  const double sim0 = world_->time_s();
  std::string end_reason = "budget";
  // A robot presumed dead gets no sensor data, only a bare tick about once a
  // second of sim time: if it was stalled rather than dead, its ack of such a
  // probe makes it live again (a restarted daemon says hello instead).
  const uint64_t probe_every = static_cast<uint64_t>(std::max(1L, std::lround(1.0 / opt_.control_period_s)));
  while (world_->time_s() < budget_ + mission_start_.value_or(0.0)) {
    ++tick_;
    loop_beat_.beat(steady_.now());
    for (auto& s : slots_) {
      if (s.live) send_frame(s, tick_);
      else if (s.connected && tick_ % probe_every == 0) link_->send(s.id, sim::SimKind::Tick, world_->now(), tick_, {});
    }
    const auto deadline = Steady::now() + ack_timeout;
    for (;;) {
      for (auto& m : link_->take()) handle(m);
      bool waiting = false;
      for (auto& s : slots_) waiting |= s.live && s.acked < tick_;
      if (!waiting) break;
      if (Steady::now() >= deadline) {
        for (auto& s : slots_)
          if (s.live && s.acked < tick_) {
            s.live = false;
            s.dead_at_tick = tick_;
            ++s.deaths;
            hold(s);
            std::fprintf(stderr, "\n[dvlc-world] robot %d: no ack within %.1f s: presumed dead, its body holds\n", s.id,
                         opt_.ack_timeout_s);
          }
        break;
      }
      link_->wait(std::chrono::milliseconds(5));
    }
    if (all_done()) {
      end_reason = "termination";
      break;
    }
    for (int i = 0; i < steps_per_tick; ++i) step_world();
    for (auto& s : slots_)
      if (s.can && trace_->enabled()) trace_->record(tick_, world_->time_s(), s.id, s.live, s.robot->ground(), *s.can);
    if (opt_.speed > 0) {
      const auto due = run0 + std::chrono::duration_cast<Steady::duration>(
                                  std::chrono::duration<double>((world_->time_s() - sim0) / opt_.speed));
      if (due > Steady::now()) std::this_thread::sleep_until(due);
    }
    progress(false);
  }
  progress(true);
  notifier_.stopping("mission over: " + end_reason);
  if (watchdog_) watchdog_->stop();
  std::fprintf(stderr, "\n[dvlc-world] mission over (%s) at sim %.1f s\n", end_reason.c_str(), world_->time_s());
  // Final statuses (bytes sent) from every connected daemon.
  for (auto& s : slots_)
    if (s.connected) link_->send(s.id, sim::SimKind::End, world_->now(), tick_, sim::encode_text(end_reason));
  const auto final_end = Steady::now() + std::chrono::seconds(3);
  while (Steady::now() < final_end) {
    bool missing = false;
    for (auto& s : slots_) missing |= s.connected && !s.final_status;
    if (!missing) break;
    link_->wait(std::chrono::milliseconds(50));
    for (auto& m : link_->take()) handle(m);
  }
  const json r = report(secs(Steady::now() - wall0_));
  std::printf("dvlc-world: %s success=%s completion_time_s=%s sim=%.1f s\n", sc_.name.c_str(),
              r["success"].get<bool>() ? "true" : "false", r["completion_time_s"].dump().c_str(), world_->time_s());
  if (!opt_.out_dir.empty()) {
    fs::create_directories(opt_.out_dir);
    std::ofstream(fs::path(opt_.out_dir) / "report.json") << r.dump(2) << "\n";
    std::ofstream(fs::path(opt_.out_dir) / "report.md") << report_markdown(r);
    std::printf("dvlc-world: wrote %s\n", (fs::path(opt_.out_dir) / "report.json").c_str());
  }
  std::fflush(stdout);
  return 0;
}

}  // namespace

int run_world_server(const WorldServerOptions& opt) {
  WorldServer w(opt);
  return w.run();
}

}  // namespace dvlc::tools
