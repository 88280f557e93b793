#pragma once
// The task history H: decision-relevant events only (targets found, subtasks
// done, assistance asked and answered), own and teammates', bounded in size.
#include <deque>
#include <string>
#include <vector>

#include "hal/types.hpp"
#include "onboard/reasoning/contracts.hpp"

namespace dvlc::onboard {

struct FoundTarget {
  std::string target;  // object class or room type
  bool is_room = false;
  hal::Vec2 position;
  int by = 0;
  double fix_range = 0;  // m from the robot when it was grounded; 0: not known
  bool fix_ray = false;  // grounded by the map ray (no LiDAR cluster)
};

class TaskHistory {
 public:
  explicit TaskHistory(size_t max_entries) : max_(max_entries) {}
  void add(int robot, const std::string& statement);
  // Records a discovery; false when the same target was already found within
  // `same_distance` (a repeated sighting).
  bool add_found(const FoundTarget& f, double same_distance, const std::string& statement);
  bool already_found(const std::string& target, hal::Vec2 p, double same_distance) const;
  // A new fix of a target `fix.by` found (same target, within same_distance):
  // a record without fix data takes the fix's range and kind and stays put;
  // one with them moves to the fix when the fix is better: from the LiDAR
  // where the record came from the map ray, or from at most `ratio` times
  // the record's range, and more than `min_shift` away. True when moved.
  bool refine_found(const FoundTarget& fix, double same_distance, double ratio, double min_shift);
  const std::vector<FoundTarget>& found() const { return found_; }
  std::vector<HistoryEntry> entries() const { return {entries_.begin(), entries_.end()}; }
  size_t size() const { return entries_.size(); }
  // Replaces the content with another history's (a saved one), trimmed to this one's bound.
  void restore(const std::vector<HistoryEntry>& entries, const std::vector<FoundTarget>& found);

 private:
  size_t max_;
  std::deque<HistoryEntry> entries_;
  std::vector<FoundTarget> found_;
};

// "found clock at (3.1, 4.0)"
std::string found_statement(const std::string& target, bool is_room, hal::Vec2 p);

}  // namespace dvlc::onboard
