#pragma once
// Reads the typed request back from a ReasonerRequest (its user JSON and
// images): what the validator checks a reply against and what the built-in
// reasoner reasons from. Tolerant: a missing or mistyped field reads as empty,
// so that a hand-written or foreign request never throws.
#include <set>
#include <vector>

#include "onboard/reasoning/contracts.hpp"

namespace dvlc::onboard {

RoomClassificationRequest read_room_classification(const ReasonerRequest& r);
PlaceSelectionRequest read_place_selection(const ReasonerRequest& r);
AllocationRequest read_allocation(const ReasonerRequest& r);
ExplorationRequest read_exploration(const ReasonerRequest& r);
GroundingRequest read_grounding(const ReasonerRequest& r);
VerificationRequest read_verification(const ReasonerRequest& r);
BlockedDoorRequest read_blocked_door(const ReasonerRequest& r);
TaskSummaryRequest read_task_summary(const ReasonerRequest& r);
TerminationRequest read_termination(const ReasonerRequest& r);

// Robot ids of the request's swarm_situations (empty when it has none).
std::set<int> swarm_ids(const ReasonerRequest& r);

}  // namespace dvlc::onboard
