// Picking objects up (paper, Algorithm 1 lines 4-9, for pick_up): a robot
// that grounds an object the task wants picked and cannot pick asks; a
// teammate with an arm and the pick_up function accepts, goes there, faces
// the object, grounds it again with its front camera, reaches it with the
// arm, closes the gripper, lifts it stowed and reports "picked up ...".
// A manipulator that grounds such an object itself picks it at once.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "onboard/agent/agent.hpp"
#include "onboard/agent/assist_job.hpp"
#include "onboard/perception/grounding.hpp"
#include "onboard/planning/arm_planner.hpp"
#include "onboard/reasoning/reply_validator.hpp"
#include "onboard/reasoning/task_language.hpp"

namespace dvlc::onboard {

namespace {
constexpr double kPickStandOff = 0.6;      // base centre to object when reaching (m)
constexpr double kLocateRange = 1.4;       // first look from here: the LiDAR still sees a table top (m)
constexpr double kMaxReach = 0.68;         // creep closer when farther than this (m)
constexpr double kPreGraspLift = 0.10;     // approach the object from this far above (m)
constexpr double kCreepSpeed = 0.08;       // m/s
constexpr double kCreepLimitS = 6.0;        // edging closer this long without reach: another side
constexpr int kMaxPickApproaches = 3;
constexpr double kPickRetryS = 25.0;
constexpr int kMaxPickRequests = 6;
constexpr double kJointTolerance = 0.03;   // rad
constexpr double kStageTimeoutS = 25.0;
constexpr double kGroundedNear = 0.6;      // a re-grounded object farther than this from the request is not it (m)
const hal::JointVector kStowed{M_PI, -2.2, 2.0, -1.4, -M_PI / 2, 0};

double dist(hal::Vec2 a, hal::Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }
hal::Vec2 unit(hal::Vec2 v) {
  const double n = std::max(1e-9, std::hypot(v.x, v.y));
  return {v.x / n, v.y / n};
}
// The class a request names ("red cup" -> cup), for the history.
std::string class_word(const std::string& object) {
  const auto cls = object_class_of(object);
  return cls ? class_label(*cls) : object;
}
}  // namespace

void Agent::request_pick(const std::string& object, hal::Vec2 where) {
  set_mode(Mode::Request);
  PickRequest q{next_request_id_++, object, where, now_s(), 1};
  pick_requests_.push_back(q);
  int preferred = -1;
  for (const auto& r : cfg_.team)
    if (r.id != cfg_.self.id && r.can("pick_up") && !team_[r.id].lost) {
      preferred = r.id;
      break;
    }
  link_.publish(AssistRequestMsg{q.id, object, where, where, "pick_up", preferred});
  history_.add(cfg_.self.id, "requested pick_up of " + object);
  emit(AgentEventKind::AssistRequest, "pick_up", where);
  count_step("request");
  set_mode(Mode::Explore);
}

void Agent::pick_requests_tick() {
  const double t = now_s();
  for (auto it = pick_requests_.begin(); it != pick_requests_.end();) {
    // Done when someone says it is picked up.
    bool done = false;
    for (const auto& h : history_.entries())
      if (h.statement.rfind("picked up ", 0) == 0 && h.statement.find(class_word(it->object)) != std::string::npos)
        done = true;
    if (done || it->attempts >= kMaxPickRequests) {
      it = pick_requests_.erase(it);
      continue;
    }
    if (t - it->sent_s > kPickRetryS) {
      it->sent_s = t;
      ++it->attempts;
      link_.publish(AssistRequestMsg{it->id, it->object, it->position, it->position, "pick_up", -1});
    }
    ++it;
  }
}

void Agent::on_pick_request(int from, const AssistRequestMsg& m) {
  for (const auto& h : history_.entries())
    if (h.action_robot_id == cfg_.self.id && h.statement.rfind("picked up ", 0) == 0 &&
        h.statement.find(class_word(m.target)) != std::string::npos) {
      link_.publish(AssistDoneMsg{m.request_id, from, true});  // done already: say so again
      return;
    }
  const bool capable =
      (cfg_.self.can(m.capability) || cfg_.ablations.no_capability_awareness) && hal_.arm && !immobile();
  if (!capable || job_) return;  // a busy (or faulted) helper is asked again later
  auto able = [&](int id) {
    if (id == cfg_.self.id) return true;
    for (const auto& r : cfg_.team)
      if (r.id == id)
        return (r.can(m.capability) || cfg_.ablations.no_capability_awareness) && teammate_can_assist(id);
    return false;
  };
  int chosen = -1;
  if (m.preferred_robot >= 0 && able(m.preferred_robot)) chosen = m.preferred_robot;
  else
    for (const auto& r : cfg_.team)
      if (r.id != from && able(r.id) && r.can("pick_up")) {
        chosen = r.id;
        break;
      }
  if (chosen != cfg_.self.id) return;
  link_.publish(AssistAcceptMsg{m.request_id, from});
  history_.add(cfg_.self.id, "accepted pick_up request of robot " + std::to_string(from));
  emit(AgentEventKind::AssistAccept, m.capability, m.position);
  count_step("assist");
  start_pick_job(m.target, m.position, m.request_id, from);
}

void Agent::start_pick_job(const std::string& object, hal::Vec2 where, uint32_t request_id, int requester) {
  if (goal_) {
    goal_.reset();
    link_.publish(GoalMsg{false, {}});
  }
  motion_.stop();
  job_ = std::make_unique<AssistJob>();
  job_->kind = AssistJob::Kind::Pick;
  job_->object = object;
  job_->request_id = request_id;
  job_->requester = requester;
  job_->door = where;  // the object's position
  const hal::Vec2 back = unit({pose_.x - where.x, pose_.y - where.y});
  job_->normal = back;
  job_->approach = {where.x + kLocateRange * back.x, where.y + kLocateRange * back.y};
  job_->started_s = job_->stage_started_s = now_s();
  set_mode(requester == cfg_.self.id ? Mode::Execute : Mode::Assist);
  link_.publish(GoalMsg{true, job_->approach});
  trace(cfg_.self.id, now_s(), "pick job: %s at (%.2f, %.2f)", object.c_str(), where.x, where.y);
}

void Agent::finish_pick(bool success) {
  if (!job_) return;
  trace(cfg_.self.id, now_s(), "pick job %s in stage %d", success ? "done" : "FAILED", static_cast<int>(job_->stage));
  halt();
  if (hal_.arm && !job_->actuator_fault) {
    hal_.arm->command_joints(kStowed);
    if (!success) hal_.arm->set_gripper(false);
  }
  if (success) {
    char buf[160];
    std::snprintf(buf, sizeof(buf), "picked up %s at (%.1f, %.1f)", job_->object.c_str(), job_->door.x, job_->door.y);
    history_.add(cfg_.self.id, buf);
    link_.publish(DiscoveryMsg{buf, "", false, job_->door});
    emit(AgentEventKind::AssistDone, buf, job_->door);
  } else {
    emit(AgentEventKind::Fallback, "execution_timeout: pick up " + job_->object);
    blacklist_.emplace_back(job_->approach, now_s() + 60.0);
  }
  if (job_->requester != cfg_.self.id) link_.publish(AssistDoneMsg{job_->request_id, job_->requester, success});
  job_.reset();
  link_.publish(GoalMsg{false, {}});
  set_mode(Mode::Explore);
}

// The job looks for the object with its own cameras: a verification over
// the panorama ("Pick up the <object>.") names the photo, a grounding there
// gives the box, LiDAR depth in the box the position. Far from it: go there
// first; within reach: reach for it.
void Agent::on_pick_grounding(const Pending& p, const Json& reply) {
  if (!job_) return;
  job_->waiting_reply = false;
  const double t = now_s();
  if (p.type == PromptType::Verification) {
    auto v = parse_verification(reply, static_cast<int>(p.snap->images.size()));
    if (!v.ok() || !v.value->found || v.value->in_which_photo.empty()) {
      // Not in view: look again (the body turns a quarter each time), then give up.
      if (++job_->open_attempts > 4) return finish_pick(false);
      job_->stage = AssistJob::Stage::Face;
      job_->stage_started_s = t;
      job_->normal = {-job_->normal.y, job_->normal.x};
      return;
    }
    const int cam = v.value->in_which_photo.front();
    GroundingRequest g{{job_->object}, cam, p.snap->images[cam]};
    job_->waiting_reply = true;
    submit(make_request(cfg_.self.id, g), Pending{PromptType::Grounding, "handle", cam, p.snap, job_->object});
    return;
  }
  const auto& img = p.snap->images[p.camera];
  auto r = parse_grounding(reply, img.width, img.height);
  if (!r.ok()) return finish_pick(false);
  const auto& cam = p.snap->cameras[p.camera];
  const double mount = hal_.lidar ? hal_.lidar->mount_height() : 0.0;
  GroundingHints sweep;
  sweep.scan_pose = p.snap->scan_pose;
  auto g = ground_box(r.value->box, cam, p.snap->pose, p.snap->scan, mount, mapper_->grid(), cfg_.grounding, sweep);
  const hal::Vec2 c{p.snap->pose.x, p.snap->pose.y};
  // Up close the map ray's hit stands even beside an edge (the job has a
  // position already; a LiDAR fix, below, is kept over it).
  if (!(g.ok || g.peeks_past_edge)) return finish_pick(false);
  // The height from the box's centre row at the grounded range.
  const double fx = (cam.width / 2.0) / std::tan(cam.hfov / 2.0);
  const double vc = 0.5 * (r.value->box.y_min + r.value->box.y_max);
  const double z = p.snap->pose.z + cam.mount_height + g.range * (cam.height / 2.0 - vc) / fx;
  // Up close the LiDAR passes under a table top: a ray through the map then
  // stops at the table's edge, so an earlier LiDAR fix is kept.
  if (!g.ray_fallback || !job_->lidar_fix) {
    job_->door = g.position;
    if (z > 0.05 && z < 1.6) job_->object_z = z;
    job_->lidar_fix = job_->lidar_fix || !g.ray_fallback;
  }
  trace(cfg_.self.id, t, "pick: %s at (%.2f, %.2f, %.2f), %.2f m away (%s)", job_->object.c_str(), g.position.x,
        g.position.y, job_->object_z, g.range, g.ray_fallback ? "ray" : "lidar");
  if (dist(c, job_->door) > 1.0 && ++job_->regrounds <= 6) {
    // Seen, but not within reach: go to it.
    const hal::Vec2 back = unit({c.x - job_->door.x, c.y - job_->door.y});
    job_->normal = back;
    job_->approach = {job_->door.x + kPickStandOff * back.x, job_->door.y + kPickStandOff * back.y};
    job_->stage = AssistJob::Stage::Navigate;
    job_->stage_started_s = t;
    motion_.go_to(mapper_->grid(), pose_, job_->approach, 0.35);
    return;
  }
  job_->handle = HandlePoint{job_->door.x, job_->door.y, job_->object_z};
  job_->stage = AssistJob::Stage::Reach;
  job_->stage_started_s = t;
  job_->waypoints.clear();
}

void Agent::pick_tick() {
  using S = AssistJob::Stage;
  const double t = now_s();
  const bool stage_late = job_->stage != S::Navigate && t - job_->stage_started_s > kStageTimeoutS;
  if (t - job_->started_s > cfg_.assist_timeout_s || stage_late) {
    trace(cfg_.self.id, t, "pick job timeout in stage %d", static_cast<int>(job_->stage));
    return finish_pick(false);
  }
  auto next = [&](S s) {
    job_->stage = s;
    job_->stage_started_s = t;
    job_->waypoints.clear();
    job_->waypoint = 0;
  };
  const hal::Vec2 to_object = unit({job_->door.x - pose_.x, job_->door.y - pose_.y});
  switch (job_->stage) {
    case S::Navigate: {
      const auto st = motion_.status();
      if (st == MotionStatus::Arrived || (st != MotionStatus::Moving && dist({pose_.x, pose_.y}, job_->door) < 1.0))
        return next(S::Face);
      if (st != MotionStatus::Moving) {
        if (job_->approach_attempts++ > 3) return finish_pick(false);
        hal::Vec2 a = job_->approach;
        if (job_->approach_attempts > 1) {  // around the object on our side
          const double ang = (job_->approach_attempts % 2 ? 0.6 : -0.6) * (job_->approach_attempts / 2);
          const double dx = a.x - job_->door.x, dy = a.y - job_->door.y;
          a = {job_->door.x + dx * std::cos(ang) - dy * std::sin(ang), job_->door.y + dx * std::sin(ang) + dy * std::cos(ang)};
        }
        motion_.go_to(mapper_->grid(), pose_, a, 0.35);
      }
      return;
    }
    case S::Face: {
      if (!hal_.arm || !hal_.base) return finish_pick(false);  // nothing to pick it with
      // Towards the object, or after a miss the next quarter turn.
      const hal::Vec2 look = job_->open_attempts > 0 ? hal::Vec2{-job_->normal.x, -job_->normal.y} : to_object;
      if (motion_.face(pose_, std::atan2(look.y, look.x), 0.06)) next(S::Locate);
      return;
    }
    case S::Locate: {
      if (job_->waiting_reply) return;
      if (hal_.cameras.empty()) return finish_pick(false);
      std::vector<size_t> all;
      for (size_t k = 0; k < hal_.cameras.size(); ++k) all.push_back(k);
      auto snap = snapshot(all);
      if (snap->images.empty() || snap->images[0].empty() ||
          hal::to_seconds(snap->images[0].stamp) < job_->stage_started_s + 0.3)
        return;
      VerificationRequest v{cfg_.self.id, "Pick up the " + job_->object + ".", {}, snap->images};
      job_->waiting_reply = true;
      // Answered through on_handle_grounding, which hands pick jobs here.
      submit(make_request(cfg_.self.id, v), Pending{PromptType::Verification, "handle", -1, snap, job_->object});
      return;
    }
    case S::Reach: {
      if (job_->waypoints.empty()) {
        const double c = std::cos(pose_.yaw), s = std::sin(pose_.yaw);
        const double wx = job_->door.x - pose_.x, wy = job_->door.y - pose_.y;
        const double bx = c * wx + s * wy, by = -s * wx + c * wy, bz = job_->object_z - pose_.z;
        if (!motion_.face(pose_, std::atan2(wy, wx), 0.04)) return;
        if (std::hypot(bx, by) > kMaxReach) {
          if (t - job_->stage_started_s > kCreepLimitS && job_->approach_attempts < kMaxPickApproaches) {
            // Edging closer got nowhere (a table edge or a chair in the
            // way): stand off on another side of the object and try again.
            ++job_->approach_attempts;
            hal_.base->stop();
            const double ang = (job_->approach_attempts % 2 ? 0.7 : -0.7) * ((job_->approach_attempts + 1) / 2);
            const double dx = pose_.x - job_->door.x, dy = pose_.y - job_->door.y;
            const double n = std::max(1e-6, std::hypot(dx, dy));
            const hal::Vec2 back{(dx * std::cos(ang) - dy * std::sin(ang)) / n, (dx * std::sin(ang) + dy * std::cos(ang)) / n};
            job_->normal = back;
            job_->approach = {job_->door.x + kPickStandOff * back.x, job_->door.y + kPickStandOff * back.y};
            trace(cfg_.self.id, t, "pick: out of reach at (%.2f, %.2f), approaching from (%.2f, %.2f)", pose_.x, pose_.y,
                  job_->approach.x, job_->approach.y);
            next(S::Navigate);
            motion_.go_to(mapper_->grid(), pose_, job_->approach, 0.35);
            return;
          }
          motion_.creep(pose_, kCreepSpeed);  // edge closer; a contact stops the body
          return;
        }
        hal_.base->stop();
        hal_.arm->set_gripper(false);
        ArmPlanner planner(hal_.arm_model, ArmPlanConfig{});
        auto free_space = [](double, double, double z) { return z < 0.05; };
        const auto q0 = hal_.arm->joints();
        std::optional<hal::JointVector> above, at;
        for (const auto& seed : {kStowed, hal::JointVector{M_PI, -1.2, 1.4, -1.8, -M_PI / 2, 0}, q0}) {
          if (!above) above = planner.inverse_kinematics(bx, by, bz + kPreGraspLift, seed, free_space);
          if (above && !at) at = planner.inverse_kinematics(bx, by, bz, *above, free_space);
        }
        if (!above || !at) return finish_pick(false);
        auto path = planner.plan(q0, *above, free_space);
        if (!path) return finish_pick(false);
        job_->waypoints = *path;
        job_->waypoints.push_back(*at);
        job_->waypoint = 0;
      }
      break;
    }
    case S::Pull:  // close the gripper on it
      hal_.arm->set_gripper(true);
      if (t - job_->stage_started_s > 0.5) next(S::Retract);
      return;
    case S::Retract:
      if (job_->waypoints.empty()) job_->waypoints = {kStowed};
      break;
    default:
      return finish_pick(true);
  }
  if (job_->waypoint < job_->waypoints.size()) {
    const auto& target = job_->waypoints[job_->waypoint];
    const auto q = hal_.arm->joints();
    double err = 0;
    for (int i = 0; i < hal::kArmJoints; ++i) err = std::max(err, std::fabs(q[i] - target[i]));
    if (err < kJointTolerance) ++job_->waypoint;
    else if (!hal_.arm->command_joints(target)) return finish_pick(false);
    if (job_->waypoint < job_->waypoints.size()) return;
  }
  if (job_->stage == S::Reach) next(S::Pull);
  else if (job_->stage == S::Retract) finish_pick(true);
}

}  // namespace dvlc::onboard
