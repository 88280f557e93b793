#include "tools/runner/mission_runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>

#include "onboard/agent/agent.hpp"
#include "onboard/daemon/team_config.hpp"
#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/image_codec.hpp"
#include "onboard/reasoning/latency_reasoner.hpp"
#include "onboard/team/authenticated_team_link.hpp"
#include "onboard/team/memory_team_link.hpp"
#include "sim_hal/sensors/topdown_renderer.hpp"
#include "sim_hal/sim_robot.hpp"
#include "sim_hal/world/mission_scorer.hpp"
#include "sim_hal/world/scenario_loader.hpp"
#include "tools/runner/allocator_tuning.hpp"
#include "tools/runner/can_manipulator.hpp"
#include "tools/runner/fault_session.hpp"
#include "tools/runner/gif_writer.hpp"
#include "tools/runner/mission_setup.hpp"
#include "tools/runner/reasoner_factory.hpp"
#include "tools/runner/tick_pool.hpp"
#include "tools/runner/vlp16_loopback_lidar.hpp"

namespace dvlc::tools {

namespace fs = std::filesystem;
using nlohmann::json;
using onboard::AgentEvent;
using onboard::AgentEventKind;

namespace {

constexpr double kMapMargin = 2.0;        // grid beyond the operating area (m)
constexpr double kAnimationPeriodS = 2.0; // one GIF frame per this much sim time
constexpr int kAnimationMaxWidth = 640;

onboard::AgentConfig agent_config(const onboard::TeamConfig& team, const onboard::TeamMember& me,
                                  const sim::Scenario& sc, const RunOptions& opt) {
  onboard::AgentConfig c;
  c.self = me.description;
  c.team = team.descriptions();
  c.leader = team.leader;
  c.policy = opt.policy;
  c.ablations = opt.ablations;
  // The operating area is known (the site's outline); the building is not.
  c.geofence = {-0.5, -0.5, sc.size.x + 0.5, sc.size.y + 0.5};
  c.grid.resolution = 0.1;
  c.grid.origin_x = -kMapMargin;
  c.grid.origin_y = -kMapMargin;
  c.grid.width = static_cast<int>(std::ceil((sc.size.x + 2 * kMapMargin) / c.grid.resolution));
  c.grid.height = static_cast<int>(std::ceil((sc.size.y + 2 * kMapMargin) / c.grid.resolution));
  const bool drone = me.description.robot_type == "drone";
  c.mapper.voxel = c.grid.resolution;
  // A drone's obstacles are what it would hit at its altitude; the ground
  // robot's are everything on the floor.
  c.mapper.min_z = drone ? std::max(0.3, me.altitude - 0.4) : 0.1;
  c.mapper.max_z = drone ? me.altitude + 0.3 : 1.3;
  c.astar.inflation_radius = me.radius + 0.1;
  c.local.max_speed = me.max_speed;
  c.local.max_accel = me.max_accel;
  c.local.radius = me.radius;
  return c;
}

}  // namespace

Report run_mission(const RunOptions& opt) {
  tune_allocator_for_missions();
  const auto wall0 = std::chrono::steady_clock::now();
  sim::Scenario sc = load_mission_scenario(opt.scenario);
  const std::string team_file = opt.team_file.empty() ? onboard::default_team_file() : opt.team_file;
  const onboard::TeamConfig team_cfg = load_mission_team(team_file);
  const double budget = opt.budget_s.value_or(sc.mission.budget_s);

  sim::WorldOptions wopt;
  wopt.seed = opt.seed;
  auto faults = opt.fault ? std::make_unique<FaultSession>(*opt.fault, opt.seed) : nullptr;  // issue 9
  if (faults) faults->configure_world(wopt);
  sim::World world(sc, wopt);
  const hal::Clock& clock = world.clock();

  onboard::MemoryTeamBus bus(clock, hal::from_seconds(opt.link_latency_s), opt.link_loss, opt.seed * 7919 + 1);
  if (faults) faults->configure_bus(bus, opt.link_latency_s);
  struct Member {
    std::unique_ptr<sim::SimRobot> robot;
    std::unique_ptr<Vlp16LoopbackLidar> vlp16;  // --lidar vlp16: the LiDAR the agent sees
    std::unique_ptr<CanManipulator> can;  // the manipulator's Base/Arm over CAN (null: direct)
    std::unique_ptr<onboard::Reasoner> reasoner;
    std::unique_ptr<onboard::MemoryTeamLink> link;
    std::unique_ptr<onboard::AuthenticatedTeamLink> auth;  // the team file has a fleet_key_file (issue 9)
    std::unique_ptr<onboard::Agent> agent;
    std::function<std::unique_ptr<onboard::Agent>()> make_agent;  // a fresh agent (fault: restart)
    std::vector<hal::Vec2> track;
  };
  std::vector<Member> team;
  MissionTimeline tl;
  const bool write = !opt.out_dir.empty();
  if (write) fs::create_directories(fs::path(opt.out_dir) / "minimaps");

  // Each robot's events held in its own buffer while the robots tick (on
  // several threads), then recorded robot by robot (flush_events).
  std::vector<std::vector<AgentEvent>> held_events(sc.robots.size());
  auto flush_events = [&] {
    for (auto& v : held_events) {
      for (const auto& e : v) tl.record(e);
      v.clear();
    }
  };

  for (const auto& start : sc.robots) {
    const auto* me = team_cfg.find(start.id);
    if (!me) throw std::runtime_error(fmt::format("scenario robot {} is not in the team file {}", start.id, team_file));
    const auto scfg = mission_robot_config(*me, start.id);
    Member m;
    m.robot = sim::SimRobot::create(world, scfg);
    if (me->description.robot_type != "drone" && !opt.direct_actuators) {
      auto can = CanManipulator::attach(world, *m.robot);
      if (!can.manipulator) throw std::runtime_error("robot " + std::to_string(start.id) + ": " + can.status.message);
      m.can = std::move(can.manipulator);
    }
    if (opt.lidar == "vlp16") m.vlp16 = route_lidar_through_vlp16(*m.robot, clock);  // issue 8
    m.reasoner = make_reasoner(opt, start.id, clock);
    if (faults) m.reasoner = faults->wrap_reasoner(start.id, std::move(m.reasoner), clock);
    m.link = std::make_unique<onboard::MemoryTeamLink>(bus, start.id);
    if (!team_cfg.fleet_key_file.empty()) {  // team messages authenticated (issue 9)
      std::string err;
      m.auth = onboard::AuthenticatedTeamLink::open(*m.link, team_cfg.fleet_key_file, clock, {}, &err);
      if (!m.auth) throw std::runtime_error(err);
    }
    m.make_agent = [&, me, sink = onboard::AgentEventSink([&held_events, k = team.size()](const AgentEvent& e) {
                                         held_events[k].push_back(e);
                                       }),
                    h = faults ? faults->wrap_hal(start.id, m.robot->hal(), clock) : m.robot->hal(),
                    rs = m.reasoner.get(),
                    ln = m.auth ? static_cast<onboard::TeamLink*>(m.auth.get()) : m.link.get()] {
      return std::make_unique<onboard::Agent>(agent_config(team_cfg, *me, sc, opt), h, *rs,
                                               *ln, sink);
    };
    m.agent = m.make_agent();
    if (write && opt.pictures) {
      const std::string dir = (fs::path(opt.out_dir) / "minimaps").string();
      const int id = start.id;
      m.agent->set_minimap_sink([dir, id](const hal::Image& img, int step) {
        onboard::write_png(fmt::format("{}/robot{}_step{:03d}.png", dir, id, step), img);
      });
    }
    team.push_back(std::move(m));
  }
  std::vector<CanManipulator*> cans;  // drives enabled before anything moves
  for (auto& m : team)
    if (m.can) cans.push_back(m.can.get());
  if (auto st = bring_up(world, cans); !st) throw std::runtime_error(st.message);
  for (auto& m : team) m.agent->start_mission(sc.mission.instruction);
  flush_events();
  TickPool pool(faults ? 1 : tick_threads(opt.threads, team.size()));
  std::vector<std::atomic<int>> chunks_left(team.size());  // LiDAR chunks still to cast, per robot
  bus.defer_posts(pool.threads() > 1);

  std::unique_ptr<sim::TopdownRenderer> topdown;
  std::unique_ptr<GifWriter> gif;
  if (write && opt.pictures) {
    sim::TopdownStyle style;
    style.px_per_m = std::min(40.0, kAnimationMaxWidth / (sc.size.x + 2.0));
    style.object_labels = false;
    topdown = std::make_unique<sim::TopdownRenderer>(world, style);
    gif = std::make_unique<GifWriter>((fs::path(opt.out_dir) / "animation.gif").string(), topdown->width(),
                                      topdown->height(), 20);
  }

  const int steps_per_tick = std::max(1, static_cast<int>(std::lround(opt.control_period_s / hal::to_seconds(world.dt()))));
  double next_frame = 0, next_progress_wall = 1.0;
  auto all_done = [&] {
    return std::all_of(team.begin(), team.end(), [&](const Member& m) {
      return m.agent->done() || (faults && faults->dead(m.robot->config().id));
    });
  };
  FaultSession::TeamControl fault_control{
      [&](int id) {
        for (auto& m : team)
          if (m.robot->config().id == id) m.agent->halt();
        bus.set_down(id, true);
      },
      [&](int id) {
        bus.set_down(id, false);
        for (auto& m : team)
          if (m.robot->config().id == id) m.agent = m.make_agent();
      },
      [&](bool drive) {
        for (auto* c : cans) {
          if (drive) c->inject_drive_fault_when_moving(CanDrive::LeftWheel);
          else c->set_bus_off(true);
          return true;
        }
        return false;
      }};
  while (world.time_s() < budget && !all_done()) {
    if (faults) faults->step(world.time_s(), fault_control);
    for (int i = 0; i < steps_per_tick; ++i) {
      for (auto* c : cans) c->step();
      world.step();
    }
    // The LiDAR sweeps due now, made ahead on all threads (the agents'
    // ticks below, one job per robot, balance worse): their geometry in
    // chunks, then the noise of each by the job that finished its last chunk.
    for (auto& c : chunks_left) c.store(sim::LidarSim::kChunks);
    pool.run(team.size() * sim::LidarSim::kChunks, [&](size_t j) {
      const size_t k = j / sim::LidarSim::kChunks;
      auto& m = team[k];
      if (faults && faults->down(m.robot->config().id)) return;
      m.robot->lidar().prepare(static_cast<int>(j % sim::LidarSim::kChunks));
      if (chunks_left[k].fetch_sub(1) == 1) m.robot->lidar().prefinish();
    });
    pool.run(team.size(), [&](size_t k) {
      if (!(faults && faults->down(team[k].robot->config().id))) team[k].agent->tick();
    });
    bus.flush_posts();
    flush_events();
    for (auto& m : team) {
      if (faults && faults->down(m.robot->config().id)) continue;
      const auto p = m.robot->body().pose();
      if (m.track.empty() || std::hypot(m.track.back().x - p.x, m.track.back().y - p.y) > 0.2) m.track.push_back({p.x, p.y});
    }
    if (gif && world.time_s() >= next_frame) {
      next_frame += kAnimationPeriodS;
      hal::Image f = topdown->render_bodies();
      std::map<int, std::vector<hal::Vec2>> tracks;
      for (auto& m : team) tracks[m.robot->config().id] = m.track;
      topdown->overlay_tracks(f, tracks);
      gif->add_frame(f);
    }
    if (opt.progress) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      if (wall >= next_progress_wall) {
        next_progress_wall = wall + 1.0;
        std::string modes;
        for (auto& m : team)
          modes += fmt::format(" r{}:{}/{}", m.robot->config().id, onboard::to_string(m.agent->status().mode), m.agent->steps());
        std::fprintf(stderr, "\r[dvlc run] %s sim %6.1f/%4.0f s  %5.1fx real time  found %zu %s   ", sc.name.c_str(),
                     world.time_s(), budget, world.time_s() / std::max(1e-9, wall),
                     tl.evidence.reports.size(), modes.c_str());
        std::fflush(stderr);
      }
    }
  }
  for (auto& m : team) m.agent->halt();
  bus.defer_posts(false);
  flush_events();
  for (auto* c : cans) c->halt();  // quick stop, drives at rest
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (opt.progress) std::fprintf(stderr, "\n");

