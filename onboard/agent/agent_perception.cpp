// Perception and memory steps of the loop (paper, Algorithm 1, lines 1-9 and
// 14-15): multi-view verification -> single-view grounding -> LiDAR depth ->
// global position -> capability check -> execute or request; the blocked-door
// check; scene summaries for room descriptions; room classification and the
// task-relevant room choice; the termination check against the original
// instruction and all robots' evidence.
#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "hal/object_vocabulary.hpp"
#include "onboard/agent/agent.hpp"
#include "onboard/agent/assist_job.hpp"
#include "onboard/agent/scene_objects.hpp"
#include "onboard/perception/grounding.hpp"
#include "onboard/reasoning/reply_validator.hpp"
#include "onboard/reasoning/task_language.hpp"

namespace dvlc::onboard {

namespace {
constexpr double kEnteredMarginM = 0.8;  // labelling a room from where the robot stands
constexpr double kEntryExtraMarginM = 0.6;  // the entry goal lies this much deeper
constexpr double kEntryToleranceM = 0.4;    // and is reached this closely
constexpr double kNewViewM = 2.0;          // a room checked again is looked at from this far from before
// A closed door is as tall as a person; what stands in front of it (a table,
// chairs, a crate) is lower. Above this height the points in a door's box are
// the leaf's, not an occluder's.
constexpr double kAboveFurnitureZ = 1.25;  // m, world
// A report is corrected by a LiDAR fix from at most this share of its range,
// when that moves it by more than this.
constexpr double kRefineRangeRatio = 0.6, kRefineMinShiftM = 0.3;
// A found object's place is on the object (its LiDAR face, in its own
// occupied cells, which are in no room): its room is the nearest within this.
constexpr double kObjectRoomRadiusM = 0.5;
// A photo is of the region its nearest metre shows (room_segmentation's region_ahead).
constexpr double kPhotoNearM = 1.0;

double dist(hal::Vec2 a, hal::Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The vocabulary's class of what the model named ("mug": a cup), or null.
const hal::ObjectClass* named_class(const std::string& object) {
  const auto cls = object_class_of(object);
  return cls ? hal::find_object_class(*cls) : nullptr;
}

// Grounding hints from the named class: how high its top usually is (a cup
// on a counter) and whether it hangs on a wall, for placing it where the
// LiDAR does not reach it.
GroundingHints class_hints(const std::string& object, const hal::Image* image, const hal::Pose& scan_pose) {
  GroundingHints h;
  if (const hal::ObjectClass* c = named_class(object)) {
    h.top_z = c->default_height;
    h.mounted = c->mounted;
  }
  h.image = image;
  h.scan_pose = scan_pose;
  return h;
}

std::set<int> team_ids(const std::vector<RobotDescription>& team) {
  std::set<int> s;
  for (const auto& r : team) s.insert(r.id);
  return s;
}

}  // namespace

void Agent::perception_tick() {
  const double t = now_s();
  if (t - last_perception_s_ < cfg_.perception_period_s) return;
  if (in_flight("verify") || in_flight("door") || in_flight("ground")) return;
  std::vector<size_t> all;
  for (size_t k = 0; k < hal_.cameras.size(); ++k) all.push_back(k);
  auto snap = snapshot(all);
  if (snap->images.empty()) return;
  last_perception_s_ = t;

  VerificationRequest v{cfg_.self.id, mission_, history_.entries(), snap->images};
  submit(make_request(cfg_.self.id, std::move(v)), Pending{PromptType::Verification, "verify", -1, snap});
  // The blocked-door check, one request per camera (B, B1..B3).
  for (size_t k = 0; k < snap->images.size(); ++k) {
    if (snap->images[k].empty()) continue;
    BlockedDoorRequest b{cfg_.self.id, cfg_.team, static_cast<int>(k), snap->images[k]};
    submit(make_request(cfg_.self.id, std::move(b)), Pending{PromptType::BlockedDoor, "door", static_cast<int>(k), snap});
  }
  const double moved = std::hypot(snap->pose.x - last_summary_at_.x, snap->pose.y - last_summary_at_.y);
  const bool far = cfg_.summary_distance_m > 0 && moved >= cfg_.summary_distance_m;
  if ((t - last_summary_s_ >= cfg_.summary_period_s || far) && !in_flight("summary")) {
    last_summary_s_ = t;
    last_summary_at_ = {snap->pose.x, snap->pose.y};
    // The scene description d_{i,t}: what this panorama shows, so no history
    // (a history line would put every found target into every room).
    TaskSummaryRequest s{cfg_.self.id, mission_, {}, snap->images};
    submit(make_request(cfg_.self.id, std::move(s)), Pending{PromptType::TaskSummary, "summary", -1, snap});
  }
}

void Agent::on_verification(const Pending& p, const Json& reply) {
  auto r = parse_verification(reply, static_cast<int>(p.snap->images.size()));
  if (!r.ok()) {
    emit(AgentEventKind::Fallback, "verification: " + r.error);
    return;
  }
  if (!r.value->found || r.value->in_which_photo.empty()) return;
  const int cam = r.value->in_which_photo.front();
  // The object, then the task it serves (whether it is to be operated on).
  GroundingRequest g{{r.value->object, mission_}, cam, p.snap->images[cam]};
  Pending q{PromptType::Grounding, "ground", cam, p.snap, r.value->object};
  submit(make_request(cfg_.self.id, std::move(g)), q);
}

void Agent::on_grounding(const Pending& p, const Json& reply) {
  const auto& img = p.snap->images[p.camera];
  auto r = parse_grounding(reply, img.width, img.height);
  if (!r.ok()) {
    emit(AgentEventKind::Fallback, "grounding: " + r.error);
    return;
  }
  // Part of the object only: cut off by one side of the image (seen: an
  // extinguisher 6 m away grounded on the door frame at 2.8 m that cut it
  // off; a drone's view of an extinguisher right below it, grounded on the
  // wall 1 m away), or a sliver past a door jamb (box 3 x 25 px, grounded on
  // the jamb 2.9 m from it). Grounded from a later, whole view instead.
  // Tried and not kept: going at once to look again from where the whole
  // object would show (1.5 m off it; far enough for its height to fit when
  // cut at the top or bottom). On generated buildings 1-20, seed 1: dvlc
  // hospitals 74.7 -> 73.4 s but one more bad grounding (a stretcher placed
  // on its door jamb from the new view), ruins 126.8 -> 131.1 s, homes 114.2
  // -> 113.7 s; greedy ruins 133.3 -> 140.1 s.
  const auto& box = r.value->box;
  if (const PartialView part = partial_view(box, img.width, img.height); part != PartialView::None) {
    trace(cfg_.self.id, now_s(), "ground %s: box [%d %d %d %d] %s, waiting for a whole view", p.object.c_str(),
          box.x_min, box.y_min, box.x_max, box.y_max,
          part == PartialView::Sliver ? "is a sliver past an occluder" : "cut off by the image edge");
    return;
  }
  const double mount = hal_.lidar ? hal_.lidar->mount_height() : 0.0;
  auto g = ground_box(r.value->box, p.snap->cameras[p.camera], p.snap->pose, p.snap->scan, mount, mapper_->grid(),
                      cfg_.grounding, class_hints(p.object, &img, p.snap->scan_pose));
  trace(cfg_.self.id, now_s(), "ground %s: box [%d %d %d %d] cam %d from (%.2f, %.2f) -> %s (%.2f, %.2f) range %.2f, %d points%s",
        p.object.c_str(), r.value->box.x_min, r.value->box.y_min, r.value->box.x_max, r.value->box.y_max, p.camera,
        p.snap->pose.x, p.snap->pose.y, g.ok ? "" : "FAILED", g.position.x, g.position.y, g.range, g.points,
        g.height_prior ? " (from its typical height)" : g.ray_fallback ? " (ray through the map)" : "");
  if (g.peeks_past_edge && !g.ok) {
    trace(cfg_.self.id, now_s(), "ground %s: peeks past the edge of what the map ray met, waiting for a clearer view",
          p.object.c_str());
    return;
  }
  if (!g.ok || !cfg_.geofence.contains(g.position)) {
    emit(AgentEventKind::Fallback, "bad_grounding: " + p.object);
    return;
  }
  // A pick job under way for this object takes a LiDAR fix of it from any
  // camera (a teammate's request may have come with a poor position).
  if (job_ && job_->kind == AssistJob::Kind::Pick && !job_->lidar_fix && !g.ray_fallback && p.object == job_->object &&
      job_->stage == AssistJob::Stage::Navigate) {
    job_->door = g.position;
    job_->lidar_fix = true;
    const double n = std::max(1e-6, std::hypot(pose_.x - g.position.x, pose_.y - g.position.y));
    job_->approach = {g.position.x + 1.4 * (pose_.x - g.position.x) / n, g.position.y + 1.4 * (pose_.y - g.position.y) / n};
    job_->normal = {(pose_.x - g.position.x) / n, (pose_.y - g.position.y) / n};
    motion_.go_to(mapper_->grid(), pose_, job_->approach, 0.35);
    trace(cfg_.self.id, now_s(), "pick: %s seen at (%.2f, %.2f)", p.object.c_str(), g.position.x, g.position.y);
  }
  const bool needs_operation = r.value->action_type == 1;
  report_object(p.object, g.position, needs_operation);
  // A target this robot reported from afar or by the map ray, now fixed by
  // the LiDAR from much nearer: the report is corrected (seen: a survivor
  // reported from 12.9 m, 1.01 m off, never reported again).
  const FoundTarget fix{p.object, false, g.position, cfg_.self.id, g.range, g.ray_fallback};
  if (history_.refine_found(fix, cfg_.same_target_distance, kRefineRangeRatio, kRefineMinShiftM)) {
    trace(cfg_.self.id, now_s(), "refined %s to (%.2f, %.2f) from %.1f m", p.object.c_str(), g.position.x, g.position.y,
          g.range);
    announce_discovery(p.object, false, g.position);
  }
}

void Agent::report_object(const std::string& object, hal::Vec2 at, bool needs_operation) {
  if (history_.already_found(object, at, cfg_.same_target_distance)) return;
  const bool self_pick = needs_operation && hal_.arm && !job_ && (cfg_.self.can("pick_up") || cfg_.ablations.no_capability_awareness);
  // Capability mismatch: ask a teammate, keep the place as a semantic cue.
  if (needs_operation && !cfg_.self.can("pick_up") && !cfg_.ablations.no_capability_awareness) request_pick(object, at);
  set_mode(Mode::Execute);
  record_discovery(object, false, at);
  count_step("execute");
  // Able to pick it (or, without capability awareness, taking it on anyway):
  // pick it now; a body without an arm only goes there.
  if (self_pick) {
    start_pick_job(object, at, next_request_id_++, cfg_.self.id);
    return;
  }
  set_mode(job_ ? Mode::Assist : Mode::Explore);
  if (job_) return;
  // Execute: p* = p^a, go to the target (into the place that holds it, where
  // the scene description and the room label will come from).
  approach_target(object, at, Mode::Execute, 1.0);
}

// Goes to `standoff` metres short of `target` on the line from here (nothing
// when that is less than 0.5 m of travel).
void Agent::approach_target(const std::string& label, hal::Vec2 target, Mode mode, double standoff) {
  const hal::Vec2 here{pose_.x, pose_.y};
  const double d = std::hypot(target.x - here.x, target.y - here.y);
  if (d < standoff + 0.5) return;
  const double k = (d - standoff) / d;
  Candidate c;
  c.raw = target;
  c.position = {here.x + k * (target.x - here.x), here.y + k * (target.y - here.y)};
  c.semantic = true;
  c.label = label;
  if (motion_.go_to(mapper_->grid(), pose_, c.position, 0.6)) {
    goal_ = c;
    goal_started_s_ = now_s();
    link_.publish(GoalMsg{true, c.position});
    set_mode(mode);
  }
}

Agent::DoorRecord* Agent::find_door(hal::Vec2 p) {
  for (auto& d : doors_)
    if (dist(d.position, p) < cfg_.same_target_distance) return &d;
  return nullptr;
}

void Agent::on_blocked_door(const Pending& p, const Json& reply) {
  const auto& img = p.snap->images[p.camera];
  auto r = parse_blocked_door(reply, team_ids(cfg_.team), img.width, img.height);
  if (!r.ok()) {
    emit(AgentEventKind::Fallback, "blocked_door: " + r.error);
    return;
  }
  if (!r.value->need_operate) return;
  const double mount = hal_.lidar ? hal_.lidar->mount_height() : 0.0;
  // The door's depth from the points above furniture height first (the
  // nearest cluster in the whole box is often a table in front of the door),
  // from all of them where the upper part of the box has too few.
  hal::LidarScan upper;
  upper.stamp = p.snap->scan.stamp;
  const double lidar_z = p.snap->scan_pose.z + mount;
  for (const auto& q : p.snap->scan.points)
    if (lidar_z + q.z >= kAboveFurnitureZ) upper.points.push_back(q);
  GroundingHints sweep;
  sweep.scan_pose = p.snap->scan_pose;
  auto g = ground_box(r.value->box, p.snap->cameras[p.camera], p.snap->pose, upper, mount, mapper_->grid(),
                      cfg_.grounding, sweep);
  if (!g.ok || g.ray_fallback)
    g = ground_box(r.value->box, p.snap->cameras[p.camera], p.snap->pose, p.snap->scan, mount, mapper_->grid(),
                   cfg_.grounding, sweep);
  // A door is as large as what its box shows: the map ray's hit stands even
  // beside an edge.
  if (!(g.ok || g.peeks_past_edge) || !cfg_.geofence.contains(g.position)) {
    emit(AgentEventKind::Fallback, "bad_grounding: door");
    return;
  }
  int preferred = r.value->operation_robot_id.value_or(-1);
  if (cfg_.ablations.no_capability_awareness) preferred = -1;
  handle_door_sighting(g.position, p.snap->pose);
  if (auto* d = find_door(g.position); d && d->state == DoorState::Seen && d->requester == cfg_.self.id) {
    d->helper = preferred;
  }
}

void Agent::handle_door_sighting(hal::Vec2 door, const hal::Pose& seen_from) {
  if (find_door(door)) return;  // known: requested, assigned or opened already
  DoorRecord d;
  d.position = door;
  const double dx = seen_from.x - door.x, dy = seen_from.y - door.y;
  const double n = std::max(1e-6, std::hypot(dx, dy));
  d.approach = {door.x + 0.75 * dx / n, door.y + 0.75 * dy / n};
  d.requester = cfg_.self.id;
  const bool capable = cfg_.self.can("open_door") || cfg_.ablations.no_capability_awareness;
  if (capable && hal_.arm && !job_ && !immobile()) {
    d.state = DoorState::Assigned;
    d.helper = cfg_.self.id;
    d.request_id = next_request_id_++;
    doors_.push_back(d);
    set_mode(Mode::Execute);
    count_step("execute");
    start_job(d, d.request_id, cfg_.self.id);
    return;
  }
  // Capability mismatch: request assistance with target, place and ability.
  d.state = DoorState::Requested;
  d.request_id = next_request_id_++;
  d.requested_s = now_s();
  d.attempts = 1;
  doors_.push_back(d);
  set_mode(Mode::Request);
  int preferred = -1;
  for (const auto& r : cfg_.team)
    if (r.id != cfg_.self.id && r.can("open_door") && teammate_can_assist(r.id)) {
      preferred = r.id;
      break;
    }
  link_.publish(AssistRequestMsg{d.request_id, "closed door", door, d.approach, "open_door", preferred});
  char buf[128];
  std::snprintf(buf, sizeof(buf), "requested open_door at (%.1f, %.1f)", door.x, door.y);
  history_.add(cfg_.self.id, buf);
  link_.publish(DiscoveryMsg{buf, "", false, door});
  emit(AgentEventKind::AssistRequest, "open_door", door);
  count_step("request");
  set_mode(Mode::Explore);
}

void Agent::on_summary(const Pending& p, const Json& reply) {
  auto r = parse_task_summary(reply);
  if (!r.ok()) return;
  const hal::Vec2 at{p.snap->pose.x, p.snap->pose.y};
  trace(cfg_.self.id, now_s(), "scene at (%.1f, %.1f): %s", at.x, at.y, r.value->statement.c_str());
  std::vector<double> bearings;  // photo k's camera axis
  for (const auto& cam : p.snap->cameras) bearings.push_back(p.snap->pose.yaw + cam.yaw_offset);
  scenes_.push_back({at, r.value->statement, bearings});
  if (scenes_.size() > 200) scenes_.erase(scenes_.begin());
  link_.publish(SceneMsg{at, r.value->statement, mentioned_objects(r.value->statement), std::move(bearings)});
  room_check_scene(p, r.value->statement);
}

// What the room classifier is told about a region: its size, the objects a
// scene statement names (placed where the statement was made) and the objects
// the team has found (grounded) inside the region, at their places.
AreaObservation Agent::observe_area(const RoomSegmentation& seg, int room, const std::string& text,
                                    hal::Vec2 text_at) const {
  const GridMap& g = mapper_->grid();
  AreaObservation a;
  a.id = std::to_string(room);
  for (const auto& r : seg.rooms)
    if (r.id == room) {
      a.width = (r.max_x - r.min_x + 1) * g.resolution();
      a.height = (r.max_y - r.min_y + 1) * g.resolution();
    }
  auto add = [&](const std::string& name, hal::Vec2 at) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "%s,%.1f,%.1f", name.c_str(), at.x, at.y);
    a.objects.emplace_back(buf);
  };
  for (const auto& o : mentioned_objects(text)) add(o, text_at);
  if (room >= 0)
    for (const auto& f : history_.found())
      if (!f.is_room && seg.label_near(g, g.to_cell(f.position.x, f.position.y), kObjectRoomRadiusM) == room)
        add(f.target, f.position);
  return a;
}

