#pragma once
// Differential-drive path follower: pure pursuit on the global route, turn in
// place when the heading error is large, forward speed limited by the
// acceleration and by braking to the goal, and an obstacle check on the grid
// along the way ahead (blocked = true when it is occupied).
#include <string>
#include <vector>

#include "onboard/planning/local_planner.hpp"
#include "onboard/planning/path_tracker.hpp"

namespace dvlc::onboard {

struct BaseFollowerStats {
  size_t steps = 0;
  size_t blocked_steps = 0;
  size_t turn_in_place_steps = 0;
};

class BasePathFollower : public LocalPlanner {
 public:
  // Heading error (rad) above which the base turns in place.
  static constexpr double kTurnInPlaceAngle = 0.7;

  explicit BasePathFollower(const LocalPlannerConfig& cfg) : cfg_(cfg) {}
  void set_path(const std::vector<hal::Vec2>& path) override;
  VelocityCommand step(const GridMap& map, const hal::Pose& pose, hal::Vec2 velocity, double t_s) override;
  void clear() override;
  const BaseFollowerStats& stats() const { return stats_; }
  std::string status() const;

 private:
  // Is the way ahead (route from the progress point, and the straight line to
  // the pursuit point) occupied within the body's radius?
  bool way_blocked(const GridMap& map, hal::Vec2 p, hal::Vec2 target, double check_dist) const;

  LocalPlannerConfig cfg_;
  PathTracker route_;
  bool has_last_ = false;
  int blocked_streak_ = 0;  // consecutive steps with the way blocked
  double last_t_ = 0, last_v_ = 0;
  BaseFollowerStats stats_;
};

}  // namespace dvlc::onboard
