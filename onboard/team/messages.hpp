#pragma once
// The structured updates robots exchange (the paper's C_{i,t}): task status,
// map deltas, positions, candidates, selected goals, assistance requests,
// plus the allocation dialogue and termination. Never raw images or clouds.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "hal/types.hpp"

namespace dvlc::onboard {

struct MissionMsg {
  std::string instruction;
  int leader = 0;
};
struct AllocationProposal {
  int round = 0;
  std::string task_assign;
};
struct AllocationReview {
  int round = 0;
  bool task_done = true;
  std::string feedback;
};
struct AllocationAccepted {
  std::string task_assign;
  std::vector<std::string> subtasks;
};
struct RobotStateMsg {
  hal::Pose pose;
  std::string mode;  // explore | execute | request | assist | idle | done
  bool has_goal = false;
  hal::Vec2 goal;
  int steps = 0;
};
// Cells that changed since the sender's last delta: run-length encoded over
// the grid's cell index (value 1 free, 2 occupied).
struct MapDeltaMsg {
  uint32_t first_index = 0;
  std::vector<uint8_t> rle;  // pairs (run length varint, value)
  uint32_t cell_count = 0;
};
struct CandidateInfo {
  hal::Vec2 position;
  bool semantic = false;
  std::string label;  // semantic candidates: "door", "closed door", an object
};
struct CandidatesMsg {
  std::vector<CandidateInfo> candidates;
};
struct GoalMsg {
  bool active = false;
  hal::Vec2 goal;
};
struct SceneMsg {  // short scene description at a place (for room labels)
  hal::Vec2 position;
  std::string description;
  std::vector<std::string> objects;  // "name,x,y"
  // World bearing (rad) of each photo's camera axis, by the description's
  // photo index ("Photo 0: ..."), so that a teammate can tell which photos
  // look into which room; empty when not known.
  std::vector<double> photo_bearings;
};
// A task-relevant discovery or action (the key action history).
struct DiscoveryMsg {
  std::string statement;
  std::string target;      // object class or room type found ("" for actions)
  bool is_room = false;
  hal::Vec2 position;
};
struct AssistRequestMsg {
  uint32_t request_id = 0;
  std::string target;      // "closed door", an object
  hal::Vec2 position;
  hal::Vec2 approach;      // where the helper should stand
  std::string capability;  // open_door, pick_up
  int preferred_robot = -1;
};
struct AssistAcceptMsg {
  uint32_t request_id = 0;
  int requester = 0;
};
struct AssistDoneMsg {
  uint32_t request_id = 0;
  int requester = 0;
  bool success = true;
  // A door opened: the opening the helper's LiDAR saw, end to end on the
  // door's line, so that every robot clears the same cells of its map.
  bool has_doorway = false;
  hal::Vec2 doorway_a, doorway_b;
};
struct TerminationMsg {
  std::string reason;
};
// An authenticated message (onboard/team/authenticated_team_link.hpp): the
// bytes of an auth envelope (sender, sequence, time, the encoded inner message,
// HMAC-SHA256). `kind` is the inner message's alternative index, for routing
// only (the DDS topic); the envelope repeats it under the MAC.
struct SealedMsg {
  uint8_t kind = 0;
  std::vector<uint8_t> bytes;
};

using TeamMessage = std::variant<MissionMsg, AllocationProposal, AllocationReview, AllocationAccepted, RobotStateMsg,
                                 MapDeltaMsg, CandidatesMsg, GoalMsg, SceneMsg, DiscoveryMsg, AssistRequestMsg,
                                 AssistAcceptMsg, AssistDoneMsg, TerminationMsg, SealedMsg>;

const char* message_kind(const TeamMessage& m);

struct Envelope {
  int sender = 0;
  uint64_t seq = 0;
  hal::Time sent{0};
  uint32_t wire_bytes = 0;  // encoded size, as counted by the link
  TeamMessage body;
};

}  // namespace dvlc::onboard