void Agent::rooms_tick() {
  const double t = now_s();
  if (t - last_rooms_s_ < cfg_.room_update_period_s || in_flight("rooms") || in_flight("place")) return;
  last_rooms_s_ = t;
  // Rooms no wider than a doorway (a garage with a car in it) are meant to
  // count here: what a room is, and whether a robot has entered it. The
  // wide regions keep the ids the exploration's segmentation gives them.
  RoomSegConfig rc = cfg_.rooms;
  rc.narrow_regions = true;
  RoomSegmentation seg = segment_rooms(mapper_->grid(), rc);
  attach_descriptions(mapper_->grid(), seg, scenes_);
  room_types_.clear();
  RoomClassificationRequest req;
  for (const auto& r : seg.rooms) {
    // A description made at a doorway shows two rooms: the photos that look
    // into another region tell nothing about this one (seen: a garage,
    // described from its door, holding the bed and wardrobe of the bedroom
    // behind, was no garage for 600 s).
    std::vector<int> elsewhere;
    for (size_t k = 0; k < r.description_bearings.size(); ++k) {
      const int ahead = seg.region_ahead(mapper_->grid(), r.description_at, r.description_bearings[k], kPhotoNearM);
      if (ahead >= 0 && ahead != r.id) {
        elsewhere.push_back(static_cast<int>(k));
        trace(cfg_.self.id, t, "room %d: photo %zu of (%.1f, %.1f) looks into region %d (bearing %.0f deg): left out",
              r.id, k, r.description_at.x, r.description_at.y, ahead, r.description_bearings[k] * 180.0 / M_PI);
      }
    }
    const std::string text = elsewhere.empty() ? r.description : without_photos(r.description, elsewhere);
    AreaObservation a = observe_area(seg, r.id, text, r.centroid);
    if (!a.objects.empty()) req.areas.push_back(std::move(a));
  }
  if (req.areas.empty()) return;
  classified_ = req;
  classified_rooms_ = std::move(seg);
  submit(make_request(cfg_.self.id, req), Pending{PromptType::RoomClassification, "rooms"});
}

