#pragma once
// Everything an Agent is configured with: who it is, its team, and the
// thresholds of every module (filled from the robot's YAML by the daemon, or
// by the in-process runner).
#include <string>
#include <vector>

#include "onboard/exploration/geometric_candidates.hpp"
#include "onboard/mapping/occupancy_mapper.hpp"
#include "onboard/mapping/room_segmentation.hpp"
#include "onboard/perception/grounding.hpp"
#include "onboard/planning/astar.hpp"
#include "onboard/planning/local_planner.hpp"
#include "onboard/reasoning/contracts.hpp"

namespace dvlc::onboard {

enum class Policy { Dvlc, Greedy };

// Ablation switches (dvlc bench): the allocation and assistance ignore what
// bodies can do; decisions from text only (no images sent).
struct Ablations {
  bool no_capability_awareness = false;
  bool text_only = false;
};

// The operating area: a geofence no decision can leave.
struct Geofence {
  double min_x = -1e9, min_y = -1e9, max_x = 1e9, max_y = 1e9;
  bool contains(hal::Vec2 p) const { return p.x >= min_x && p.x <= max_x && p.y >= min_y && p.y <= max_y; }
};

struct AgentConfig {
  RobotDescription self;
  std::vector<RobotDescription> team;  // everyone, self included
  int leader = 0;
  Policy policy = Policy::Dvlc;
  Ablations ablations;
  Geofence geofence;

  GridSpec grid;
  MapperConfig mapper;
  RoomSegConfig rooms;
  CandidateConfig candidates;
  AstarConfig astar;
  LocalPlannerConfig local;
  GroundingConfig grounding;

  double perception_period_s = 1.0;    // least time between perception rounds
  double room_update_period_s = 6.0;   // segmentation + classification
  // Robot state (best effort) twice a second: with team packets lost at 30 %
  // a robot whose only traffic is its state still gets one through well
  // within teammate_silence_s (five in a row lost: 0.2 %). Map deltas
  // (reliable, larger) go out at their own, slower period.
  double state_period_s = 0.5;
  double map_delta_period_s = 1.0;
  double summary_period_s = 8.0;       // scene summaries (room descriptions)
  // And sooner once the robot is this far from where it made the last one
  // (0: by the period only): a drone crosses a small room between two
  // periods, and a room nobody described is labelled by nothing. Off by
  // default: at 3 m it labelled gen home_19's kitchen 50 s sooner, but made
  // the hand-made ruins 84.9 -> 166.2 s and home 123.5 -> 136.2 s, and
  // helped the greedy baseline more than dvlc over gen 1-20.
  double summary_distance_m = 0.0;
  double conflict_distance = 1.6;      // goals closer than this conflict (m)
  double same_target_distance = 1.8;   // two sightings closer than this are one target (m)
  double goal_timeout_s = 60.0;        // give up an exploration target after this
  double assist_timeout_s = 150.0;     // give up an assistance job after this
  double allocation_timeout_s = 30.0;  // followers proceed without an accepted plan
  int max_allocation_rounds = 3;
  // A silent teammate is presumed lost. Below 3 s by the link latency and a
  // control tick, so that a robot killed right after its last message is
  // noticed within 3 s of its death. On a link seen to lose much of the
  // state traffic the silence stretches (LinkLossEstimator; at 50 % loss
  // 5.5 s) so that live teammates are seldom presumed lost.
  double teammate_silence_s = 2.7;
  double lidar_min_period_s = 0.2;     // map insertion rate limit
  int max_history = 64;                // bounded task history
};

inline bool is_manipulator(const RobotDescription& d) { return d.robot_type == "mobile_manipulator"; }

}  // namespace dvlc::onboard
