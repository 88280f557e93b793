#pragma once
// Top-down picture of the ground truth: rooms filled with light tints and
// named, walls black, doors (closed brown, open light blue, leaf drawn where
// it stands), objects in their class colour with labels, robot starts (or the
// bodies' current poses) as numbered markers. Robot tracks can be drawn over
// it for animation frames.
#include <map>
#include <vector>

#include "hal/object_vocabulary.hpp"
#include "hal/types.hpp"

namespace dvlc::sim {

class World;

struct TopdownStyle {
  double px_per_m = 40;
  int margin_px = 24;
  bool object_labels = true;
};

class TopdownRenderer {
 public:
  explicit TopdownRenderer(const World& world, TopdownStyle style = {});

  // Rooms, walls, doors (current states), objects and the robot starts.
  hal::Image render() const;
  // The same with the bodies at their current poses instead of the starts.
  hal::Image render_bodies() const;
  // Polylines per robot id (world metres), a colour per robot, with a marker
  // at each track's end.
  void overlay_tracks(hal::Image& img, const std::map<int, std::vector<hal::Vec2>>& tracks) const;
  // One robot marker (circle, heading tick, id).
  void draw_robot(hal::Image& img, int id, const hal::Pose& pose) const;

  // Pixel of a world point.
  hal::Vec2 to_pixel(hal::Vec2 p) const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  // The static layer, redrawn only when a door leaf has moved since.
  const hal::Image& static_layer() const;
  hal::Image render_static() const;
  std::vector<double> door_key() const;

  const World& world_;
  TopdownStyle style_;
  int width_ = 0, height_ = 0;
  mutable hal::Image static_cache_;
  mutable std::vector<double> static_key_;
  mutable bool have_static_ = false;
};

// A distinct marker colour per robot id (saturated, for drawings only).
hal::Rgb robot_colour(int id);

}  // namespace dvlc::sim