  for (const auto& e : world.events())
    if (e.kind == sim::WorldEvent::Kind::DoorOpened)
      tl.evidence.doors.push_back({e.door, e.robot, hal::to_seconds(e.t)});
    else if (e.kind == sim::WorldEvent::Kind::Picked)
      tl.evidence.picks.push_back({e.what, e.robot, hal::to_seconds(e.t)});
  tl.evidence.door_help_attempted = tl.door_jobs;
  tl.evidence.team_out_of_targets = std::all_of(team.begin(), team.end(), [](const Member& m) {
    return m.agent->status().mode == onboard::Mode::Explore && !m.agent->status().target;
  });
  const auto score = sim::score_mission(sc, tl.evidence);

  MissionReportInput rin;
  rin.scenario = &sc;
  rin.seed = opt.seed;
  rin.policy = opt.policy == onboard::Policy::Dvlc ? "dvlc" : "greedy";
  rin.reasoner = opt.reasoner;
  rin.budget_s = budget;
  rin.score = score;
  for (auto& m : team) {
    RobotTally t;
    t.id = m.robot->config().id;
    t.steps = m.agent->steps();
    t.bytes_sent = m.link->stats().bytes_sent;
    t.set_vlm(m.reasoner->stats());
    t.cycle_ms = m.agent->cycle_times().samples_ms;
    rin.robots.push_back(std::move(t));
  }
  rin.sim_time_s = world.time_s();
  rin.wall_time_s = wall;
  rin.collisions = world.stats().collisions;
  rin.timeline = tl.events;
  Report r = mission_report(rin);
  r["actuators"] = opt.direct_actuators ? "direct" : "can";
  r["can"] = json::object();  // CAN bus stats of every manipulator, by robot id
  for (auto& m : team)
    if (m.can) r["can"][std::to_string(m.robot->config().id)] = m.can->stats();
  if (opt.lidar == "vlp16") r["lidar_vlp16"] = json::object();  // the VLP-16 path's counters, by robot id
  for (auto& m : team)
    if (m.vlp16) r["lidar_vlp16"][std::to_string(m.robot->config().id)] = m.vlp16->report();
  if (faults) {
    std::map<int, const onboard::Agent*> agents;
    for (auto& m : team) agents[m.robot->config().id] = m.agent.get();
    r["fault"] = faults->report(r["timeline"], sc, world, agents, bus);
  }