void Agent::on_room_classification(const Json& reply) {
  auto r = parse_room_classification(reply, classified_);
  if (!r.ok()) {
    emit(AgentEventKind::Fallback, "room_classification: " + r.error);
    return;
  }
  PlaceSelectionRequest ps;
  ps.overall_task = mission_;
  for (const auto& res : r.value->results) {
    const int id = std::atoi(res.id.c_str());
    room_types_[id] = res.area_type;
    trace(cfg_.self.id, now_s(), "room %d: %s (%s)", id, res.area_type.c_str(), res.description.c_str());
    for (auto& room : classified_rooms_.rooms)
      if (room.id == id) room.area_type = res.area_type;
    ps.explored_rooms.emplace_back(id, res.description + " (" + res.area_type + ")");
  }
  if (ps.explored_rooms.empty()) return;
  submit(make_request(cfg_.self.id, ps), Pending{PromptType::PlaceSelection, "place"});
}

void Agent::on_place_selection(const Json& reply) {
  PlaceSelectionRequest offered;
  for (const auto& [id, type] : room_types_) offered.explored_rooms.emplace_back(id, type);
  auto r = parse_place_selection(reply, offered);
  if (!r.ok() || r.value->action != 1) {
    trace(cfg_.self.id, now_s(), "place selection: %s", r.ok() ? "nothing relevant" : r.error.c_str());
    return;
  }
  const int room = r.value->id;
  trace(cfg_.self.id, now_s(), "place selection: room %d", room);
  const RoomRegion* region = nullptr;
  for (const auto& rr : classified_rooms_.rooms)
    if (rr.id == room) region = &rr;
  if (!region) return;
  const std::string type = room_types_[room];
  if (type.empty() || type == "Unknown") return;
  const auto here = mapper_->grid().to_cell(pose_.x, pose_.y);
  // Labelled only from well inside the region (a region can reach past an
  // open doorway); otherwise the robot goes in first.
  if (room_check_ || ruled_out(type, room)) return;
  // Where a check saw too little to tell, the next one looks from elsewhere.
  const std::vector<hal::Vec2> looked = inconclusive_views(type, room);
  const bool looked_here = std::any_of(looked.begin(), looked.end(), [&](const hal::Vec2& at) {
    return dist(at, {pose_.x, pose_.y}) <= kNewViewM;
  });
  if (!looked_here && classified_rooms_.well_inside(mapper_->grid(), here, room, kEnteredMarginM)) {
    if (!history_.already_found(type, {pose_.x, pose_.y}, 4.0)) start_room_check(type);
    return;
  }
  // The relevant room is known but not entered (or only looked at from
  // where it told nothing): go into it (execute).
  if (job_ || history_.already_found(type, region->centroid, 4.0)) return;
  const auto entry = entry_point(*region, here, looked);
  if (!entry) return;  // no other place in it to look from
  Candidate c;
  c.position = c.raw = *entry;
  c.semantic = true;
  c.label = "room " + type;
  c.room_id = room;
  bool moving = motion_.go_to(mapper_->grid(), pose_, c.position, kEntryToleranceM);
  if (!moving && looked.empty()) {
    c.position = c.raw = region->centroid;
    moving = motion_.go_to(mapper_->grid(), pose_, c.position, kEntryToleranceM);
  }
  if (moving) {
    goal_ = c;
    goal_started_s_ = now_s();
    link_.publish(GoalMsg{true, c.position});
    set_mode(Mode::Execute);
    count_step("execute");
  }
}

