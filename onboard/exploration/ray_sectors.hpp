#pragma once
// Ray extension of an exploration candidate (paper, appendix): rays over 360
// degrees from a point; a direction is feasible when it reaches unknown space
// before an occupied cell; consecutive feasible rays form a sector, and each
// sector gives the target k + alpha * r_hit * dir(theta_mid).
#include <vector>

#include "hal/types.hpp"
#include "onboard/exploration/geometric_candidates.hpp"
#include "onboard/mapping/grid_map.hpp"

namespace dvlc::onboard {

struct RayHit {
  bool feasible = false;  // reached unknown before occupied, within r_max and the map
  double r_hit = 0;       // distance at which it first reached unknown
};

// Cells of other rooms can be made to block rays: with `labels` (a room
// label per cell) given, a cell labelled neither -1 nor `own_room` blocks.
// With a non-zero `outward`, only directions into its half-plane count.
struct RayBlock {
  const std::vector<int>* labels = nullptr;
  int own_room = -1;
  hal::Vec2 outward;
};

// One ray from p along theta.
RayHit cast_to_unknown(const GridMap& map, hal::Vec2 p, double theta, double r_max, RayBlock block = {});

struct SectorTarget {
  double theta_mid = 0;
  double r_hit = 0;
  int rays = 0;  // feasible rays in the sector
  hal::Vec2 target;
};

// The extended targets of every feasible sector around p.
std::vector<SectorTarget> sector_targets(const GridMap& map, hal::Vec2 p, const CandidateConfig& cfg,
                                         RayBlock block = {});

// Greedy merge: a candidate closer than tau_m to an earlier one is dropped.
std::vector<Candidate> merge_candidates(const std::vector<Candidate>& in, double tau_m);

}  // namespace dvlc::onboard