  if (gif) gif->close();
  if (write) {
    std::ofstream(fs::path(opt.out_dir) / "report.json") << r.dump(2) << "\n";
    std::ofstream(fs::path(opt.out_dir) / "report.md") << report_markdown(r);
    if (topdown) {
      hal::Image f = topdown->render_bodies();
      std::map<int, std::vector<hal::Vec2>> tracks;
      for (auto& m : team) tracks[m.robot->config().id] = m.track;
      topdown->overlay_tracks(f, tracks);
      onboard::write_png((fs::path(opt.out_dir) / "tracks.png").string(), f);
      for (auto& m : team)
        onboard::write_png((fs::path(opt.out_dir) / fmt::format("minimap_final_robot{}.png", m.robot->config().id)).string(),
                           m.agent->render_minimap());
    }
  }
  return r;
}

std::string report_markdown(const Report& r) {
  std::string s = fmt::format("# Mission report: {} (seed {}, policy {}, reasoner {})\n\n", r.value("scenario", ""),
                              r.value("seed", 0), r.value("policy", ""), r.value("reasoner", ""));
  s += fmt::format("Instruction: \"{}\"\n\n", r.value("instruction", ""));
  s += fmt::format("| metric | value |\n|---|---|\n| success | {} |\n", r["success"].get<bool>() ? "yes" : "no");
  s += fmt::format("| completion time (sim s) | {} |\n", r["completion_time_s"].is_null() ? "-" : r["completion_time_s"].dump());
  for (const auto& [id, n] : r["steps"].items()) s += fmt::format("| SN{} | {} |\n", id, n.get<int>());
  s += fmt::format("| total steps | {} |\n", r["total_steps"].get<int>());
  s += fmt::format("| failure stage | {} |\n", r["failure_stage"].is_null() ? "-" : r["failure_stage"].get<std::string>());
  s += fmt::format("| wall time (s) | {} ({}x real time) |\n\n", r["wall_time_s"].dump(), r["speedup"].dump());
  s += "## Targets\n\n";
  for (const auto& f : r["found"]) s += fmt::format("- object `{}` found by robot {} at {} s\n", f["target"].get<std::string>(), f["by"].get<int>(), f["time_s"].dump());
  for (const auto& f : r["rooms"]) s += fmt::format("- room `{}` found by robot {} at {} s\n", f["target"].get<std::string>(), f["by"].get<int>(), f["time_s"].dump());
  for (const auto& f : r["doors_opened"]) s += fmt::format("- door `{}` opened by robot {} at {} s\n", f["door"].get<std::string>(), f["by"].get<int>(), f["time_s"].dump());
  for (const auto& m : r["missing"]) s += fmt::format("- MISSING: `{}`\n", m.get<std::string>());
  s += "\n## Timeline\n\n| t (s) | robot | event | detail |\n|---|---|---|---|\n";
  for (const auto& e : r["timeline"]) {
    const std::string ev = e["event"].get<std::string>();
    if (ev == "decision" && e["detail"] == "explore") continue;  // keep the table to what matters
    s += fmt::format("| {} | {} | {} | {} |\n", e["t"].dump(), e["robot"].get<int>(), ev, e["detail"].get<std::string>());
  }
  s += "\nPictures: `tracks.png`, `animation.gif`, `minimaps/robot<id>_step<NNN>.png`.\n";
  return s;
}

}  // namespace dvlc::tools