// The free cell of a region, well inside it, nearest to the robot: where the
// robot goes to enter the room (the centroid can lie in clutter or unknown).
// Deeper in than the labelling margin where the room allows, so that a robot
// that stops within its goal tolerance is still well inside. Farther than
// kNewViewM from the places in `looked_from`; none when there is no such
// cell (with no such places: the centroid).
std::optional<hal::Vec2> Agent::entry_point(const RoomRegion& region, CellIndex here,
                                            const std::vector<hal::Vec2>& looked_from) const {
  const GridMap& g = mapper_->grid();
  // In the room's open middle first (clear of the walls it shares with other
  // rooms: beside the doorway, behind the wall, is inside but sees little).
  struct Tier {
    double margin;
    bool through_walls;
  };
  for (const Tier tier : {Tier{kEnteredMarginM + kEntryExtraMarginM, true}, Tier{kEnteredMarginM, true},
                          Tier{kEnteredMarginM + kEntryExtraMarginM, false}, Tier{kEnteredMarginM, false}})
    if (const auto c = classified_rooms_.nearest_well_inside(g, region, here, tier.margin, tier.through_walls,
                                                             looked_from, kNewViewM))
      return g.to_world(*c);
  if (!looked_from.empty()) return std::nullopt;
  return region.centroid;
}

