#include "onboard/daemon/agent_fields.hpp"

#include <algorithm>

namespace dvlc::onboard {

namespace {

using T = AgentFieldType;

// DVLC_FIELD(group, member access, name, type, range, unit)
#define DVLC_FIELD(GROUP, EXPR, NAME, TYPE, RANGE, UNIT)                                       \
  AgentField {                                                                                 \
    GROUP, NAME, TYPE, RANGE, UNIT, [](AgentConfig& c, double v) { c.EXPR = static_cast<decltype(c.EXPR)>(v); }, \
        [](const AgentConfig& c) { return static_cast<double>(c.EXPR); }                       \
  }

std::vector<AgentField> make_fields() {
  return {
      DVLC_FIELD("grid", grid.origin_x, "origin_x", T::Double, Range::closed(-1e4, 1e4), "m"),
      DVLC_FIELD("grid", grid.origin_y, "origin_y", T::Double, Range::closed(-1e4, 1e4), "m"),
      DVLC_FIELD("grid", grid.resolution, "resolution", T::Double, Range::closed(0.02, 1.0), "m"),
      DVLC_FIELD("grid", grid.width, "width", T::Int, Range::closed(10, 10000), "cells"),
      DVLC_FIELD("grid", grid.height, "height", T::Int, Range::closed(10, 10000), "cells"),

      DVLC_FIELD("mapper", mapper.voxel, "voxel", T::Double, Range::closed(0.02, 1.0), "m"),
      DVLC_FIELD("mapper", mapper.max_range, "max_range", T::Double, Range::open_closed(0.5, 130), "m"),
      DVLC_FIELD("mapper", mapper.min_z, "min_z", T::Double, Range::closed(-1, 10), "m"),
      DVLC_FIELD("mapper", mapper.max_z, "max_z", T::Double, Range::closed(0, 20), "m"),
      DVLC_FIELD("mapper", mapper.point_stride, "point_stride", T::Int, Range::closed(1, 64), ""),
      DVLC_FIELD("mapper", mapper.map_outside_band, "map_outside_band", T::Bool, Range::closed(0, 1), ""),

      DVLC_FIELD("rooms", rooms.door_width, "door_width", T::Double, Range::open_closed(0.3, 5), "m"),
      DVLC_FIELD("rooms", rooms.min_room_area, "min_room_area", T::Double, Range::open_closed(0.1, 1000), "m^2"),

      DVLC_FIELD("candidates", candidates.tau_w, "tau_w", T::Double, Range::closed(0, 2), "m"),
      DVLC_FIELD("candidates", candidates.g_min, "g_min", T::Double, Range::open_closed(0.1, 5), "m"),
      DVLC_FIELD("candidates", candidates.g_max, "g_max", T::Double, Range::open_closed(0.2, 20), "m"),
      DVLC_FIELD("candidates", candidates.tau_c, "tau_c", T::Double, Range::open_closed(0, 5), "m"),
      DVLC_FIELD("candidates", candidates.tau_p, "tau_p", T::Double, Range::open_closed(0, 5), "m"),
      DVLC_FIELD("candidates", candidates.n_rays, "n_rays", T::Int, Range::closed(8, 1440), "rays"),
      DVLC_FIELD("candidates", candidates.r_max, "r_max", T::Double, Range::open_closed(0.5, 50), "m"),
      DVLC_FIELD("candidates", candidates.alpha, "alpha", T::Double, Range::open(0, 1), ""),
      DVLC_FIELD("candidates", candidates.tau_m, "tau_m", T::Double, Range::open_closed(0, 10), "m"),
      DVLC_FIELD("candidates", candidates.tau_dist, "tau_dist", T::Double, Range::open_closed(0, 10), "m"),
      DVLC_FIELD("candidates", candidates.min_cluster_cells, "min_cluster_cells", T::Int, Range::closed(1, 1000), "cells"),
      DVLC_FIELD("candidates", candidates.min_sector_rays, "min_sector_rays", T::Int, Range::closed(1, 360), "rays"),

      DVLC_FIELD("astar", astar.inflation_radius, "inflation_radius", T::Double, Range::closed(0, 3), "m"),
      DVLC_FIELD("astar", astar.unknown_is_free, "unknown_is_free", T::Bool, Range::closed(0, 1), ""),
      DVLC_FIELD("astar", astar.unknown_cost, "unknown_cost", T::Double, Range::closed(1, 100), ""),
      DVLC_FIELD("astar", astar.max_expansions, "max_expansions", T::Int, Range::closed(1000, 1e8), ""),

      DVLC_FIELD("local", local.max_speed, "max_speed", T::Double, Range::open_closed(0, 10), "m/s"),
      DVLC_FIELD("local", local.max_accel, "max_accel", T::Double, Range::open_closed(0, 20), "m/s^2"),
      DVLC_FIELD("local", local.max_yaw_rate, "max_yaw_rate", T::Double, Range::open_closed(0, 10), "rad/s"),
      DVLC_FIELD("local", local.radius, "radius", T::Double, Range::open(0.05, 2), "m"),
      DVLC_FIELD("local", local.goal_tolerance, "goal_tolerance", T::Double, Range::open_closed(0.01, 5), "m"),
      DVLC_FIELD("local", local.replan_period_s, "replan_period_s", T::Double, Range::open_closed(0.01, 10), "s"),

      DVLC_FIELD("grounding", grounding.min_points, "min_points", T::Int, Range::closed(1, 10000), "points"),
      DVLC_FIELD("grounding", grounding.cluster_tolerance, "cluster_tolerance", T::Double, Range::open_closed(0.01, 2), "m"),
      DVLC_FIELD("grounding", grounding.max_range, "max_range", T::Double, Range::open_closed(0.5, 130), "m"),
      DVLC_FIELD("grounding", grounding.min_relative_coverage, "min_relative_coverage", T::Double, Range::closed(0, 1), ""),

      DVLC_FIELD("", perception_period_s, "perception_period_s", T::Double, Range::open_closed(0, 60), "s"),
      DVLC_FIELD("", room_update_period_s, "room_update_period_s", T::Double, Range::open_closed(0, 600), "s"),
      DVLC_FIELD("", state_period_s, "state_period_s", T::Double, Range::open_closed(0, 60), "s"),
      DVLC_FIELD("", map_delta_period_s, "map_delta_period_s", T::Double, Range::open_closed(0, 60), "s"),
      DVLC_FIELD("", summary_period_s, "summary_period_s", T::Double, Range::open_closed(0, 600), "s"),
      DVLC_FIELD("", summary_distance_m, "summary_distance_m", T::Double, Range::closed(0, 100), "m"),
      DVLC_FIELD("", conflict_distance, "conflict_distance", T::Double, Range::closed(0, 20), "m"),
      DVLC_FIELD("", same_target_distance, "same_target_distance", T::Double, Range::closed(0, 20), "m"),
      DVLC_FIELD("", goal_timeout_s, "goal_timeout_s", T::Double, Range::open_closed(0, 3600), "s"),
      DVLC_FIELD("", assist_timeout_s, "assist_timeout_s", T::Double, Range::open_closed(0, 3600), "s"),
      DVLC_FIELD("", allocation_timeout_s, "allocation_timeout_s", T::Double, Range::open_closed(0, 3600), "s"),
      DVLC_FIELD("", max_allocation_rounds, "max_allocation_rounds", T::Int, Range::closed(1, 20), ""),
      DVLC_FIELD("", teammate_silence_s, "teammate_silence_s", T::Double, Range::closed(0.1, 60), "s"),
      DVLC_FIELD("", lidar_min_period_s, "lidar_min_period_s", T::Double, Range::closed(0, 10), "s"),
      DVLC_FIELD("", max_history, "max_history", T::Int, Range::closed(1, 10000), "entries"),
      DVLC_FIELD("ablations", ablations.no_capability_awareness, "no_capability_awareness", T::Bool, Range::closed(0, 1), ""),
      DVLC_FIELD("ablations", ablations.text_only, "text_only", T::Bool, Range::closed(0, 1), ""),
  };
}

#undef DVLC_FIELD

}  // namespace

const std::vector<AgentField>& agent_fields() {
  static const std::vector<AgentField> fields = make_fields();
  return fields;
}

const AgentField* find_agent_field(const std::string& path) {
  for (const auto& f : agent_fields())
    if (f.path() == path) return &f;
  return nullptr;
}

std::vector<std::string> agent_groups() {
  std::vector<std::string> g;
  for (const auto& f : agent_fields())
    if (!f.group.empty() && std::find(g.begin(), g.end(), f.group) == g.end()) g.push_back(f.group);
  return g;
}

std::vector<std::string> agent_field_names(const std::string& group) {
  std::vector<std::string> n;
  for (const auto& f : agent_fields())
    if (f.group == group) n.push_back(f.name);
  return n;
}

}  // namespace dvlc::onboard
