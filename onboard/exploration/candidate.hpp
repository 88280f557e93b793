#pragma once
#include <string>

#include "hal/types.hpp"

namespace dvlc::onboard {

// An exploration candidate: geometric (K, from the map) or semantic (Y, from
// the reasoner: a door, an entrance, a task-relevant object).
struct Candidate {
  int id = 0;               // id offered to the reasoner this cycle
  hal::Vec2 position;       // navigation target (extended into the transition area)
  hal::Vec2 raw;            // the raw gap midpoint (geometric) or the grounded point
  bool semantic = false;
  std::string label;        // semantic: "door", "closed door", "clock", ...
  int room_id = -1;         // room region the raw point borders, -1 none
  int source_robot = -1;    // robot that found it
};

}  // namespace dvlc::onboard
