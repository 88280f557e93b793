#include "onboard/agent/agent.hpp"
#include "onboard/reasoning/scene_text.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "onboard/agent/assist_job.hpp"

namespace dvlc::onboard {

namespace {
constexpr double kMaxSnapshotScanSkewS = 1.0;  // a sweep further from the images gives no depth
constexpr double kTouchMarkS = 30.0;           // an obstacle felt, not seen, stays on the map this long
constexpr double kTeammateContactM = 1.0;      // a stall this near a teammate's last pose: the teammate
}  // namespace

const char* to_string(Phase p) {
  switch (p) {
    case Phase::WaitMission: return "wait_mission";
    case Phase::Allocating: return "allocating";
    case Phase::Running: return "running";
    case Phase::Done: return "done";
  }
  return "?";
}

const char* to_string(Mode m) {
  switch (m) {
    case Mode::Explore: return "explore";
    case Mode::Execute: return "execute";
    case Mode::Request: return "request";
    case Mode::Assist: return "assist";
    case Mode::Idle: return "idle";
  }
  return "?";
}

Agent::Agent(AgentConfig cfg, hal::RobotHal hal, Reasoner& reasoner, TeamLink& link, AgentEventSink events)
    : cfg_(std::move(cfg)),
      hal_(std::move(hal)),
      reasoner_(reasoner),
      link_(link),
      events_(std::move(events)),
      mapper_(std::make_unique<OccupancyMapper>(cfg_.grid, cfg_.mapper)),
      motion_(cfg_, hal_),
      actuator_health_(hal_.base, hal_.arm),
      history_(static_cast<size_t>(cfg_.max_history)) {
  for (const auto& r : cfg_.team)
    if (r.id != cfg_.self.id) {
      Teammate mate;
      LinkLossConfig lc;
      lc.period_s = cfg_.state_period_s;
      lc.silence_s = cfg_.teammate_silence_s;
      mate.state_link = LinkLossEstimator(lc);
      team_[r.id] = mate;
    }
}

Agent::~Agent() = default;

double Agent::now_s() const { return hal::to_seconds(hal_.clock->now()); }

void Agent::emit(AgentEventKind k, const std::string& detail, hal::Vec2 p, bool room) {
  if (events_) events_(AgentEvent{k, cfg_.self.id, hal_.clock->now(), detail, p, room});
}

void Agent::set_mode(Mode m) {
  if (m == mode_) return;
  mode_ = m;
  emit(AgentEventKind::Mode, to_string(m), {pose_.x, pose_.y});
}

void Agent::count_step(const std::string& what) {
  ++steps_;
  emit(AgentEventKind::Decision, what, {pose_.x, pose_.y});
}

void Agent::start_mission(const std::string& instruction) {
  if (phase_ != Phase::WaitMission) return;
  mission_ = instruction;
  phase_ = Phase::Allocating;
  allocation_started_s_ = now_s();
  if (cfg_.self.id == cfg_.leader) link_.publish(MissionMsg{instruction, cfg_.leader});
}

void Agent::halt() {
  motion_.stop();
  if (hal_.arm) hal_.arm->stop();
}

AgentStatus Agent::status() const {
  AgentStatus s;
  s.id = cfg_.self.id;
  s.phase = phase_;
  s.mode = mode_;
  s.steps = steps_;
  if (goal_) s.target = goal_->position;
  s.pose = pose_;
  s.history = history_.size();
  s.reasoner_calls = reasoner_.stats().calls;
  s.reasoning_time_s = reasoner_.stats().latency_total_s;
  const double t = now_s();
  for (const auto& [id, m] : team_) s.teammate_age_s[id] = m.heard_s < 0 ? -1 : t - m.heard_s;
  return s;
}

// Stalls against something the LiDAR does not show go on the map where the
// body pushed, for kTouchMarkS. Not when a teammate stood there: its body is
// no obstacle of the building (two robots meeting in a doorway marked it
// closed for good, and the manipulator behind it never got out).
void Agent::mark_contacts() {
  const double t = now_s();
  for (const auto& c : motion_.take_contacts()) {
    bool teammate = false;
    for (const auto& [id, m] : team_)
      teammate = teammate || (!m.lost && m.heard_s >= 0 && std::hypot(c.x - m.pose.x, c.y - m.pose.y) < kTeammateContactM);
    if (teammate) {
      trace(cfg_.self.id, t, "contact at (%.2f, %.2f) is a teammate: not marked", c.x, c.y);
      continue;
    }
    mapper_->mark_obstacle(c);
    touch_marks_.emplace_back(c, t + kTouchMarkS);
  }
  for (auto it = touch_marks_.begin(); it != touch_marks_.end();) {
    if (it->second > t) {
      ++it;
      continue;
    }
    mapper_->unmark_obstacle(it->first);
    it = touch_marks_.erase(it);
  }
}

void Agent::tick() {
  if (auto p = hal_.pose->latest()) {
    pose_ = p->pose;
    have_pose_ = true;
    if (pose_history_.empty() || p->stamp > pose_history_.back().stamp) pose_history_.push_back(*p);
    while (pose_history_.size() > 2 && pose_history_.back().stamp - pose_history_.front().stamp > hal::from_seconds(3.0))
      pose_history_.pop_front();
  }
  if (!have_pose_) return;
  ingest_sensors();
  receive_messages();
  poll_reasoner();
  if (phase_ == Phase::Done) {
    halt();
    return;
  }
  actuators_tick();  // a faulted body commands nothing (agent_actuators.cpp)
  motion_.set_speed_factor(hal_.lidar ? scan_watchdog_.speed_factor(now_s()) : 1.0);
  if (!immobile()) {
    motion_.update(mapper_->grid(), pose_, now_s());
    mark_contacts();
  }
  if (phase_ == Phase::Allocating) allocation_tick();
  if (phase_ != Phase::Running) {
    // Heard while waiting: a restarted robot is noticed and brought up to date.
    const double t = now_s();
    if (t - last_state_s_ >= cfg_.state_period_s) {
      last_state_s_ = t;
      RobotStateMsg s;
      s.pose = pose_;
      s.mode = "idle";
      s.steps = steps_;
      link_.publish(s);
    }
    return;
  }
  broadcast_periodic();
  if (!immobile()) {
    // No detections while the last sweep is stale (LiDAR dropout): their
    // depth would come from it, or from the map alone.
    if (!scan_watchdog_.stale(now_s())) perception_tick();
    rooms_tick();
    assist_tick();
  }
  requests_tick();
  if (!immobile()) explore_tick();
  termination_tick();
}

void Agent::ingest_sensors() {
  auto scan = hal_.lidar ? hal_.lidar->poll() : std::nullopt;
  // Only fresh sweeps enter the map: not repeated, late or empty ones.
  if (!scan || !scan_watchdog_.accept(*scan, now_s())) return;
  last_scan_ = *scan;
  scan_history_.push_back(*scan);
  if (scan_history_.size() > 8) scan_history_.pop_front();
  const double t = now_s();
  if (t - last_scan_insert_s_ < cfg_.lidar_min_period_s) return;
  last_scan_insert_s_ = t;
  hal::Pose sensor = pose_;
  sensor.z += hal_.lidar->mount_height();
  DecisionCycleMeter::Scope timed(cycle_meter_, DecisionCycleMeter::Part::Sweep);
  mapper_->insert_scan(*scan, sensor);
}

hal::Pose Agent::pose_at(hal::Time t) const {
  if (pose_history_.empty()) return pose_;
  if (t <= pose_history_.front().stamp) return pose_history_.front().pose;
  if (t >= pose_history_.back().stamp) return pose_history_.back().pose;
  // Between the two poses that bracket t, linearly (yaw the short way round).
  for (size_t i = 1; i < pose_history_.size(); ++i) {
    const auto& b = pose_history_[i];
    if (b.stamp < t) continue;
    const auto& a = pose_history_[i - 1];
    const double span = static_cast<double>((b.stamp - a.stamp).count());
    const double f = span > 0 ? static_cast<double>((t - a.stamp).count()) / span : 1.0;
    hal::Pose p;
    p.x = a.pose.x + f * (b.pose.x - a.pose.x);
    p.y = a.pose.y + f * (b.pose.y - a.pose.y);
    p.z = a.pose.z + f * (b.pose.z - a.pose.z);
    p.yaw = a.pose.yaw + f * std::remainder(b.pose.yaw - a.pose.yaw, 2.0 * M_PI);
    return p;
  }
  return pose_history_.back().pose;
}

std::shared_ptr<Agent::Snapshot> Agent::snapshot(const std::vector<size_t>& cameras) {
  auto snap = std::make_shared<Snapshot>();
  hal::Time stamp{-1};
  for (size_t k : cameras) {
    if (k >= hal_.cameras.size()) continue;
    auto img = hal_.cameras[k]->latest();
    if (img && stamp.count() < 0) stamp = img->stamp;
    snap->images.push_back(img ? std::move(*img) : hal::Image{});
    snap->cameras.push_back(hal_.cameras[k]->info());
  }
  if (stamp.count() < 0) stamp = hal_.clock->now();
  snap->pose = pose_at(stamp);
  snap->scan = last_scan_;
  for (const auto& s : scan_history_)
    if (std::llabs((s.stamp - stamp).count()) < std::llabs((snap->scan.stamp - stamp).count())) snap->scan = s;
  // No sweep near the images (LiDAR dropout): no depth from a stale sweep,
  // the grounding falls back to the map.
  if (std::llabs((snap->scan.stamp - stamp).count()) > hal::from_seconds(kMaxSnapshotScanSkewS).count())
    snap->scan = hal::LidarScan{stamp, {}, {}};
  // The images' pose stays theirs; the sweep has its own (the body turns
  // between them).
  snap->scan_pose = snap->scan.points.empty() ? snap->pose : pose_at(snap->scan.stamp);
  return snap;
}

void Agent::receive_messages() {
  while (auto e = link_.receive()) handle(*e);
}

void Agent::handle(const Envelope& e) {
  if (e.sender == cfg_.self.id) return;
  auto it = team_.find(e.sender);
  if (it == team_.end()) return;  // not in our team: ignored
  Teammate& mate = it->second;
  const bool back = mate.lost;
  mate.heard_s = now_s();
  mate.lost = false;
  if (back) {
    emit(AgentEventKind::TeammateBack, "robot " + std::to_string(e.sender), {mate.pose.x, mate.pose.y});
    if (phase_ == Phase::Running) catch_up_teammate();
  }
  std::visit(
      [&](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, MissionMsg>) {
          if (phase_ == Phase::WaitMission) start_mission(m.instruction);
        } else if constexpr (std::is_same_v<T, AllocationProposal> || std::is_same_v<T, AllocationReview> ||
                             std::is_same_v<T, AllocationAccepted>) {
          if (phase_ == Phase::WaitMission && std::is_same_v<T, AllocationProposal>) return;
          if constexpr (std::is_same_v<T, AllocationProposal>) {
            if (phase_ != Phase::Allocating) return;
            allocation_chat_.push_back("leader " + std::to_string(e.sender) + ": " + m.task_assign);
            allocation_round_ = m.round;
            task_assign_ = m.task_assign;
            AllocationRequest req{cfg_.self.id, mission_, cfg_.team, allocation_chat_};
            submit(make_follower_request(req, is_manipulator(cfg_.self)), Pending{PromptType::FollowerReview, "review"});
          } else if constexpr (std::is_same_v<T, AllocationReview>) {
            if (cfg_.self.id != cfg_.leader || m.round != allocation_round_) return;
            reviews_[e.sender] = m.task_done;
            if (!m.task_done && !m.feedback.empty())
              allocation_chat_.push_back("robot " + std::to_string(e.sender) + ": " + m.feedback);
          } else {
            task_assign_ = m.task_assign;
            if (phase_ == Phase::Allocating || phase_ == Phase::WaitMission) {
              phase_ = Phase::Running;
              set_mode(Mode::Explore);
            }
          }
        } else if constexpr (std::is_same_v<T, RobotStateMsg>) {
          mate.state_link.arrived(now_s());
          mate.pose = m.pose;
          mate.mode = m.mode;
        } else if constexpr (std::is_same_v<T, MapDeltaMsg>) {
          DecisionCycleMeter::Scope timed(cycle_meter_, DecisionCycleMeter::Part::Deltas);
          mapper_->fuse(m);
        } else if constexpr (std::is_same_v<T, CandidatesMsg>) {
          mate.candidates.clear();
          for (const auto& c : m.candidates) {
            Candidate k;
            k.position = k.raw = c.position;
            k.semantic = c.semantic;
            k.label = c.label;
            k.source_robot = e.sender;
            mate.candidates.push_back(k);
          }
        } else if constexpr (std::is_same_v<T, GoalMsg>) {
          mate.goal = m.active ? std::optional<hal::Vec2>(m.goal) : std::nullopt;
        } else if constexpr (std::is_same_v<T, SceneMsg>) {
          scenes_.push_back({m.position, m.description, m.photo_bearings});
          if (scenes_.size() > 200) scenes_.erase(scenes_.begin());
        } else if constexpr (std::is_same_v<T, DiscoveryMsg>) {
          if (m.target.empty()) {
            history_.add(e.sender, m.statement);
          } else {
            history_.add_found({m.target, m.is_room, m.position, e.sender}, cfg_.same_target_distance, m.statement);
          }
        } else if constexpr (std::is_same_v<T, AssistRequestMsg>) {
          on_assist_request(e.sender, m);
        } else if constexpr (std::is_same_v<T, AssistAcceptMsg>) {
          for (auto& d : doors_)
            if (d.request_id == m.request_id && d.requester == m.requester) {
              d.state = DoorState::Assigned;
              d.helper = e.sender;
            }
          // Another robot took a job we also started: the lower id keeps it.
          if (job_ && job_->request_id == m.request_id && job_->requester == m.requester &&
              e.sender < cfg_.self.id)
            finish_job(false);
        } else if constexpr (std::is_same_v<T, AssistDoneMsg>) {
          // The opening the helper measured is cleared whether or not this
          // robot knew the door; else a disc at the door as it saw it.
          bool cleared = m.success && m.has_doorway;
          if (cleared) clear_doorway(std::make_pair(m.doorway_a, m.doorway_b), m.doorway_a);
          for (auto& d : doors_)
            if (d.request_id == m.request_id && d.requester == m.requester) {
              d.state = m.success ? DoorState::Opened : DoorState::Seen;
              d.helper = -1;
              if (m.success && !cleared) clear_doorway(std::nullopt, d.position);
              cleared = cleared || m.success;
            }
        } else if constexpr (std::is_same_v<T, TerminationMsg>) {
          history_.add(e.sender, "mission over: " + m.reason);
          phase_ = Phase::Done;
          set_mode(Mode::Idle);
          halt();
        }
      },
      e.body);
}

