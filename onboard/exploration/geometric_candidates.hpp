#pragma once
// Geometric exploration candidates (paper, appendix "Geometric Exploration
// Candidate Extraction"): per room region's bounding rectangle, occupied cells
// within tau_w of each boundary are projected onto it; gaps between g_min and
// g_max give raw candidates at their midpoints; a raw candidate is kept only
// when exterior observed free space (free cells outside every region,
// clustered with tau_c) lies within tau_p; it is extended by ray casting into
// each feasible sector by alpha * r_hit; candidates closer than tau_m merge,
// and those that only join two known rooms are dropped. Teammates' candidates
// are fused in only when farther than tau_dist from every local one.
#include <vector>

#include "onboard/exploration/candidate.hpp"
#include "onboard/mapping/grid_map.hpp"
#include "onboard/mapping/room_segmentation.hpp"

namespace dvlc::onboard {

struct CandidateConfig {
  double tau_w = 0.3;     // wall-thickness tolerance (m)
  double g_min = 0.7;     // smallest opening (m)
  double g_max = 2.5;     // largest opening (m)
  double tau_c = 0.25;    // exterior free-cell clustering distance (m)
  double tau_p = 0.6;     // raw candidate to exterior cluster distance (m)
  int n_rays = 72;        // directions sampled over 360 degrees
  double r_max = 6.0;     // ray length (m)
  double alpha = 0.6;     // extension factor, 0 < alpha < 1
  double tau_m = 0.8;     // merge distance (m)
  double tau_dist = 1.0;  // teammate fusion distance (m)
  int min_cluster_cells = 3;
  int min_sector_rays = 2;  // a feasible sector narrower than this is a leak, not a way out
};

std::vector<Candidate> extract_geometric_candidates(const GridMap& map, const RoomSegmentation& rooms,
                                                    const CandidateConfig& cfg);

// K_t = Dedup(K_i ∪ K_o): a received candidate joins only when farther than
// tau_dist from every local one. Ids are renumbered 0..n-1 (local first).
std::vector<Candidate> fuse_candidates(std::vector<Candidate> local, const std::vector<Candidate>& received,
                                       double tau_dist);

// Frontier fallback when the room geometry gives nothing: centroids of
// clusters of free cells bordering unknown space, same extension rule.
std::vector<Candidate> frontier_candidates(const GridMap& map, const CandidateConfig& cfg);

// Unknown cells within `radius` that a sensor at p could see (line of sight
// over free/unknown cells): the greedy baseline's expected coverage, as a
// number of cells.
double expected_coverage(const GridMap& map, hal::Vec2 p, double radius);

}  // namespace dvlc::onboard
