// Built-in exploration-target selection: the mini-map read back from its
// pixels, scored by the rules documented in builtin_reasoner.hpp.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "onboard/mapping/minimap_legend.hpp"
#include "onboard/perception/image_analysis.hpp"
#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/room_rules.hpp"
#include "onboard/reasoning/task_language.hpp"

namespace dvlc::onboard {

namespace {

constexpr double kInvisibleCost = 1e6;
constexpr double kTeammatePenalty = 5000, kTeammatePenaltyFew = 400;
constexpr double kSemanticBonus = 150;
constexpr double kCrowdRadius = 80, kTeammateCrowd = 120, kTargetCrowd = 80;
constexpr int kRingInner = minimap::kCandidateHalfSize + 3, kRingOuter = kUnknownRingPx;

double unknown_fraction(const hal::Image& img, int u, int v) {
  int total = 0, white = 0;
  for (int dv = -kRingOuter; dv <= kRingOuter; ++dv)
    for (int du = -kRingOuter; du <= kRingOuter; ++du) {
      if (std::max(std::abs(du), std::abs(dv)) < kRingInner) continue;
      const int uu = u + du, vv = v + dv;
      if (uu < 0 || vv < 0 || uu >= img.width || vv >= img.height) continue;
      ++total;
      const uint8_t* p = img.at(uu, vv);
      white += hal::Rgb{p[0], p[1], p[2]} == minimap::kUnknown;
    }
  return total ? static_cast<double>(white) / total : 0.0;
}

double crowd(int u, int v, const std::vector<MinimapReading::Mark>& marks, double weight) {
  double c = 0;
  for (const auto& m : marks) {
    const double d = std::hypot(m.u - u, m.v - v);
    if (d < kCrowdRadius) c += weight * (kCrowdRadius - d) / kCrowdRadius;
  }
  return c;
}

// One sentence: +1 related to the task, -1 said to lack the targets, 0 neither.
int sentence_relevance(const std::string& sentence, const TaskSpec& spec) {
  const auto tokens = tokenize(sentence);
  auto has = [&](std::string_view w) { return std::find(tokens.begin(), tokens.end(), w) != tokens.end(); };
  const bool negation = has("no") || has("without") || has("lacks") || has("lacking") || has("none") ||
                        (has("nothing") && !has("notable"));
  const auto mentions = find_mentions(sentence);
  std::set<std::string> classes, types;
  std::vector<std::string> class_list;
  for (const auto& m : mentions) {
    if (m.kind == TargetKind::Object) {
      classes.insert(m.object_class);
      class_list.push_back(m.object_class);
      if (const auto h = room_hint(m.object_class); !h.empty()) types.insert(h);
    }
    if (m.kind == TargetKind::Room) types.insert(m.room_type);
  }
  if (const auto t = classify_objects(class_list); t != "Unknown") types.insert(t);
  bool related = false;
  for (const auto& t : spec.targets) {
    if (!t.object_class.empty() && classes.count(t.object_class)) related = true;
    if (any_room_type_satisfies(t.room_type, types)) related = true;
    if (t.kind == TargetKind::Object)
      if (const auto h = room_hint(t.object_class); !h.empty() && types.count(h)) related = true;
  }
  if (negation && (related || has("target") || has("targets") || has("relevant"))) return -1;
  return related ? 1 : 0;
}

// A room's description: +1 related to the task, -1 said to lack the targets,
// 0 neither. Only what the description says is seen counts (the task's
// progress and teammates' reports name objects that are elsewhere), and each
// sentence is read on its own ("Photo 1: a sofa. Photo 2: no laptop." is
// not a room with a sofa-less laptop); one related sentence wins.
int room_relevance(const std::string& desc, const TaskSpec& spec) {
  if (desc.empty() || spec.empty()) return 0;
  int out = 0;
  for (const auto& sentence : observed_sentences(desc)) {
    const int r = sentence_relevance(sentence, spec);
    if (r > 0) return 1;
    out = std::min(out, r);
  }
  return out;
}

}  // namespace

std::vector<CandidateScore> score_candidates(const ExplorationRequest& r) {
  std::vector<int> ids;
  for (int id : r.candidate_ids)
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  const std::set<int> team(r.teammate_ids.begin(), r.teammate_ids.end());

  MinimapReading reading;
  std::vector<float> dist;
  const hal::Image& img = r.minimap;
  if (!img.empty()) {
    reading = read_minimap(img);
    if (reading.self) dist = pixel_distances(img, reading.self->u, reading.self->v);
  }
  const size_t robots = std::max(reading.teammates.size(), r.teammate_ids.size()) + 1;
  const double team_penalty = ids.size() < robots ? kTeammatePenaltyFew : kTeammatePenalty;

  TaskSpec spec = parse_instruction(r.overall_task);
  for (const auto& s : r.pending_subtasks)
    for (auto& t : parse_instruction(s).targets) spec.targets.push_back(std::move(t));
  std::map<int, std::string> room_desc(r.room_descriptions.begin(), r.room_descriptions.end());
  std::map<int, int> cand_room(r.candidate_rooms.begin(), r.candidate_rooms.end());

  std::vector<CandidateScore> out;
  for (int id : ids) {
    CandidateScore s;
    s.id = id;
    s.teammate = team.count(id) > 0;
    auto mark = std::find_if(reading.candidates.begin(), reading.candidates.end(), [&](const auto& m) { return m.id == id; });
    s.visible = mark != reading.candidates.end() && reading.self.has_value();
    if (s.visible) {
      const float g = pixel_distance_near(dist, img.width, img.height, mark->u, mark->v, minimap::kCandidateHalfSize + 1);
      s.reachable = g >= 0;
      const double straight = std::hypot(mark->u - reading.self->u, mark->v - reading.self->v);
      s.geodesic = s.reachable ? g : 3 * straight + 300;
      s.unknown_fraction = unknown_fraction(img, mark->u, mark->v);
      s.crowding = crowd(mark->u, mark->v, reading.teammates, kTeammateCrowd) +
                   crowd(mark->u, mark->v, reading.teammate_targets, kTargetCrowd);
    } else {
      s.geodesic = kInvisibleCost;
    }
    if (auto it = cand_room.find(id); it != cand_room.end())
      if (auto d = room_desc.find(it->second); d != room_desc.end()) s.semantic = -kSemanticBonus * room_relevance(d->second, spec);
    s.cost = s.geodesic - kUnknownWeight * s.unknown_fraction + s.crowding + (s.teammate ? team_penalty : 0) + s.semantic;
    out.push_back(s);
  }
  return out;
}

ExplorationReply builtin_exploration(const ExplorationRequest& r) {
  const auto scores = score_candidates(r);
  if (scores.empty()) return {r.candidate_ids.empty() ? -1 : r.candidate_ids.front()};
  const auto best = std::min_element(scores.begin(), scores.end(), [](const auto& a, const auto& b) {
    return a.cost != b.cost ? a.cost < b.cost : a.id < b.id;
  });
  return {best->id};
}

}  // namespace dvlc::onboard