void Agent::mark_lost(int id, Teammate& m) {
  if (m.lost) return;
  m.lost = true;  // its goal is ignored while lost, its door job released; used again when heard again
  history_.add(cfg_.self.id, "lost contact with robot " + std::to_string(id));
  emit(AgentEventKind::TeammateLost, "robot " + std::to_string(id), {m.pose.x, m.pose.y});
}

void Agent::teammate_lost(int id) {
  if (auto it = team_.find(id); it != team_.end() && id != cfg_.self.id) mark_lost(id, it->second);
}

void Agent::broadcast_periodic() {
  const double t = now_s();
  // Checked every tick, so a silent teammate is presumed lost right at
  // teammate_silence_s, or later on a link that loses much of its state
  // (LinkLossEstimator: false alarms stay rare at 50 % loss).
  for (auto& [id, m] : team_)
    if (m.heard_s >= 0 && t - m.heard_s > m.state_link.silence_s()) mark_lost(id, m);
  if (t - last_state_s_ < cfg_.state_period_s) return;
  last_state_s_ = t;
  RobotStateMsg s;
  s.pose = pose_;
  s.mode = no_candidates_ && mode_ == Mode::Explore && !goal_ ? "idle" : to_string(mode_);
  if (immobile()) s.mode = kFaultMode;  // teammates hand it no jobs
  s.has_goal = goal_.has_value();
  if (goal_) s.goal = goal_->position;
  s.steps = steps_;
  link_.publish(s);
  // Map deltas go out with each exploration step (publish_map_delta from
  // go_explore) and, between steps, at most every map_delta_period_s.
  if (t - last_delta_s_ < cfg_.map_delta_period_s) return;
  publish_map_delta();
}

