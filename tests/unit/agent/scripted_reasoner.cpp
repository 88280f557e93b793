#include "tests/unit/agent/scripted_reasoner.hpp"

#include <algorithm>
#include <cmath>

#include "onboard/mapping/minimap_renderer.hpp"
#include "onboard/perception/image_analysis.hpp"

namespace dvlc::test {

using namespace dvlc::onboard;

namespace {

constexpr int kMinTargetPixels = 40;           // a clear view of a target
constexpr double kMinDoorHeightFraction = 0.25; // a door close enough to matter

std::string history_text(const Json& history) {
  std::string s;
  if (!history.is_array()) return s;
  for (const auto& e : history) s += e.value("statement", "") + "\n";
  return s;
}

Json field(const Json& j, const char* key) { return j.is_object() && j.contains(key) ? j.at(key) : Json(); }

bool found_in(const std::string& history, const std::string& cls) {
  return history.find("found " + cls + " ") != std::string::npos;
}

const ColourBlob* blob_of(const std::vector<ColourBlob>& blobs, const std::string& cls, int min_pixels) {
  for (const auto& b : blobs)
    if (b.cls && b.cls->name == cls && b.pixels >= min_pixels) return &b;
  return nullptr;
}

}  // namespace

bool Script::all_targets_in(const Json& history) const {
  const std::string h = history_text(history);
  return std::all_of(targets.begin(), targets.end(), [&](const std::string& t) { return found_in(h, t); });
}

Json Script::answer(int robot, const ReasonerRequest& r, double now_s, ScriptLogEntry& e) {
  (void)now_s;
  switch (r.type) {
    case PromptType::LeaderDecomposition:
      return to_json(LeaderReply{"robot 0 and robot 1: search for the clock and the toolbox, robot 2: open closed doors"});
    case PromptType::FollowerReview:
      return to_json(FollowerReply{true, ""});
    case PromptType::ExplorationSelection: {
      std::vector<int> offered = r.user.value("candidate_ids", std::vector<int>{});
      const std::vector<int> busy = r.user.value("teammate_ids", std::vector<int>{});
      std::set<int> free(offered.begin(), offered.end());
      for (int b : busy) free.erase(b);
      if (free.empty()) free.insert(offered.begin(), offered.end());
      // Where each offered id is, read back from its square on the mini-map.
      const auto reading = r.images.empty() ? MinimapReading{} : read_minimap(r.images.front());
      int pick = free.empty() ? -1 : *free.begin();
      double best = 1e18;
      const hal::Vec2 goal = interest.count(robot) ? interest.at(robot) : hal::Vec2{};
      for (const auto& m : reading.candidates) {
        if (!free.count(m.id)) continue;
        const hal::Vec2 p = MinimapRenderer::pixel_to_world(grid, m.u, m.v);
        const double d = std::hypot(p.x - goal.x, p.y - goal.y);
        if (d < best) {
          best = d;
          pick = m.id;
          e.explore_pick = p;
        }
      }
      return to_json(ExplorationReply{pick});
    }
    case PromptType::Verification: {
      const std::string h = history_text(field(r.user, "key_action_history"));
      if (!detectors.count(robot)) return to_json(VerificationReply{false, {}, ""});
      for (const auto& t : targets) {
        if (found_in(h, t)) continue;
        VerificationReply v;
        for (size_t i = 0; i < r.images.size(); ++i)
          if (!r.images[i].empty() && blob_of(find_colour_blobs(r.images[i]), t, kMinTargetPixels))
            v.in_which_photo.push_back(static_cast<int>(i));
        if (!v.in_which_photo.empty()) {
          v.found = true;
          v.object = t;
          return to_json(v);
        }
      }
      return to_json(VerificationReply{false, {}, ""});
    }
    case PromptType::Grounding: {
      const Json needs = field(r.user, "object_need");
      const std::string need = needs.is_array() && !needs.empty() ? needs[0].get<std::string>() : "";
      GroundingReply g{0, {0, 0, 1, 1}};  // nothing there: a box with no depth
      if (r.images.empty()) return to_json(g);
      const hal::Image& img = r.images.front();
      if (need.find("handle") != std::string::npos) {
        g.action_type = 1;
        if (auto d = find_closed_door(img)) g.box = d->handle ? *d->handle : d->panel;
        return to_json(g);
      }
      const auto blobs = find_colour_blobs(img);  // kept: blob_of points into it
      if (const auto* b = blob_of(blobs, need, 1)) g.box = b->box;
      return to_json(g);
    }
    case PromptType::BlockedDoor: {
      BlockedDoorReply b{false, std::nullopt, {0, 0, 0, 0}, ""};
      if (r.images.empty()) return to_json(b);
      const hal::Image& img = r.images.front();
      const auto d = find_closed_door(img);
      if (!d || d->panel.height() < kMinDoorHeightFraction * img.height) return to_json(b);
      b.need_operate = true;
      b.operation_robot_id = door_operator;
      b.box = d->panel;
      b.message = "closed door";
      return to_json(b);
    }
    case PromptType::TaskSummary:
      return to_json(TaskSummaryReply{false, "an empty room"});
    case PromptType::RoomClassification: {
      RoomClassificationReply c;
      for (const auto& a : field(r.user, "areas")) c.results.push_back({a.value("id", ""), "an empty room", "Unknown"});
      return to_json(c);
    }
    case PromptType::PlaceSelection:
      return to_json(PlaceSelectionReply{-1, -1});
    case PromptType::Termination: {
      const bool complete = all_targets_in(field(r.user, "key_action_history"));
      if (complete && hold_termination_once > 0) {
        --hold_termination_once;
        return to_json(TerminationReply{false, "checking once more"});
      }
      return to_json(TerminationReply{complete, complete ? "every target reported" : "targets missing"});
    }
  }
  return Json::object();
}

Ticket ScriptedReasoner::submit(ReasonerRequest request) {
  const Ticket t = next_++;
  ++stats_.calls;
  const double now = hal::to_seconds(clock_.now());
  ScriptLogEntry e;
  e.robot = robot_;
  e.type = request.type;
  e.asked_s = now;
  e.request_user = request.user;
  e.manipulator_variant = request.manipulator_variant;
  e.reply = script_.answer(robot_, request, now, e);
  script_.log.push_back(e);
  ReasonerReply reply;
  reply.ticket = t;
  reply.type = request.type;
  reply.ok = true;
  reply.reply = script_.log.back().reply;
  reply.latency = hal::from_seconds(kLatencyS);
  pending_[t] = Pending{clock_.now() + reply.latency, script_.log.size() - 1, reply};
  return t;
}

std::optional<ReasonerReply> ScriptedReasoner::poll(Ticket ticket) {
  auto it = pending_.find(ticket);
  if (it == pending_.end() || clock_.now() < it->second.ready) return std::nullopt;
  Pending p = std::move(it->second);
  pending_.erase(it);
  auto& e = script_.log[p.log_index];
  e.delivered_s = hal::to_seconds(clock_.now());
  if (e.type == PromptType::ExplorationSelection) last_pick_ = e.explore_pick;
  stats_.latency_total_s += kLatencyS;
  return p.reply;
}

}  // namespace dvlc::test
