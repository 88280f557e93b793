// Confirming a room label from inside. A region's description is the scene
// made nearest its centre, and what a camera sees through a doorway (a car
// in the garage next door) lands in the room the robot stands in; regions
// are also re-segmented as the map grows, and descriptions move with them.
// So a robot that has entered the room it was sent to looks again: a fresh
// panorama, classified on its own, must give the same type before the room is
// reported. Where it does not, that type is not sought in that region again
// (for kInconclusiveCheckS only when the panorama looked like nothing, or
// like a type the sought one is often taken for).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "onboard/agent/agent.hpp"
#include "onboard/agent/scene_objects.hpp"
#include "onboard/reasoning/reply_validator.hpp"
#include "onboard/reasoning/task_language.hpp"

namespace dvlc::onboard {

namespace {
constexpr double kCheckTimeoutS = 25.0;   // no fresh panorama by then: given up
constexpr double kCheckPoseM = 1.0;       // the panorama must be taken here
constexpr double kRuledOutRadiusM = 2.0;  // a rejected place near a region's centre rules it out
constexpr double kCheckHoldS = 5.0;       // a robot checking a room waits this long for its panorama
constexpr double kInconclusiveCheckS = 90.0;  // an "Unknown" check rules the place out this long
constexpr size_t kMaxInconclusiveViews = 3;   // then the region, for as long
}  // namespace

void Agent::start_room_check(const std::string& type) {
  // The panorama must be taken here: a robot still on its way (into the
  // room it was sent to) stops, and decides nothing new until then.
  if (goal_) {
    motion_.stop();
    goal_.reset();
    link_.publish(GoalMsg{false, {}});
  }
  wait_until_s_ = std::max(wait_until_s_, now_s() + kCheckHoldS);
  room_check_ = RoomCheck{type, {pose_.x, pose_.y}, now_s(), false, {}};
  last_summary_s_ = -1e9;  // a panorama at the next perception round
  trace(cfg_.self.id, now_s(), "room check: is this the %s?", type.c_str());
}

void Agent::room_check_scene(const Pending& p, const std::string& statement) {
  if (!room_check_ || room_check_->asked) return;
  if (now_s() - room_check_->since_s > kCheckTimeoutS) {
    room_check_.reset();
    return;
  }
  if (std::hypot(p.snap->pose.x - room_check_->at.x, p.snap->pose.y - room_check_->at.y) > kCheckPoseM) {
    trace(cfg_.self.id, now_s(), "room check: panorama taken at (%.1f, %.1f), not where the check is (%.1f, %.1f)",
          p.snap->pose.x, p.snap->pose.y, room_check_->at.x, room_check_->at.y);
    return;
  }
  const auto here = mapper_->grid().to_cell(room_check_->at.x, room_check_->at.y);
  AreaObservation a = observe_area(classified_rooms_, classified_rooms_.label_at(mapper_->grid(), here),
                                   own_view(statement), room_check_->at);
  a.id = std::to_string(0);  // not = "0": GCC 12 warns falsely there (-Wrestrict, PR 105329)
  room_check_->req.areas = {a};
  room_check_->asked = true;
  std::string names;
  for (const auto& o : a.objects) names += (names.empty() ? "" : "; ") + o;
  trace(cfg_.self.id, now_s(), "room check: asked about region %d, %.1f x %.1f m (%zu objects: %s)",
        classified_rooms_.label_at(mapper_->grid(), here), a.width, a.height, a.objects.size(), names.c_str());
  submit(make_request(cfg_.self.id, room_check_->req), Pending{PromptType::RoomClassification, "room_check"});
}

void Agent::on_room_check(const Json& reply) {
  if (!room_check_) return;
  const RoomCheck check = *room_check_;
  room_check_.reset();
  auto r = parse_room_classification(reply, check.req);
  if (!r.ok()) {
    trace(cfg_.self.id, now_s(), "room check: %s", r.error.c_str());
    emit(AgentEventKind::Fallback, "room_check: " + r.error);
    return;
  }
  const std::string seen = r.value->results.empty() ? "Unknown" : r.value->results.front().area_type;
  if (seen != check.type) {
    trace(cfg_.self.id, now_s(), "room check: not the %s (looks like %s)", check.type.c_str(), seen.c_str());
    // "Unknown" is no answer (too little seen from here), and neither is a
    // type the sought one is often taken for (a kitchen's table and chairs,
    // its fridge out of view, look like a dining room): this place is ruled
    // out for a while, and the room is checked again from elsewhere.
    const bool inconclusive = seen == "Unknown" || room_types_confusable(seen, check.type);
    not_rooms_.push_back({check.type, check.at,
                          inconclusive ? now_s() + kInconclusiveCheckS : std::numeric_limits<double>::infinity()});
    return;
  }
  const Mode back = mode_;
  set_mode(Mode::Execute);
  record_discovery(check.type, true, check.at);
  set_mode(back == Mode::Execute ? Mode::Explore : back);
}

namespace {
bool in_region(const RoomSegmentation& seg, const GridMap& g, int room, hal::Vec2 at) {
  if (seg.label_at(g, g.to_cell(at.x, at.y)) == room) return true;
  for (const auto& r : seg.rooms)
    if (r.id == room && std::hypot(r.centroid.x - at.x, r.centroid.y - at.y) < kRuledOutRadiusM) return true;
  return false;
}
}  // namespace

// A conclusive "not it" rules the region out. Inconclusive checks only rule
// out the places they were made from (a kitchen checked in line with its
// door, the fridge in the photo through the door, the door-less photos
// showing a table and a chair: "Unknown" from there, every 90 s, for 900 s),
// and the region once it was looked at from kMaxInconclusiveViews places.
bool Agent::ruled_out(const std::string& type, int room) const {
  for (const auto& [t, at, until] : not_rooms_)
    if (t == type && std::isinf(until) && in_region(classified_rooms_, mapper_->grid(), room, at)) return true;
  return inconclusive_views(type, room).size() >= kMaxInconclusiveViews;
}

std::vector<hal::Vec2> Agent::inconclusive_views(const std::string& type, int room) const {
  std::vector<hal::Vec2> out;
  for (const auto& [t, at, until] : not_rooms_)
    if (t == type && !std::isinf(until) && now_s() <= until && in_region(classified_rooms_, mapper_->grid(), room, at))
      out.push_back(at);
  return out;
}

}  // namespace dvlc::onboard
