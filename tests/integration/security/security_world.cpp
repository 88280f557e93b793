#include "tests/integration/security/security_world.hpp"

#include <cmath>
#include <stdexcept>

#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/latency_reasoner.hpp"
#include "sim_hal/world/scenario_loader.hpp"

namespace dvlc::sectest {

namespace {

constexpr double kMapMargin = 2.0;
constexpr double kControlPeriodS = 0.1;

const char* kBuilding = R"(name: small_building
size: [12.0, 8.0]
walls:
  - [[0,0],[12,0],[12,8],[0,8],[0,0]]
  - [[5,0],[5,2.5]]
  - [[5,3.5],[5,5.5]]
  - [[5,7],[5,8]]
doors:
  - {id: west_door, segment: [[5,2.5],[5,3.5]], state: closed}
rooms:
  - {name: west_room, type: Bedroom, polygon: [[0,0],[5,0],[5,8],[0,8]]}
  - {name: east_hall, type: Living Room, polygon: [[5,0],[12,0],[12,8],[5,8]]}
objects:
  - {name: clock, class: clock, position: [1.5, 7.85], size: [0.4, 0.1], height: 1.8}
  - {name: bed, class: bed, position: [1.5, 2.0], size: [2.0, 1.6], height: 0.6}
  - {name: table, class: table, position: [9.0, 2.0], size: [1.2, 0.8], height: 0.75}
  - {name: cup, class: cup, position: [9.2, 2.1], size: [0.1, 0.1], height: 0.85}
  - {name: sofa, class: sofa, position: [10.5, 6.8], size: [2.0, 0.9], height: 0.9}
robots:
  - {id: 0, start: [9.0, 4.5, 3.1416]}
  - {id: 1, start: [10.0, 4.5, 3.1416]}
  - {id: 2, start: [9.5, 3.6, 3.1416]}
mission:
  instruction: "Find the clock and bring the cup."
  success: {objects: [clock], rooms: [west_room], doors_opened: [west_door]}
  budget_s: 600
)";

}  // namespace

sim::Scenario small_building() {
  auto r = sim::load_scenario_text(kBuilding, "small_building.yaml");
  if (!r.ok()) throw std::runtime_error(r.error_text());
  return r.scenario;
}

onboard::TeamConfig default_team() {
  auto tr = onboard::load_team_config(std::string(DVLC_SOURCE_DIR) + "/config/team.yaml");
  if (!tr.ok()) throw std::runtime_error(tr.errors.front());
  return tr.team;
}

SecurityWorld::SecurityWorld(SecurityWorldOptions opt) : scenario_(small_building()), team_(default_team()) {
  before_world_step_ = opt.before_world_step;
  geofence_ = opt.geofence.value_or(onboard::Geofence{-0.5, -0.5, scenario_.size.x + 0.5, scenario_.size.y + 0.5});
  world_ = std::make_unique<sim::World>(scenario_, opt.world);
  bus_ = std::make_unique<onboard::MemoryTeamBus>(world_->clock(), std::chrono::milliseconds(50), 0.0, 7);
  steps_per_tick_ = std::max(1, static_cast<int>(std::lround(kControlPeriodS / hal::to_seconds(world_->dt()))));
  robots_.reserve(scenario_.robots.size());
  for (const auto& start : scenario_.robots) {
    const auto* me = team_.find(start.id);
    if (!me) throw std::runtime_error("robot " + std::to_string(start.id) + " is not in the team file");
    Robot r;
    r.id = start.id;
    r.drone = me->description.robot_type == "drone";
    auto scfg = sim::SimRobotConfig::for_type(start.id, r.drone ? sim::BodyType::Drone : sim::BodyType::MobileManipulator);
    scfg.lidar.columns = 900;
    scfg.lidar_rate_hz = 4.0;
    if (r.drone) {
      scfg.drone.max_speed = me->max_speed;
      scfg.drone.max_accel = me->max_accel;
      scfg.drone.radius = me->radius;
      scfg.drone.start_altitude = me->altitude;
    } else {
      scfg.base.max_speed = me->max_speed;
      scfg.base.radius = me->radius;
    }
    r.sim = sim::SimRobot::create(*world_, scfg);
    r.reasoner = opt.reasoner ? opt.reasoner(start.id, world_->clock())
                              : std::make_unique<onboard::LatencyReasoner>(
                                    std::make_unique<onboard::BuiltinReasoner>(start.id + 1), world_->clock(),
                                    onboard::LatencyModel{0.5, {}, 0.0, 1});
    r.raw_link = std::make_unique<onboard::MemoryTeamLink>(*bus_, start.id);
    if (opt.wrap_link) r.link = opt.wrap_link(start.id, *r.raw_link, world_->clock());

    onboard::AgentConfig c;
    c.self = me->description;
    c.team = team_.descriptions();
    c.leader = team_.leader;
    c.geofence = geofence_;
    c.grid.resolution = 0.1;
    c.grid.origin_x = -kMapMargin;
    c.grid.origin_y = -kMapMargin;
    c.grid.width = static_cast<int>(std::ceil((scenario_.size.x + 2 * kMapMargin) / c.grid.resolution));
    c.grid.height = static_cast<int>(std::ceil((scenario_.size.y + 2 * kMapMargin) / c.grid.resolution));
    c.mapper.voxel = c.grid.resolution;
    c.mapper.min_z = r.drone ? std::max(0.3, me->altitude - 0.4) : 0.1;
    c.mapper.max_z = r.drone ? me->altitude + 0.3 : 1.3;
    c.astar.inflation_radius = me->radius + 0.1;
    c.local.max_speed = me->max_speed;
    c.local.max_accel = me->max_accel;
    c.local.radius = me->radius;
    robots_.push_back(std::move(r));
    Robot& rr = robots_.back();
    if (opt.before_agent) opt.before_agent(*world_, rr);
    onboard::TeamLink& link = rr.link ? *rr.link : static_cast<onboard::TeamLink&>(*rr.raw_link);
    auto* events = &rr.events;
    rr.agent = std::make_unique<onboard::Agent>(c, rr.sim->hal(), *rr.reasoner, link,
                                                [events](const onboard::AgentEvent& e) { events->push_back(e); });
  }
}

Robot& SecurityWorld::robot(int id) {
  for (auto& r : robots_)
    if (r.id == id) return r;
  throw std::out_of_range("no robot " + std::to_string(id));
}

void SecurityWorld::start_mission() {
  for (auto& r : robots_) r.agent->start_mission(scenario_.mission.instruction);
}

void SecurityWorld::tick(const std::function<void()>& check) {
  for (int i = 0; i < steps_per_tick_; ++i) {
    if (before_world_step_) before_world_step_();
    world_->step();
  }
  for (auto& r : robots_) {
    r.agent->tick();
    if (check) check();
  }
}

void SecurityWorld::run_for(double seconds, const std::function<void()>& check) {
  const double end = time_s() + seconds;
  while (time_s() < end) tick(check);
}

}  // namespace dvlc::sectest
