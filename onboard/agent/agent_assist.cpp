// Capability-aware assistance (paper, Algorithm 1 lines 4-9): a robot that
// cannot operate a door asks; a capable teammate accepts, goes, opens it with
// its arm and reports. The same job serves a manipulator's own sightings.
#include <algorithm>
#include <cmath>
#include <set>

#include "onboard/agent/agent.hpp"
#include "onboard/agent/assist_job.hpp"
#include "onboard/perception/grounding.hpp"
#include "onboard/planning/arm_planner.hpp"
#include "onboard/reasoning/reply_validator.hpp"

namespace dvlc::onboard {

namespace {
constexpr double kStandOff = 0.5;        // base centre to door plane when reaching (m)
constexpr double kPull = 0.3;            // end-effector pull away from the door (m)
constexpr double kJointTolerance = 0.03; // rad
constexpr double kStageTimeoutS = 25.0;
constexpr double kRequestRetryS = 25.0;
constexpr int kMaxRequestAttempts = 6;
constexpr double kDefaultHandleHeight = 1.0;

double dist(hal::Vec2 a, hal::Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }
hal::Vec2 unit(hal::Vec2 v) {
  const double n = std::max(1e-9, std::hypot(v.x, v.y));
  return {v.x / n, v.y / n};
}
const hal::JointVector kStowed{M_PI, -2.2, 2.0, -1.4, -M_PI / 2, 0};
}  // namespace

void Agent::on_assist_request(int from, const AssistRequestMsg& m) {
  DoorRecord* d = find_door(m.position);
  if (!d) {
    DoorRecord nd;
    nd.position = m.position;
    nd.approach = m.approach;
    doors_.push_back(nd);
    d = &doors_.back();
  }
  if (d->state == DoorState::Opened) {
    // Already open (we opened it, or saw it done): say so again.
    link_.publish(AssistDoneMsg{m.request_id, from, true});
    return;
  }
  d->request_id = m.request_id;
  d->requester = from;
  if (d->state == DoorState::Seen) d->state = DoorState::Requested;
  const bool capable = (cfg_.self.can(m.capability) && hal_.arm) || cfg_.ablations.no_capability_awareness;
  if (!capable || job_) return;
  // One helper: the preferred one if it is alive and able, else the lowest id.
  int chosen = -1;
  auto able = [&](int id) {
    if (id == cfg_.self.id) return capable;
    for (const auto& r : cfg_.team)
      if (r.id == id) {
        auto it = team_.find(id);
        return (r.can(m.capability) || cfg_.ablations.no_capability_awareness) && it != team_.end() && !it->second.lost;
      }
    return false;
  };
  if (m.preferred_robot >= 0 && able(m.preferred_robot)) {
    chosen = m.preferred_robot;
  } else {
    for (const auto& r : cfg_.team)
      if (r.id != from && able(r.id)) {
        chosen = r.id;
        break;
      }
  }
  if (chosen != cfg_.self.id) return;
  link_.publish(AssistAcceptMsg{m.request_id, from});
  history_.add(cfg_.self.id, "accepted " + m.capability + " request of robot " + std::to_string(from));
  emit(AgentEventKind::AssistAccept, m.capability, m.position);
  d->state = DoorState::Assigned;
  d->helper = cfg_.self.id;
  count_step("assist");
  start_job(*d, m.request_id, from);
}

void Agent::start_job(const DoorRecord& door, uint32_t request_id, int requester) {
  if (goal_) {
    goal_.reset();
    link_.publish(GoalMsg{false, {}});
  }
  motion_.stop();
  job_ = std::make_unique<AssistJob>();
  job_->request_id = request_id;
  job_->requester = requester;
  job_->door = door.position;
  job_->approach = door.approach;
  job_->started_s = job_->stage_started_s = now_s();
  set_mode(requester == cfg_.self.id ? Mode::Execute : Mode::Assist);
  link_.publish(GoalMsg{true, door.approach});
}

void Agent::finish_job(bool success) {
  if (!job_) return;
  halt();
  if (hal_.arm) hal_.arm->command_joints(kStowed);
  for (auto& d : doors_)
    if (dist(d.position, job_->door) < cfg_.same_target_distance) {
      d.state = success ? DoorState::Opened : DoorState::Seen;
      d.helper = -1;
    }
  if (success) {
    char buf[128];
    std::snprintf(buf, sizeof(buf), "opened door at (%.1f, %.1f)", job_->door.x, job_->door.y);
    history_.add(cfg_.self.id, buf);
    link_.publish(DiscoveryMsg{buf, "", false, job_->door});
    emit(AgentEventKind::DoorOpened, "door", job_->door);
    mapper_->clear_disc(job_->door, 0.5);
  } else {
    emit(AgentEventKind::Fallback, "execution_timeout: door at assist job");
  }
  if (job_->requester != cfg_.self.id || success)
    link_.publish(AssistDoneMsg{job_->request_id, job_->requester, success});
  if (!success) blacklist_.emplace_back(job_->approach, now_s() + 60.0);
  job_.reset();
  link_.publish(GoalMsg{false, {}});
  set_mode(Mode::Explore);
}

void Agent::on_handle_grounding(const Pending& p, const Json& reply) {
  if (!job_) return;
  job_->waiting_reply = false;
  const auto& img = p.snap->images[p.camera];
  auto r = parse_grounding(reply, img.width, img.height);
  const hal::Vec2 n = unit({job_->approach.x - job_->door.x, job_->approach.y - job_->door.y});
  HandlePoint h{job_->door.x + 0.06 * n.x, job_->door.y + 0.06 * n.y, kDefaultHandleHeight};
  if (r.ok()) {
    const double mount = hal_.lidar ? hal_.lidar->mount_height() : 0.0;
    const auto& cam = p.snap->cameras[p.camera];
    auto g = ground_box(r.value->box, cam, p.snap->pose, p.snap->scan, mount, mapper_->grid(), cfg_.grounding);
    if (g.ok && dist(g.position, job_->door) < 1.2) {
      h.x = g.position.x;
      h.y = g.position.y;
      // Height from the box centre's elevation and the range.
      const double fx = (cam.width / 2.0) / std::tan(cam.hfov / 2.0);
      const double vc = 0.5 * (r.value->box.y_min + r.value->box.y_max);
      const double elev = std::atan((cam.height / 2.0 - vc) / fx);
      const double z = p.snap->pose.z + cam.mount_height + g.range * std::tan(elev);
      if (z > 0.5 && z < 1.6) h.z = z;
    }
  }
  job_->handle = h;
  // Stand square in front of the handle, kStandOff from the door plane.
  job_->approach = {h.x + kStandOff * n.x, h.y + kStandOff * n.y};
  job_->stage = AssistJob::Stage::Reach;
  job_->stage_started_s = now_s();
  job_->waypoints.clear();
  motion_.go_to(mapper_->grid(), pose_, job_->approach, 0.08);
}

void Agent::on_door_check(const Pending& p, const Json& reply) {
  if (!job_) return;
  job_->waiting_reply = false;
  const auto& img = p.snap->images[p.camera];
  std::set<int> ids;
  for (const auto& r : cfg_.team) ids.insert(r.id);
  auto r = parse_blocked_door(reply, ids, img.width, img.height);
  if (r.ok() && !r.value->need_operate) {
    job_->stage = AssistJob::Stage::Done;
    return;
  }
  // Still closed: one more attempt from the start of the approach.
  if (++job_->open_attempts >= 2) return finish_job(false);
  job_->stage = AssistJob::Stage::Locate;
  job_->stage_started_s = now_s();
  job_->waypoints.clear();
  job_->handle.reset();
}

void Agent::assist_tick() {
  if (!job_) return;
  using S = AssistJob::Stage;
  const double t = now_s();
  if (t - job_->started_s > cfg_.assist_timeout_s || t - job_->stage_started_s > kStageTimeoutS) {
    finish_job(false);
    return;
  }
  auto next = [&](S s) {
    job_->stage = s;
    job_->stage_started_s = t;
    job_->waypoints.clear();
    job_->waypoint = 0;
  };
  const hal::Vec2 to_door = unit({job_->door.x - pose_.x, job_->door.y - pose_.y});
  switch (job_->stage) {
    case S::Navigate: {
      const auto st = motion_.status();
      if (st == MotionStatus::Arrived && dist({pose_.x, pose_.y}, job_->approach) < 0.6) return next(S::Face);
      if (st != MotionStatus::Moving) {
        if (job_->approach_attempts++ > 3) return finish_job(false);
        // Try the nominal approach, then points around the door on our side.
        hal::Vec2 a = job_->approach;
        if (job_->approach_attempts > 1) {
          const double ang = (job_->approach_attempts % 2 ? 0.5 : -0.5) * (job_->approach_attempts / 2);
          const double dx = a.x - job_->door.x, dy = a.y - job_->door.y;
          a = {job_->door.x + dx * std::cos(ang) - dy * std::sin(ang), job_->door.y + dx * std::sin(ang) + dy * std::cos(ang)};
        }
        motion_.go_to(mapper_->grid(), pose_, a, 0.35);
      }
      return;
    }
    case S::Face:
      if (!hal_.arm) return finish_job(false);  // nothing to open it with
      if (motion_.face(pose_, std::atan2(to_door.y, to_door.x))) next(S::Locate);
      return;
    case S::Locate: {
      if (job_->waiting_reply) return;
      if (hal_.cameras.empty()) return finish_job(false);
      auto img = hal_.cameras[0]->latest();
      if (!img) return;
      auto snap = std::make_shared<Snapshot>();
      snap->pose = pose_;
      snap->scan = last_scan_;
      snap->images = {*img};
      snap->cameras = {hal_.cameras[0]->info()};
      GroundingRequest g{{"door handle"}, 0, *img};
      job_->waiting_reply = true;
      submit(make_request(cfg_.self.id, g), Pending{PromptType::Grounding, "handle", 0, snap, "door handle"});
      return;
    }
    case S::Reach: {
      if (!job_->handle) return;
      if (job_->waypoints.empty()) {
        if (motion_.status() == MotionStatus::Moving) return;
        const hal::Vec2 to_handle = unit({job_->handle->x - pose_.x, job_->handle->y - pose_.y});
        if (!motion_.face(pose_, std::atan2(to_handle.y, to_handle.x), 0.04)) return;
        // Handle in the body frame.
        const double c = std::cos(pose_.yaw), s = std::sin(pose_.yaw);
        const double wx = job_->handle->x - pose_.x, wy = job_->handle->y - pose_.y;
        const double bx = c * wx + s * wy, by = -s * wx + c * wy, bz = job_->handle->z - pose_.z;
        ArmPlanner planner(hal_.arm_model, ArmPlanConfig{});
        auto free_space = [](double, double, double z) { return z < 0.05; };
        const auto q0 = hal_.arm->joints();
        std::optional<hal::JointVector> goal;
        for (const auto& seed : {kStowed, hal::JointVector{M_PI, -1.2, 1.4, -1.8, -M_PI / 2, 0}, q0})
          if (!goal) goal = planner.inverse_kinematics(bx - 0.02, by, bz, seed, free_space);
        if (!goal) return finish_job(false);
        auto path = planner.plan(q0, *goal, free_space);
        if (!path) return finish_job(false);
        job_->waypoints = *path;
        job_->waypoint = 0;
      }
      break;
    }
    case S::Pull:
      if (job_->waypoints.empty()) {
        ArmPlanner planner(hal_.arm_model, ArmPlanConfig{});
        auto free_space = [](double, double, double z) { return z < 0.05; };
        // Away from the door plane: backwards in the body frame.
        auto line = planner.straight_line(hal_.arm->joints(), -kPull, 0, 0, 10, free_space);
        if (!line) return finish_job(false);
        job_->waypoints = *line;
        job_->waypoint = 0;
      }
      break;
    case S::Retract:
      if (job_->waypoints.empty()) job_->waypoints = {kStowed};
      break;
    case S::Check: {
      if (job_->waiting_reply) return;
      if (t - job_->stage_started_s < 2.0) return;  // let the leaf swing
      auto img = hal_.cameras.empty() ? std::nullopt : hal_.cameras[0]->latest();
      if (!img) return;
      auto snap = std::make_shared<Snapshot>();
      snap->pose = pose_;
      snap->images = {*img};
      snap->cameras = {hal_.cameras[0]->info()};
      job_->waiting_reply = true;
      BlockedDoorRequest b{cfg_.self.id, cfg_.team, 0, *img};
      submit(make_request(cfg_.self.id, b), Pending{PromptType::BlockedDoor, "door_check", 0, snap});
      return;
    }
    case S::Done:
      return finish_job(true);
  }
  // Follow the joint waypoints of the current arm stage.
  if (job_->waypoint < job_->waypoints.size()) {
    const auto& target = job_->waypoints[job_->waypoint];
    const auto q = hal_.arm->joints();
    double err = 0;
    for (int i = 0; i < hal::kArmJoints; ++i) err = std::max(err, std::fabs(q[i] - target[i]));
    if (err < kJointTolerance) {
      ++job_->waypoint;
    } else if (!hal_.arm->command_joints(target)) {
      return finish_job(false);
    }
    if (job_->waypoint < job_->waypoints.size()) return;
  }
  switch (job_->stage) {
    case S::Reach: next(S::Pull); break;
    case S::Pull: next(S::Retract); break;
    case S::Retract: next(S::Check); break;
    default: break;
  }
}

void Agent::requests_tick() {
  const double t = now_s();
  for (auto& d : doors_) {
    if (d.requester != cfg_.self.id) continue;
    bool helper_lost = false;
    if (d.state == DoorState::Assigned && d.helper >= 0 && d.helper != cfg_.self.id) {
      auto it = team_.find(d.helper);
      helper_lost = it == team_.end() || it->second.lost;
    }
    const bool unanswered = d.state == DoorState::Requested && t - d.requested_s > kRequestRetryS;
    if ((unanswered || helper_lost || d.state == DoorState::Seen) && d.attempts < kMaxRequestAttempts &&
        t - d.requested_s > kRequestRetryS) {
      ++d.attempts;
      d.requested_s = t;
      d.state = DoorState::Requested;
      link_.publish(AssistRequestMsg{d.request_id, "closed door", d.position, d.approach, "open_door", -1});
    }
  }
}

}  // namespace dvlc::onboard
