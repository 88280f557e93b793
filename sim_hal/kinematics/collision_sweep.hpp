#pragma once
// Moving a body's footprint (a vertical cylinder) from one place to another
// without tunnelling: the move is cut into sub-steps shorter than half the
// radius and each is checked against the world's solid obstacles, so a thin
// door leaf cannot be skipped at any speed or time step.
#include "sim_hal/world/world.hpp"

namespace dvlc::sim {

struct SweepResult {
  Vec2 reached;          // last free position (== `to` when not blocked)
  bool blocked = false;
  int prim = -1;         // what stopped it
};

// A body that starts overlapping an obstacle may move (so that it can get
// out); the scenario check rejects such starts.
SweepResult sweep_circle(const World& world, Vec2 from, Vec2 to, double radius, double z0, double z1);

}  // namespace dvlc::sim
