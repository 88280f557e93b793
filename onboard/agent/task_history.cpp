#include "onboard/agent/task_history.hpp"

#include <cmath>
#include <cstdio>


namespace dvlc::onboard {

void TaskHistory::add(int robot, const std::string& statement) {
  entries_.push_back({robot, statement});
  // Discoveries stay (they decide termination); other events age out first.
  while (entries_.size() > max_) {
    auto it = entries_.begin();
    while (it != entries_.end() && it->statement.rfind("found ", 0) == 0) ++it;
    if (it == entries_.end()) it = entries_.begin();
    entries_.erase(it);
  }
}

bool TaskHistory::already_found(const std::string& target, hal::Vec2 p, double same_distance) const {
  for (const auto& f : found_)
    if (f.target == target && std::hypot(f.position.x - p.x, f.position.y - p.y) < same_distance) return true;
  return false;
}

bool TaskHistory::add_found(const FoundTarget& f, double same_distance, const std::string& statement) {
  if (already_found(f.target, f.position, same_distance)) return false;
  found_.push_back(f);
  add(f.by, statement);
  return true;
}

bool TaskHistory::refine_found(const FoundTarget& fix, double same_distance, double ratio, double min_shift) {
  for (auto& f : found_) {
    if (f.target != fix.target || f.is_room != fix.is_room || f.by != fix.by) continue;
    const double shift = std::hypot(f.position.x - fix.position.x, f.position.y - fix.position.y);
    if (shift >= same_distance) continue;
    if (f.fix_range <= 0) {
      f.fix_range = fix.fix_range;
      f.fix_ray = fix.fix_ray;
      return false;
    }
    const bool better = !fix.fix_ray && fix.fix_range > 0 && (f.fix_ray || fix.fix_range <= ratio * f.fix_range);
    if (!better || shift <= min_shift) return false;
    f.position = fix.position;
    f.fix_range = fix.fix_range;
    f.fix_ray = false;
    return true;
  }
  return false;
}

void TaskHistory::restore(const std::vector<HistoryEntry>& entries, const std::vector<FoundTarget>& found) {
  entries_.clear();
  found_ = found;
  for (const auto& e : entries) add(e.action_robot_id, e.statement);
}

std::string found_statement(const std::string& target, bool is_room, hal::Vec2 p) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "found %s%s at (%.1f, %.1f)", is_room ? "room " : "", target.c_str(), p.x, p.y);
  return buf;
}

}  // namespace dvlc::onboard
