#pragma once
// What of an onboard::Agent survives a daemon restart, as the StateStore keeps
// it: the task history (entries and discoveries), the step counter and the
// 2D map. history.json holds everything but the cells, with the map's grid
// spec; map.bin holds the cells, one byte each (0 unknown, 1 free,
// 2 occupied), row by row.
//
//   history: {"robot": 2, "starts": 3, "steps": 41,
//             "entries": [{"robot": 2, "statement": "..."}],
//             "found": [{"target": "cup", "room": false, "x": 1.0, "y": 2.0, "by": 2}],
//             "map": {"width": 400, "height": 300, "origin_x": 0, "origin_y": 0,
//                     "resolution": 0.1, "known": 5120, "occupied": 800, "fnv1a": "..."}}
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "onboard/agent/agent.hpp"

namespace dvlc::onboard {

class SavedAgentState {
 public:
  // The agent's current state.
  static SavedAgentState of(const Agent& agent);
  // From the store's files; nothing (and `error` set) when they do not fit
  // together or are malformed. A history without a map restores no cells.
  static std::optional<SavedAgentState> parse(const nlohmann::json& history,
                                              const std::optional<std::vector<uint8_t>>& map, std::string* error);

  nlohmann::json history_json() const;  // without "robot" and "starts" (the daemon's own)
  std::vector<uint8_t> map_bytes() const;
  // Into a freshly built agent; false (with `error`) when its map is another size or place.
  bool apply(Agent& agent, std::string* error) const;

  int steps = 0;
  std::vector<HistoryEntry> entries;
  std::vector<FoundTarget> found;
  std::optional<GridSpec> spec;  // nothing: no map saved
  std::vector<Cell> cells;

  // "steps=41 entries=3 found=1 map_known=5120 map_occupied=800 map_fnv1a=..." of this state.
  std::string summary() const;
  // FNV-1a 64 of the cell bytes, as hex (map.bin's).
  static std::string fnv1a(const std::vector<uint8_t>& bytes);
};

}  // namespace dvlc::onboard