void Agent::termination_tick() {
  const double t = now_s();
  if (in_flight("terminate")) return;
  const bool news = history_.found().size() != found_at_last_termination_;
  if (!news && t - last_termination_s_ < 15.0) return;
  if (history_.found().empty()) return;
  last_termination_s_ = t;
  found_at_last_termination_ = history_.found().size();
  bool team_idle = no_candidates_;
  for (const auto& [id, m] : team_)
    if (!m.lost && m.mode != "idle") team_idle = false;
  char buf[200];
  std::snprintf(buf, sizeof(buf), "at (%.1f, %.1f); %s", pose_.x, pose_.y,
                team_idle ? "no candidates left; the team has explored everything it can reach"
                          : "unexplored candidates remain");
  TerminationRequest req{cfg_.self.id, mission_, history_.entries(), buf};
  submit(make_request(cfg_.self.id, req), Pending{PromptType::Termination, "terminate"});
}

void Agent::on_termination(const Json& reply) {
  auto r = parse_termination(reply);
  trace(cfg_.self.id, now_s(), "termination: %s", r.ok() ? (r.value->task_over ? "over" : r.value->reason.c_str()) : r.error.c_str());
  if (!r.ok() || !r.value->task_over) return;
  link_.publish(TerminationMsg{r.value->reason});
  history_.add(cfg_.self.id, "mission over: " + r.value->reason);
  emit(AgentEventKind::Termination, r.value->reason, {pose_.x, pose_.y});
  phase_ = Phase::Done;
  set_mode(Mode::Idle);
  halt();
}

}  // namespace dvlc::onboard
