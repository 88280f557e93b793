#pragma once
// The built-in reasoner: the default backend. It answers all ten contracts
// from what a VLM would be given, the request's user JSON and its images,
// never from the world's truth: rooms by room_rules, language by
// task_language, pictures by the reserved-colour analysis of
// onboard/perception/image_analysis.hpp, the mini-map by reading its legend.
// Fully deterministic: the same request gives the same answer (the seed is
// kept for variants that add noise; none does today).
#include <cstdint>
#include <string>
#include <vector>

#include "onboard/mapping/minimap_legend.hpp"
#include "onboard/reasoning/reasoner.hpp"

namespace dvlc::onboard {

class BuiltinReasoner final : public ImmediateAnswerer {
 public:
  explicit BuiltinReasoner(uint64_t seed = 1) : seed_(seed) {}
  ReasonerReply answer(const ReasonerRequest& request) override;
  std::string name() const override { return "builtin"; }
  uint64_t seed() const { return seed_; }

 private:
  uint64_t seed_;
};

// ---- the answers, one per contract (pure functions, tested one by one) -------
RoomClassificationReply builtin_room_classification(const RoomClassificationRequest& r);
PlaceSelectionReply builtin_place_selection(const PlaceSelectionRequest& r);
LeaderReply builtin_leader(const AllocationRequest& r);
FollowerReply builtin_follower(const AllocationRequest& r);
ExplorationReply builtin_exploration(const ExplorationRequest& r);
GroundingReply builtin_grounding(const GroundingRequest& r);
VerificationReply builtin_verification(const VerificationRequest& r);
BlockedDoorReply builtin_blocked_door(const BlockedDoorRequest& r);
TaskSummaryReply builtin_task_summary(const TaskSummaryRequest& r);
TerminationReply builtin_termination(const TerminationRequest& r);

// ---- exploration scoring, exposed for tests and for status printing ---------
// cost = geodesic pixel distance from the yellow cross (3 x straight line + 300
//        when not reachable through pink pixels; 1e6 when the square is not
//        visible on the mini-map)
//      - kUnknownWeight x fraction of white pixels in a ring around the square
//        (from 3 px outside it to kUnknownRingPx from its centre)
//      + crowding: up to 120 px near a purple cross, 80 px near a blue circle
//      + teammate: 5000 when the id is in teammate_ids (400 when there are
//        fewer candidates than robots: then a teammate's id may be chosen)
//      - 150 when the candidate's room description relates to the task
//        (names a target or a room type a target hints), + 150 when it says
//        the room lacks the targets ("no survivors", "nothing relevant").
// The lowest cost wins; ties go to the smaller id.
struct CandidateScore {
  int id = -1;
  bool visible = false, reachable = false, teammate = false;
  double geodesic = 0, unknown_fraction = 0, crowding = 0, semantic = 0, cost = 0;
};
// Weighed against the path length. 400 px over a 60 px ring was tried: on
// generated homes 1-20 the trials both settings finished took 96 s on
// average against 118 s, hospital and ruins within a few per cent; it was
// taken back over a CAN-mission failure later traced to another change, and
// is worth trying again on several seeds per building. Tried again (session
// of 2026-12-14, generated homes 1-20): 75 % success and 140.9 s mean
// against 80 % and 94.8 s; and after that session's room fixes, homes
// 95 % / 191.3 s against 100 % / 114.9 s, hospitals 95 % / 70.6 s against
// 95 % / 74.5 s. Kept at 120 px. Also tried (2026-12-14): a term for the
// white pixels a robot at the square would see (rays out to 40 px, stopped
// by black ones) at 300 px weight, greedy's coverage read off the picture:
// generated 1-20, homes 95 % / 154.6 s, hospitals 95 % / 103.3 s, ruins
// 95 % / 135.3 s, all worse than without it.
constexpr double kUnknownWeight = 120.0;
constexpr int kUnknownRingPx = minimap::kCandidateHalfSize + 18;
std::vector<CandidateScore> score_candidates(const ExplorationRequest& r);

// Verification: a class blob counts when it has at least this many pixels;
// one touching the image border needs twice as many (a partial view).
constexpr int kVerifyMinPixels = 40;
// Blocked door: the panel must be at least this fraction of the image height.
constexpr double kDoorMinHeightFraction = 0.25;

}  // namespace dvlc::onboard