void Agent::publish_map_delta() {
  last_delta_s_ = now_s();
  auto delta = mapper_->take_delta();
  if (delta.cell_count > 0) link_.publish(delta);
}

void Agent::catch_up_teammate() {
  // A teammate presumed lost is heard again: restarted (it knows nothing) or
  // out of reach for a while (it missed messages). The mission and the plan
  // (leader), every discovery known here and this robot's whole map and goal
  // go out again; receivers merge them as they would the originals.
  if (cfg_.self.id == cfg_.leader) {
    link_.publish(MissionMsg{mission_, cfg_.leader});
    if (!task_assign_.empty()) link_.publish(AllocationAccepted{task_assign_, {}});
  }
  for (const auto& f : history_.found())
    link_.publish(DiscoveryMsg{found_statement(f.target, f.is_room, f.position), f.target, f.is_room, f.position});
  const GridMap& g = mapper_->grid();
  std::vector<std::pair<uint32_t, Cell>> cells;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      if (const Cell c = mapper_->own_at({x, y}); c != Cell::Unknown)
        cells.emplace_back(static_cast<uint32_t>(g.index({x, y})), c);
  if (!cells.empty()) link_.publish(encode_delta(cells));
  link_.publish(GoalMsg{goal_.has_value(), goal_ ? goal_->position : hal::Vec2{}});
}

