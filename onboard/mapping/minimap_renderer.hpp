#pragma once
// Draws the 640x480 mini-map the exploration prompt sees, after the legend of
// minimap_legend.hpp: unknown white, explored free pink, walls black,
// numbered green candidate squares, own position (yellow cross) and target
// (red circle), teammates (purple crosses) and their targets (blue circles).
// The view is the grid's whole extent, so the scale is fixed for a trial.
#include <optional>
#include <vector>

#include "hal/types.hpp"
#include "onboard/mapping/grid_map.hpp"
#include "onboard/mapping/room_segmentation.hpp"

namespace dvlc::onboard {

struct MinimapCandidate {
  int id = 0;
  hal::Vec2 position;
};

struct MinimapTeammate {
  int id = 0;
  hal::Vec2 position;
  std::optional<hal::Vec2> target;
};

struct MinimapInput {
  const GridMap* map = nullptr;
  const RoomSegmentation* rooms = nullptr;  // optional: room ids drawn small
  std::vector<MinimapCandidate> candidates;
  hal::Vec2 self;
  std::optional<hal::Vec2> self_target;
  std::vector<MinimapTeammate> teammates;
};

class MinimapRenderer {
 public:
  hal::Image render(const MinimapInput& in) const;
  // Pixel of a world point, and back (for tests and for readers of the image).
  static void world_to_pixel(const GridSpec& g, hal::Vec2 p, int& u, int& v);
  static hal::Vec2 pixel_to_world(const GridSpec& g, int u, int v);
};

}  // namespace dvlc::onboard
