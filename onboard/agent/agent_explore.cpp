// The explore mode (paper, Algorithm 1 line 11; "VLM Motion Decision"): the
// candidate set K ∪ Y on the mini-map, one id chosen by the reasoner (dvlc)
// or by expected coverage (the geometric greedy baseline), the conflict check
// against teammates' latest goals, then the motion layer.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "onboard/agent/agent.hpp"
#include "onboard/agent/assist_job.hpp"
#include "onboard/exploration/unseen_rooms.hpp"
#include "onboard/mapping/minimap_legend.hpp"
#include "onboard/perception/grounding.hpp"
#include "onboard/reasoning/task_language.hpp"
#include "onboard/mapping/minimap_renderer.hpp"
#include "onboard/agent/agent_events.hpp"
#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/reply_validator.hpp"

namespace dvlc::onboard {

namespace {
constexpr double kBlacklistS = 90.0;
constexpr double kRepeatedBlacklistS = 600.0;
// The next target is asked for this far from the current one. Tried
// (2026-12-14): as far as the robot goes in the measured reply time plus
// 0.5 s (2-6 m): generated hospitals 1-20 72.3 s against 74.5 s, but homes
// 142.3 s against 114.9 s and ruins 136.6 s against 124.0 s (decided on a
// map the last metres still change). Nor did it help to head for the
// geometric choice on arrival while the answer is awaited, or to take the
// geometric choice when the answer's candidate was seen meanwhile instead
// of asking again (hospitals 132.2 s).
constexpr double kLookaheadM = 2.0;
constexpr double kCoverageRadius = 4.0;
constexpr double kRoomCheckMarginM = 0.8;  // a room is checked from this far inside it
constexpr double kOpenedDoorCueDepthM = 2.0;  // the cue beyond an opened door
constexpr double kOpenedDoorCueMinDepthM = 0.5;  // at least this far through it
constexpr double kUnseenRoomMarginM = 1.2;  // an unseen room's viewpoint lies this far inside it
constexpr double kUnseenRoomWaitS = 15.0;    // offered after this long with fewer cues than robots
double dist(hal::Vec2 a, hal::Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }
}  // namespace

bool Agent::conflicts(hal::Vec2 p) const {
  for (const auto& [id, m] : team_)
    if (!m.lost && m.goal && dist(*m.goal, p) < cfg_.conflict_distance) return true;
  return false;
}

std::vector<Candidate> Agent::current_candidates() {
  const GridMap& map = mapper_->grid();
  rooms_ = segment_rooms(map, cfg_.rooms);
  attach_descriptions(map, rooms_, scenes_);
  auto local = extract_geometric_candidates(map, rooms_, cfg_.candidates);
  for (auto& c : local) c.source_robot = cfg_.self.id;
  std::vector<Candidate> received;
  for (const auto& [id, m] : team_)
    if (!m.lost) received.insert(received.end(), m.candidates.begin(), m.candidates.end());
  auto all = fuse_candidates(std::move(local), received, cfg_.candidates.tau_dist);
  // Semantic cues: the far side of every door that has been opened. The
  // LiDAR maps that space through the doorway at once, but nobody has looked
  // at it: the cue stays until a description was made inside (by anyone).
  std::vector<bool> unseen(all.size(), false);  // by index into `all`
  for (const auto& d : doors_) {
    if (d.state != DoorState::Opened) continue;
    // Straight through the doorway (the wall's normal, away from the side it
    // was approached from: the approach point may be off to one side), far
    // enough in that the room is checked from there (kRoomCheckMarginM).
    // A shallow room (a closet) gets its cue short of its far wall, and
    // a room with something big just inside (a car 1 m behind a garage
    // door) short of that: a cue on the obstacle is never offered.
    const hal::Vec2 nrm = door_normal(map, d.position, d.approach);
    double depth = kOpenedDoorCueDepthM;
    if (const auto hit = cast_map_ray(map, d.position, std::atan2(-nrm.y, -nrm.x), kOpenedDoorCueDepthM + 0.6))
      depth = std::clamp(dist(*hit, d.position) - 0.5, kOpenedDoorCueMinDepthM, kOpenedDoorCueDepthM);
    Candidate c;
    c.raw = d.position;
    c.position = {d.position.x - depth * nrm.x, d.position.y - depth * nrm.y};
    c.semantic = true;
    c.label = "opened door";
    const int region = rooms_.label_at(map, map.to_cell(c.position.x, c.position.y));
    bool seen = false;
    // A description from the doorway (the region reaches past it) does not
    // count: it sees the room's near corner only. Nor one from this side of
    // the door: with the door open the region can take in the space in
    // front of it (gen home_16: the garage never entered, a scene 0.6 m
    // before its door counted as made inside it).
    const double beyond = std::min(kRoomCheckMarginM, depth) - 0.25;
    for (const auto& sc : scenes_) {
      const double through = -((sc.position.x - d.position.x) * nrm.x + (sc.position.y - d.position.y) * nrm.y);
      if (through < beyond) continue;
      seen = seen || (region >= 0 ? rooms_.well_inside(map, map.to_cell(sc.position.x, sc.position.y), region,
                                                       kRoomCheckMarginM)
                                  : dist(sc.position, c.position) < kCoverageRadius);
    }
    unseen.push_back(!seen);
    all.push_back(c);
  }
  const double t = now_s();
  blacklist_.erase(std::remove_if(blacklist_.begin(), blacklist_.end(), [&](const auto& b) { return b.second < t; }),
                   blacklist_.end());
  auto usable = [&](const Candidate& c, bool unseen_cue) {
    if (!cfg_.geofence.contains(c.position)) return false;
    if (map.at_world(c.position.x, c.position.y) == Cell::Occupied) return false;
    for (const auto& b : blacklist_)
      if (dist(b.first, c.position) < 1.0) return false;
    if (unseen_cue) return true;
    // Stale cues (all around already explored) are not worth a trip.
    return expected_coverage(map, c.position, kCoverageRadius) >= 1.0;
  };
  std::vector<Candidate> kept;
  for (size_t i = 0; i < all.size(); ++i)
    if (usable(all[i], unseen[i])) kept.push_back(all[i]);
  // A cue of this robot's own that joins in where none is kept within tau_m.
  auto join_apart = [&](Candidate c, bool unseen_cue) {
    if (!usable(c, unseen_cue)) return;
    for (const auto& k : kept)
      if (dist(k.position, c.position) < cfg_.candidates.tau_m) return;
    c.source_robot = cfg_.self.id;
    kept.push_back(std::move(c));
  };
  // Room boundaries miss open ends (a corridor running into the unknown):
  // with fewer cues than robots, the frontiers of the map join in.
  if (kept.size() < cfg_.team.size())
    for (auto& f : frontier_candidates(map, cfg_.candidates)) join_apart(std::move(f), false);
  // Rooms mapped from outside (the LiDAR reaches in through a doorway) that
  // nobody has looked at from inside: with too few other cues, a viewpoint
  // in each. Gen home_4: a dining room mapped from its doorway, the garage
  // door in its far wall too far to be seen for what it was, and the team
  // idle for 1000 s with nothing left to explore. Only after a while: what
  // was just seen is still being made sense of (a robot in a garage not yet
  // labelled was drawn out of it to look at the next room).
  if (kept.size() >= cfg_.team.size()) few_cues_since_s_ = -1;
  else if (few_cues_since_s_ < 0) few_cues_since_s_ = t;
  if (few_cues_since_s_ >= 0 && t - few_cues_since_s_ >= kUnseenRoomWaitS) {
    std::vector<hal::Vec2> looked_from;
    for (const auto& sc : scenes_) looked_from.push_back(sc.position);
    for (const auto& u : unseen_rooms(map, rooms_, looked_from, kRoomCheckMarginM, kUnseenRoomMarginM)) {
      Candidate c;
      c.raw = c.position = u.viewpoint;
      c.semantic = true;
      c.label = "unseen room";
      c.room_id = u.room_id;
      join_apart(std::move(c), true);
    }
  }
  std::sort(kept.begin(), kept.end(), [](const Candidate& a, const Candidate& b) {
    return a.position.x != b.position.x ? a.position.x < b.position.x : a.position.y < b.position.y;
  });
  if (kept.size() > static_cast<size_t>(minimap::kMaxCandidateId) + 1) kept.resize(minimap::kMaxCandidateId + 1);
  for (size_t i = 0; i < kept.size(); ++i) kept[i].id = static_cast<int>(i);
  return kept;
}

hal::Image Agent::render_minimap() const {
  MinimapInput in;
  in.map = &mapper_->grid();
  in.rooms = &rooms_;
  for (const auto& c : offered_) in.candidates.push_back({c.id, c.position});
  in.self = {pose_.x, pose_.y};
  if (goal_) in.self_target = goal_->position;
  for (const auto& [id, m] : team_)
    if (!m.lost && m.heard_s >= 0) in.teammates.push_back({id, {m.pose.x, m.pose.y}, m.goal});
  return MinimapRenderer{}.render(in);
}

void Agent::explore_tick() {
  const double t = now_s();
  if (job_) return;
  if (goal_) {
    const auto st = motion_.status();
    if (st == MotionStatus::Moving && t - goal_started_s_ < cfg_.goal_timeout_s) {
      ask_ahead();
      return;
    }
    // A cue once reached (or given up) is not offered again for a while:
    // what it promised is seen from there, or cannot be seen at all.
    // One that was reached (or given up) before and is still offered shows
    // nothing from where the robot gets to (behind a wall it was snapped
    // across, inside furniture): not again for much longer.
    int& tries = goal_tries_[std::make_pair(std::lround(goal_->position.x), std::lround(goal_->position.y))];
    ++tries;
    blacklist_.emplace_back(goal_->position, t + (tries >= 2 ? kRepeatedBlacklistS : kBlacklistS));
    if (st == MotionStatus::Arrived && goal_->semantic) {
      // At a target: describe this place now, and label the rooms once the
      // description is in (the room that holds the target gets its label).
      last_summary_s_ = -1e9;
      last_rooms_s_ = t - cfg_.room_update_period_s + 4.0;
    }
    if (st == MotionStatus::Failed || st == MotionStatus::Moving) {
      motion_.stop();
    } else if (goal_->semantic && goal_->label.rfind("room ", 0) == 0 && goal_->room_id >= 0) {
      // Arrived in the task-relevant room: entered, and labelled as chosen.
      const auto here = mapper_->grid().to_cell(pose_.x, pose_.y);
      // Only from well inside it (0.8 m, as for labelling in
      // agent_perception.cpp): a region can reach past an open doorway, and a
      // check from the doorway reported the room at a corridor point.
      // The region the robot is in now: ids change when the map is segmented
      // again, and the check itself asks what this room is.
      const int in_room = classified_rooms_.label_at(mapper_->grid(), here);
      // The full margin: with the entry goal's tolerance taken off (0.4 m),
      // a robot that arrived at once at an entry point 0.2 m away checked
      // a corridor's end, holding a car seen through the garage door, as the
      // garage (FaultMissions.RestartedRobotCatchesUpWithTheTeam).
      // And only where that region is not classified as something else
      // meanwhile: re-segmented, the corridor's end the robot was sent to
      // had become part of the corridor, and a panorama from there, with a
      // car seen through the garage door, reported the garage in the
      // corridor once the robot waited for it.
      const std::string wanted = goal_->label.substr(5);
      std::string here_type = "Unknown";
      for (const auto& r : classified_rooms_.rooms)
        if (r.id == in_room) here_type = r.area_type;
      if (!room_check_ && (here_type == "Unknown" || room_types_confusable(here_type, wanted)) &&
          classified_rooms_.well_inside(mapper_->grid(), here, in_room, kRoomCheckMarginM))
        start_room_check(wanted);
    }
    goal_.reset();
    link_.publish(GoalMsg{false, {}});
    if (mode_ == Mode::Execute) set_mode(Mode::Explore);
  }
  if (lookahead_reply_ && !in_flight("explore")) {
    // Decided on the way here: taken now, unless what it chose has been
    // seen meanwhile (then decided again, on the map as it is).
    const Json reply = std::move(*lookahead_reply_);
    lookahead_reply_.reset();
    lookahead_asked_ = false;
    on_exploration(reply);
    if (goal_ || job_) return;
  }
  lookahead_asked_ = lookahead_asked_ && in_flight("explore");
  if (in_flight("explore") || t < wait_until_s_) return;

  cycle_meter_.begin();  // report.json decision_cycle_ms: thread CPU time of the cycle's compute
  std::vector<Candidate> cands;
  {
    DecisionCycleMeter::Scope timed(cycle_meter_, DecisionCycleMeter::Part::Candidates);
    cands = current_candidates();
  }
  if (t - last_candidates_sent_s_ > 3.0) {
    last_candidates_sent_s_ = t;
    CandidatesMsg m;
    for (const auto& c : cands)
      if (c.source_robot == cfg_.self.id) m.candidates.push_back({c.position, c.semantic, c.label});
    link_.publish(m);
  }
  no_candidates_ = cands.empty();
  if (cands.empty()) {
    cycle_meter_.discard();  // nothing offered: not a decision
    offered_.clear();
    wait_until_s_ = t + 2.0;  // wait for the next map update
    return;
  }
  choose_target(std::move(cands));  // the cycle closes with the A* of go_explore
}

// The next exploration target is asked for kLookaheadM before the current
// one is reached, so that the model's latency overlaps the last stretch of
// travel instead of leaving the robot standing at its goal. Candidates within
// kLookaheadM of the current goal are left out (that area is about to be
// seen). The geometric baseline decides at once and needs none of this.
void Agent::ask_ahead() {
  if (cfg_.policy == Policy::Greedy || lookahead_asked_ || !goal_ || job_ || in_flight("explore")) return;
  if (goal_->semantic) return;  // a target or a room: what comes next depends on it
  if (dist(goal_->position, {pose_.x, pose_.y}) > kLookaheadM) return;
  std::vector<Candidate> cands;
  for (auto& c : current_candidates())
    if (dist(c.position, goal_->position) > kLookaheadM) cands.push_back(c);
  if (cands.empty()) return;
  for (size_t i = 0; i < cands.size(); ++i) cands[i].id = static_cast<int>(i);
  lookahead_asked_ = true;
  lookahead_reply_.reset();
  cycle_meter_.begin();
  choose_target(std::move(cands));
}

const Candidate* Agent::geometric_best() const {
  // Geometric greedy: the candidate with the highest expected coverage.
  const Candidate* best = nullptr;
  double best_cov = -1;
  for (int pass = 0; pass < 2 && !best; ++pass)
    for (const auto& c : offered_) {
      if (pass == 0 && conflicts(c.position)) continue;
      const double cov = expected_coverage(mapper_->grid(), c.position, kCoverageRadius);
      if (cov > best_cov) {
        best_cov = cov;
        best = &c;
      }
    }
  return best;
}

void Agent::explore_geometric() {
  if (const Candidate* best = geometric_best()) go_explore(*best);
  else wait_until_s_ = now_s() + 1.0;
}

void Agent::choose_target(std::vector<Candidate> cands) {
  offered_ = std::move(cands);
  if (cfg_.policy == Policy::Greedy) return explore_geometric();
  ExplorationRequest req;
  for (const auto& c : offered_) {
    req.candidate_ids.push_back(c.id);
    if (conflicts(c.position)) req.teammate_ids.push_back(c.id);
    req.candidate_rooms.emplace_back(c.id, rooms_.label_at(mapper_->grid(), mapper_->grid().to_cell(c.raw.x, c.raw.y)));
  }
  req.overall_task = mission_;
  if (!task_assign_.empty()) req.pending_subtasks.push_back(task_assign_);
  for (const auto& r : rooms_.rooms)
    if (!r.description.empty()) req.room_descriptions.emplace_back(r.id, r.description);
  {
    DecisionCycleMeter::Scope timed(cycle_meter_, DecisionCycleMeter::Part::Minimap);
    req.minimap = render_minimap();
  }
  if (minimap_sink_) minimap_sink_(req.minimap, steps_ + 1);
  if (trace_enabled(cfg_.self.id))  // the built-in rules' view of this choice (developer trace)
    for (const auto& sc : score_candidates(req)) {
      const auto it = std::find_if(offered_.begin(), offered_.end(), [&](const Candidate& o) { return o.id == sc.id; });
      if (it == offered_.end()) continue;
      const Candidate& c = *it;
      trace(cfg_.self.id, now_s(), "  cand %d (%.1f, %.1f)%s%s geo %.0f unk %.2f crowd %.0f sem %.0f cost %.0f", sc.id,
            c.position.x, c.position.y, sc.teammate ? " teammate's" : "", c.semantic ? " semantic" : "", sc.geodesic,
            sc.unknown_fraction, sc.crowding, sc.semantic, sc.cost);
    }
  trace(cfg_.self.id, now_s(), "explore ask %s", goal_ ? "ahead" : "now");
  submit(make_request(cfg_.self.id, std::move(req)), Pending{PromptType::ExplorationSelection, "explore"});
  // The model takes its time: meanwhile the body heads for the geometric
  // choice instead of standing still (no goal is claimed and no step is
  // counted; the reply's choice replaces it).
  if (!goal_ && !job_)
    if (const Candidate* g = geometric_best()) motion_.go_to(mapper_->grid(), pose_, g->position, 0.5);
}

void Agent::on_exploration(const Json& reply) {
  trace(cfg_.self.id, now_s(), "explore reply%s", job_                         ? " (in a job: dropped)"
                                                  : goal_ && lookahead_asked_ ? " (kept for arrival)"
                                                  : goal_                     ? " (has a goal: dropped)"
                                                                              : "");
  if (job_) return;
  if (goal_) {
    if (lookahead_asked_) lookahead_reply_ = reply;  // taken on arrival
    return;
  }
  lookahead_asked_ = false;
  ExplorationRequest offered;
  for (const auto& c : offered_) offered.candidate_ids.push_back(c.id);
  auto r = parse_exploration(reply, offered);
  if (!r.ok()) {
    // No usable choice from the model: the geometric one, so the robot keeps exploring.
    emit(AgentEventKind::Fallback, "exploration: " + r.error);
    return explore_geometric();
  }
  const Candidate* chosen = nullptr;
  for (const auto& c : offered_)
    if (c.id == r.value->explore_area_id) chosen = &c;
  if (!chosen) return;
  if (!chosen->semantic && expected_coverage(mapper_->grid(), chosen->position, kCoverageRadius) < 1.0) {
    trace(cfg_.self.id, now_s(), "explore reply: %d seen meanwhile, asked again", chosen->id);
    return;
  }
  if (conflicts(chosen->position)) {
    // A teammate is headed there: take the nearest sufficiently separated
    // alternative, or wait for the next map update.
    const Candidate* alt = nullptr;
    double best = 1e18;
    for (const auto& c : offered_) {
      if (conflicts(c.position)) continue;
      const double d = dist(c.position, {pose_.x, pose_.y});
      if (d < best) {
        best = d;
        alt = &c;
      }
    }
    if (!alt && offered_.size() >= team_.size() + 1) {
      wait_until_s_ = now_s() + 2.0;
      return;
    }
    if (alt) chosen = alt;
  }
  go_explore(*chosen);
}

void Agent::go_explore(const Candidate& c) {
  bool routed = false;
  {
    DecisionCycleMeter::Scope timed(cycle_meter_, DecisionCycleMeter::Part::Astar);
    routed = motion_.go_to(mapper_->grid(), pose_, c.position, 0.5);
  }
  cycle_meter_.close();
  if (!routed) {
    blacklist_.emplace_back(c.position, now_s() + kBlacklistS);
    wait_until_s_ = now_s() + 0.5;
    return;
  }
  goal_ = c;
  goal_started_s_ = now_s();
  // An exploration step: the map it was chosen on goes to the team with the
  // goal (event-driven, as the paper's C_{i,t}; the periodic delta fills in).
  publish_map_delta();
  link_.publish(GoalMsg{true, c.position});
  set_mode(Mode::Explore);
  char buf[96];
  std::snprintf(buf, sizeof(buf), "explore %s(%.1f, %.1f)", c.semantic ? (c.label + " ").c_str() : "", c.position.x,
                c.position.y);
  count_step(buf);
}

}  // namespace dvlc::onboard
