// Capability-aware assistance (paper, Algorithm 1 lines 4-9): a robot that
// cannot operate a door asks; a capable teammate accepts, goes, opens it with
// its arm and reports. The same job serves a manipulator's own sightings.
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "onboard/agent/agent.hpp"
#include "onboard/agent/assist_job.hpp"
#include "onboard/agent/doorway_view.hpp"
#include "onboard/perception/grounding.hpp"
#include "onboard/planning/arm_planner.hpp"
#include "onboard/reasoning/reply_validator.hpp"

namespace dvlc::onboard {

namespace {
constexpr double kStandOff = 0.5;        // base centre to door plane when reaching (m)
constexpr double kPull = 0.3;            // end-effector pull away from the door (m)
constexpr double kJointTolerance = 0.03; // rad
constexpr double kStageTimeoutS = 25.0;
constexpr double kDoorwayClearHalfWidthM = 0.2;  // either side of a door's line: the leaf in a 0.15 m wall
constexpr double kDoorClearRadiusM = 0.5;        // no LiDAR gap: around the door's position
constexpr double kRequestRetryS = 25.0;
// A requester asks again every kRequestRetryS while nobody has taken the job
// (the helper is busy elsewhere: not counted), and up to kMaxRequestAttempts
// times after a job at the door failed or its helper was lost.
constexpr int kMaxRequestAttempts = 6;
// A helper whose job at a door failed takes other requests first: it declines
// that door for this long (another door may be the one that is really there).
constexpr double kFailedDoorCooldownS = 60.0;
constexpr int kMaxOwnDoorAttempts = 3;  // jobs a manipulator starts on a door it saw itself
constexpr double kDefaultHandleHeight = 1.0;

double dist(hal::Vec2 a, hal::Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }
hal::Vec2 unit(hal::Vec2 v) {
  const double n = std::max(1e-9, std::hypot(v.x, v.y));
  return {v.x / n, v.y / n};
}
const hal::JointVector kStowed{M_PI, -2.2, 2.0, -1.4, -M_PI / 2, 0};
constexpr double kHandleOffset = 0.06;  // a handle stands this far off the leaf (m)
constexpr double kHandleSearchRadius = 1.5;  // m from the door's position: a wide door's either end
constexpr double kRestandDistance = 0.25;    // a second look moving the handle this far: stand again
constexpr int kMaxRestands = 2;
}  // namespace

// The normal of the wall a door sits in, pointing to `toward`: the principal
// direction of the occupied cells around the door is the wall's; without
// enough of them, the direction to `toward` stands in. With `on_plane`, the
// door's position is moved onto the wall's line (the median offset of those
// cells along the normal) when they form a thin line: a door position from a
// teammate's image or a far LiDAR view may sit a hand's width off the wall,
// which is more than the grasp tolerance of an arm aimed at its handle.
hal::Vec2 door_normal(const GridMap& map, hal::Vec2 door, hal::Vec2 toward, hal::Vec2* on_plane) {
  const double r = 0.9;
  const auto c0 = map.to_cell(door.x, door.y);
  const int n = static_cast<int>(std::ceil(r / map.resolution()));
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  int count = 0;
  std::vector<hal::Vec2> cells;
  for (int dy = -n; dy <= n; ++dy)
    for (int dx = -n; dx <= n; ++dx) {
      const CellIndex c{c0.x + dx, c0.y + dy};
      if (map.at(c) != Cell::Occupied) continue;
      const auto w = map.to_world(c);
      if (std::hypot(w.x - door.x, w.y - door.y) > r) continue;
      sx += w.x, sy += w.y, sxx += w.x * w.x, syy += w.y * w.y, sxy += w.x * w.y;
      ++count;
      cells.push_back({w.x, w.y});
    }
  if (on_plane) *on_plane = door;
  hal::Vec2 fallback = unit({toward.x - door.x, toward.y - door.y});
  if (count < 6) return fallback;
  const double mx = sx / count, my = sy / count;
  const double cxx = sxx / count - mx * mx, cyy = syy / count - my * my, cxy = sxy / count - mx * my;
  const double angle = 0.5 * std::atan2(2 * cxy, cxx - cyy);  // wall direction
  hal::Vec2 nrm{-std::sin(angle), std::cos(angle)};
  if (nrm.x * fallback.x + nrm.y * fallback.y < 0) nrm = {-nrm.x, -nrm.y};
  if (on_plane) {
    // Thickness of the cell cloud across the wall: its smaller eigenvalue.
    const double minor = 0.5 * (cxx + cyy) - std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
    std::vector<double> off;
    off.reserve(cells.size());
    for (const auto& w : cells) off.push_back((w.x - door.x) * nrm.x + (w.y - door.y) * nrm.y);
    std::nth_element(off.begin(), off.begin() + off.size() / 2, off.end());
    const double d = off[off.size() / 2];
    const double max_thickness = std::max(0.1, 1.5 * map.resolution());
    // Within a cell the offset is the map's quantisation, not information.
    if (std::sqrt(std::max(0.0, minor)) < max_thickness && std::fabs(d) > map.resolution() && std::fabs(d) < 0.5)
      *on_plane = {door.x + d * nrm.x, door.y + d * nrm.y};
  }
  return nrm;
}

void Agent::on_assist_request(int from, const AssistRequestMsg& m) {
  if (m.capability == "pick_up") return on_pick_request(from, m);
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
  const bool capable =
      ((cfg_.self.can(m.capability) && hal_.arm) || cfg_.ablations.no_capability_awareness) && !immobile();
  // Asked again for the job under way: the requester presumed this robot lost
  // (its state messages lost) and released the job. Claim it again.
  if (job_ && job_->kind == AssistJob::Kind::Door && job_->request_id == m.request_id && job_->requester == from) {
    d->state = DoorState::Assigned;
    d->helper = cfg_.self.id;
    link_.publish(AssistAcceptMsg{m.request_id, from});
    return;
  }
  if (!capable || job_) return;
  if (now_s() - d->failed_s < kFailedDoorCooldownS) return;
  // One helper: the preferred one if it is alive and able, else the lowest id.
  int chosen = -1;
  auto able = [&](int id) {
    if (id == cfg_.self.id) return capable;
    for (const auto& r : cfg_.team)
      if (r.id == id)
        return (r.can(m.capability) || cfg_.ablations.no_capability_awareness) && teammate_can_assist(id);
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
  accept_door_request(*d, m.request_id, from, m.capability, m.position);
}

void Agent::accept_door_request(DoorRecord& door, uint32_t request_id, int requester, const std::string& capability,
                                hal::Vec2 at) {
  link_.publish(AssistAcceptMsg{request_id, requester});
  history_.add(cfg_.self.id, "accepted " + capability + " request of robot " + std::to_string(requester));
  emit(AgentEventKind::AssistAccept, capability, at);
  door.state = DoorState::Assigned;
  door.helper = cfg_.self.id;
  count_step("assist");
  start_job(door, request_id, requester);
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
  job_->normal = door_normal(mapper_->grid(), door.position, door.approach, &job_->door);
  job_->approach = {door.position.x + 0.75 * job_->normal.x, door.position.y + 0.75 * job_->normal.y};
  job_->started_s = job_->stage_started_s = now_s();
  set_mode(requester == cfg_.self.id ? Mode::Execute : Mode::Assist);
  link_.publish(GoalMsg{true, door.approach});
}

void Agent::clear_doorway(const std::optional<std::pair<hal::Vec2, hal::Vec2>>& doorway, hal::Vec2 door) {
  if (doorway)
    mapper_->clear_strip(doorway->first, doorway->second, kDoorwayClearHalfWidthM);
  else
    mapper_->clear_disc(door, kDoorClearRadiusM);
}

void Agent::finish_job(bool success) {
  if (!job_) return;
  if (job_->kind == AssistJob::Kind::Pick) return finish_pick(success);
  trace(cfg_.self.id, now_s(), "job %s in stage %d", success ? "done" : "FAILED", static_cast<int>(job_->stage));
  halt();
  if (hal_.arm && !job_->actuator_fault) hal_.arm->command_joints(kStowed);
  for (auto& d : doors_)
    if (dist(d.position, job_->door) < cfg_.same_target_distance) {
      d.state = success ? DoorState::Opened : DoorState::Seen;
      d.helper = -1;
      if (!success) d.failed_s = now_s();
    }
  if (success) {
    char buf[128];
    std::snprintf(buf, sizeof(buf), "opened door at (%.1f, %.1f)", job_->door.x, job_->door.y);
    history_.add(cfg_.self.id, buf);
    link_.publish(DiscoveryMsg{buf, "", false, job_->door});
    emit(AgentEventKind::DoorOpened, "door", job_->door);
    clear_doorway(job_->doorway, job_->door);
  } else {
    emit(AgentEventKind::Fallback, "execution_timeout: door at assist job");
  }
  if (job_->requester != cfg_.self.id || success) {
    AssistDoneMsg done{job_->request_id, job_->requester, success};
    if (success && job_->doorway) {
      done.has_doorway = true;
      std::tie(done.doorway_a, done.doorway_b) = *job_->doorway;
    }
    link_.publish(done);
  }
  if (!success) blacklist_.emplace_back(job_->approach, now_s() + 60.0);
  job_.reset();
  link_.publish(GoalMsg{false, {}});
  set_mode(Mode::Explore);
}

void Agent::on_handle_grounding(const Pending& p, const Json& reply) {
  if (!job_) return;
  if (job_->kind == AssistJob::Kind::Pick) return on_pick_grounding(p, reply);
  job_->waiting_reply = false;
  const auto& img = p.snap->images[p.camera];
  auto r = parse_grounding(reply, img.width, img.height);
  // The handle lies on the door's plane: intersect the box centre's bearing
  // with it (LiDAR rarely reaches a handle at arm's length from the base).
  job_->normal = door_normal(mapper_->grid(), job_->door, {p.snap->pose.x, p.snap->pose.y}, &job_->door);
  const hal::Vec2 n = job_->normal;
  HandlePoint h{job_->door.x + kHandleOffset * n.x, job_->door.y + kHandleOffset * n.y, kDefaultHandleHeight};
  bool on_door = false;  // the box's bearing met the door's plane near the door
  if (r.ok()) {
    const auto& cam = p.snap->cameras[p.camera];
    const double uc = 0.5 * (r.value->box.x_min + r.value->box.x_max) - 0.5;
    const double th = p.snap->pose.yaw + cam.yaw_offset + pixel_bearing(cam, uc);
    const hal::Vec2 dir{std::cos(th), std::sin(th)}, c{p.snap->pose.x, p.snap->pose.y};
    const double denom = dir.x * n.x + dir.y * n.y;
    if (std::fabs(denom) > 0.2) {
      const double t = ((job_->door.x - c.x) * n.x + (job_->door.y - c.y) * n.y) / denom;
      const hal::Vec2 on_leaf{c.x + t * dir.x, c.y + t * dir.y};
      // Within a wide door's width: the door's position may be either end of
      // it (a requester's fix on the hinge side put a handle at the latch
      // 1.1 m away out of reach of a 1 m limit, and the arm pulled at the hinge).
      if (t > 0 && dist(on_leaf, job_->door) < kHandleSearchRadius) {
        on_door = true;
        h.x = on_leaf.x + kHandleOffset * n.x;
        h.y = on_leaf.y + kHandleOffset * n.y;
        const double fx = (cam.width / 2.0) / std::tan(cam.hfov / 2.0);
        const double vc = 0.5 * (r.value->box.y_min + r.value->box.y_max);
        const double z = p.snap->pose.z + cam.mount_height + t * (cam.height / 2.0 - vc) / fx;
        if (z > 0.5 && z < 1.6) h.z = z;
      }
    }
  }
  if (job_->handle && job_->refined) {
    // Second look, straight ahead: keep the stand-off, take the better fix
    // (not the default when this look missed the door).
    const HandlePoint before = *job_->handle;
    if (r.ok() && on_door) job_->handle = h;
    trace(cfg_.self.id, now_s(), "handle refined to (%.2f, %.2f, %.2f)", job_->handle->x, job_->handle->y,
          job_->handle->z);
    // Moved along the door by more than the arm can make up from where the
    // base stands (the first look took the wrong end of a wide door): stand
    // in front of it again and take another look from there.
    if (std::hypot(job_->handle->x - before.x, job_->handle->y - before.y) > kRestandDistance &&
        job_->restands < kMaxRestands) {
      ++job_->restands;
      job_->refined = false;
      faced_s_ = -1;  // the next look from an image taken standing still there
      job_->approach = {job_->handle->x + kStandOff * n.x, job_->handle->y + kStandOff * n.y};
      job_->waypoints.clear();
      motion_.go_to(mapper_->grid(), pose_, job_->approach, 0.08);
    }
    return;
  }
  job_->handle = h;
  trace(cfg_.self.id, now_s(), "handle at (%.2f, %.2f, %.2f) (%s), door (%.2f, %.2f)", h.x, h.y, h.z,
        r.ok() ? "grounded" : "default", job_->door.x, job_->door.y);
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
  // The image may miss a door that is still closed (the base looks at the
  // wall beside it): the sweep taken with it has the last word on a door the
  // rays stop on all along its line.
  DoorwayView lidar;
  if (hal_.lidar) {
    hal::Pose sensor = p.snap->scan_pose;
    sensor.z += hal_.lidar->mount_height();
    lidar = view_doorway(p.snap->scan, sensor, job_->door, job_->normal);
  }
  trace(cfg_.self.id, now_s(), "door check: image says %s, LiDAR %s (gap %.2f m, %d bins on the line)",
        !r.ok() ? "nothing valid" : r.value->need_operate ? "closed" : "open", to_string(lidar.state), lidar.gap_m,
        lidar.blocked_bins);
  if (r.ok() && !r.value->need_operate && lidar.state != DoorwayState::Closed) {
    if (lidar.state == DoorwayState::Open) job_->doorway = std::make_pair(lidar.gap_a, lidar.gap_b);
    job_->stage = AssistJob::Stage::Done;
    return;
  }
  // Still closed: one more attempt from the start of the approach.
  if (++job_->open_attempts >= 2) return finish_job(false);
  job_->stage = AssistJob::Stage::Locate;
  job_->stage_started_s = now_s();
  job_->waypoints.clear();
  job_->handle.reset();
  job_->refined = false;
}

void Agent::assist_tick() {
  if (!job_) return;
  if (job_->kind == AssistJob::Kind::Pick) return pick_tick();
  using S = AssistJob::Stage;
  const double t = now_s();
  // The drive to the door is bounded by the motion controller (no progress
  // for its stuck window: failed, then a few other approach points) and by
  // the job's timeout, not by the stage timeout: a route across the building
  // on a real base (ramps, re-enable after a stop) takes longer than it.
  const bool stage_late = job_->stage != S::Navigate && t - job_->stage_started_s > kStageTimeoutS;
  if (t - job_->started_s > cfg_.assist_timeout_s || stage_late) {
    trace(cfg_.self.id, t, "job timeout in stage %d", static_cast<int>(job_->stage));
    finish_job(false);
    return;
  }
  auto next = [&](S s) {
    trace(cfg_.self.id, t, "job stage %d -> %d", static_cast<int>(job_->stage), static_cast<int>(s));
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
      auto snap = snapshot({0});
      // An image taken after the body stopped turning.
      if (snap->images[0].empty() || hal::to_seconds(snap->images[0].stamp) < job_->stage_started_s + 0.05) return;
      GroundingRequest g{{"door handle"}, 0, snap->images[0]};
      job_->waiting_reply = true;
      submit(make_request(cfg_.self.id, g), Pending{PromptType::Grounding, "handle", 0, snap, "door handle"});
      return;
    }
    case S::Reach: {
      if (!job_->handle) return;
      if (job_->waypoints.empty()) {
        if (motion_.status() == MotionStatus::Moving) return;
        const hal::Vec2 to_handle = unit({job_->handle->x - pose_.x, job_->handle->y - pose_.y});
        if (!motion_.face(pose_, std::atan2(to_handle.y, to_handle.x), 0.04)) {
          faced_s_ = -1;
          return;
        }
        if (faced_s_ < 0) faced_s_ = t;
        if (!job_->refined) {
          // Look again with the handle near the image centre, where a small
          // bearing error costs least, from an image taken standing still.
          auto snap = snapshot({0});
          if (snap->images[0].empty() || hal::to_seconds(snap->images[0].stamp) < faced_s_ + 0.05) return;
          job_->refined = true;
          job_->waiting_reply = true;
          GroundingRequest g{{"door handle"}, 0, snap->images[0]};
          submit(make_request(cfg_.self.id, g), Pending{PromptType::Grounding, "handle", 0, snap, "door handle"});
          return;
        }
        if (job_->waiting_reply) return;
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
        if (!line) {
          // Position-only steps along the line, each seeded by the last.
          const auto q0 = hal_.arm->joints();
          const auto ee = hal_.arm_model.forward_kinematics(q0);
          std::vector<hal::JointVector> steps;
          hal::JointVector q = q0;
          for (int k = 1; k <= 12; ++k) {
            auto qk = planner.inverse_kinematics(ee.x() - kPull * k / 12.0, ee.y(), ee.z(), q, free_space);
            if (!qk) break;
            q = *qk;
            steps.push_back(q);
          }
          if (steps.size() < 9) return finish_job(false);  // could not pull far enough
          line = steps;
        }
        job_->waypoints = *line;
        job_->waypoint = 0;
      }
      break;
    case S::Retract:
      if (job_->waypoints.empty()) job_->waypoints = {kStowed};
      break;
    case S::Check: {
      if (job_->waiting_reply) return;
      if (hal_.cameras.empty()) return finish_job(false);
      auto snap = snapshot({0});
      if (snap->images[0].empty() || hal::to_seconds(snap->images[0].stamp) < job_->stage_started_s + 1.5) return;
      job_->waiting_reply = true;
      BlockedDoorRequest b{cfg_.self.id, cfg_.team, 0, snap->images[0]};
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
    case S::Reach: {
      const auto t_ee = hal_.arm_model.forward_kinematics(hal_.arm->joints());
      const double c = std::cos(pose_.yaw), sn = std::sin(pose_.yaw);
      trace(cfg_.self.id, t, "reached: ee (%.2f, %.2f, %.2f) handle (%.2f, %.2f, %.2f)", pose_.x + c * t_ee.x() - sn * t_ee.y(),
            pose_.y + sn * t_ee.x() + c * t_ee.y(), pose_.z + t_ee.z(), job_->handle->x, job_->handle->y, job_->handle->z);
      next(S::Pull);
      break;
    }
    case S::Pull: next(S::Retract); break;
    case S::Retract: next(S::Check); break;
    default: break;
  }
}

void Agent::requests_tick() {
  pick_requests_tick();
  const double t = now_s();
  // A free manipulator takes the nearest door still waiting for a helper: one
  // it asked for help with while it was busy with another, or a teammate's
  // request that came in meanwhile (its requester may be gone since and
  // never ask again).
  if (cfg_.self.can("open_door") && hal_.arm && !immobile() && !job_) {
    DoorRecord* pick = nullptr;
    double nearest = std::numeric_limits<double>::infinity();
    for (auto& d : doors_) {
      const bool own = d.requester == cfg_.self.id;
      // Its own door after failed jobs: a few more tries, each after the cooldown.
      const bool waiting = d.state == DoorState::Requested ||
                           (own && d.state == DoorState::Seen && d.attempts < kMaxOwnDoorAttempts);
      if (!waiting || d.requester < 0 || t - d.failed_s < kFailedDoorCooldownS) continue;
      const double r = dist(d.position, {pose_.x, pose_.y});
      if (r < nearest) nearest = r, pick = &d;
    }
    if (pick && pick->requester != cfg_.self.id) {
      accept_door_request(*pick, pick->request_id, pick->requester, "open_door", pick->position);
    } else if (pick) {
      pick->state = DoorState::Assigned;
      pick->helper = cfg_.self.id;
      ++pick->attempts;
      set_mode(Mode::Execute);
      count_step("execute");
      start_job(*pick, pick->request_id, pick->requester);
    }
  }
  for (auto& d : doors_) {
    if (d.requester != cfg_.self.id) continue;
    bool helper_lost = false;
    if (d.state == DoorState::Assigned && d.helper >= 0 && d.helper != cfg_.self.id) {
      auto it = team_.find(d.helper);
      helper_lost = it == team_.end() || it->second.lost;
    }
    // A lost helper's job is released at once (a capable teammate may take
    // it now); otherwise the request is repeated every kRequestRetryS.
    if (!helper_lost && t - d.requested_s <= kRequestRetryS) continue;
    const bool unanswered = d.state == DoorState::Requested;
    const bool failed = helper_lost || d.state == DoorState::Seen;
    if (unanswered || (failed && d.attempts < kMaxRequestAttempts)) {
      if (failed) ++d.attempts;
      if (helper_lost)
        history_.add(cfg_.self.id, "released the door job of lost robot " + std::to_string(d.helper) + ", asking again");
      d.requested_s = t;
      d.state = DoorState::Requested;
      link_.publish(AssistRequestMsg{d.request_id, "closed door", d.position, d.approach, "open_door", -1});
      if (failed) emit(AgentEventKind::AssistRequest, helper_lost ? "open_door (helper lost)" : "open_door (again)", d.position);
    }
  }
}

}  // namespace dvlc::onboard