Ticket Agent::submit(ReasonerRequest req, Pending p) {
  req.robot_id = cfg_.self.id;
  if (cfg_.ablations.text_only) make_text_only(req);  // detections as text, no images
  const Ticket t = reasoner_.submit(std::move(req));
  pending_[t] = std::move(p);
  return t;
}

bool Agent::in_flight(const std::string& purpose) const {
  for (const auto& [t, p] : pending_)
    if (p.purpose == purpose) return true;
  return false;
}

void Agent::poll_reasoner() {
  for (auto it = pending_.begin(); it != pending_.end();) {
    auto r = reasoner_.poll(it->first);
    if (!r) {
      ++it;
      continue;
    }
    Pending p = std::move(it->second);
    it = pending_.erase(it);
    if (!r->ok) {
      emit(AgentEventKind::Fallback, std::string(prompt_type_name(p.type)) + ": " + r->error);
      // The model is unreachable or timed out: explore on the geometric choice
      // meanwhile (the next decision asks the model again).
      if (p.purpose == "explore" && !job_ && !goal_) explore_geometric();
      continue;
    }
    on_reply(p, *r);
  }
}

void Agent::on_reply(const Pending& p, const ReasonerReply& r) {
  // A faulted body takes no decision that would move it.
  if (immobile() && p.purpose != "propose" && p.purpose != "review" && p.purpose != "summary" &&
      p.purpose != "terminate")
    return;
  if (p.purpose == "propose" || p.purpose == "review") return on_allocation_reply(p, r.reply);
  if (p.purpose == "verify") return on_verification(p, r.reply);
  if (p.purpose == "ground") return on_grounding(p, r.reply);
  if (p.purpose == "door") return on_blocked_door(p, r.reply);
  if (p.purpose == "summary") return on_summary(p, r.reply);
  if (p.purpose == "rooms") return on_room_classification(r.reply);
  if (p.purpose == "place") return on_place_selection(r.reply);
  if (p.purpose == "room_check") return on_room_check(r.reply);
  if (p.purpose == "terminate") return on_termination(r.reply);
  if (p.purpose == "explore") return on_exploration(r.reply);
  if (p.purpose == "handle") return on_handle_grounding(p, r.reply);
  if (p.purpose == "door_check") return on_door_check(p, r.reply);
}

void Agent::record_discovery(const std::string& target, bool is_room, hal::Vec2 p) {
  const std::string st = found_statement(target, is_room, p);
  if (!history_.add_found({target, is_room, p, cfg_.self.id}, cfg_.same_target_distance, st)) return;
  announce_discovery(target, is_room, p);
}

void Agent::announce_discovery(const std::string& target, bool is_room, hal::Vec2 p) {
  link_.publish(DiscoveryMsg{found_statement(target, is_room, p), target, is_room, p});
  emit(AgentEventKind::Discovery, target, p, is_room);
}

}  // namespace dvlc::onboard
