#pragma once
// How one scenario object looks where a camera column hits it: its reserved
// class colour, its appearance attribute (`color:`) as an upper band in the
// attribute's shade (hal/attribute_colours.hpp), and a clock face with hands
// at the time it `shows` on its large vertical faces (white dial, black
// hands, the class colour left as a ring around the dial). Hands are drawn
// as the viewer sees them: clockwise from 12 at the top.
#include <optional>

#include "hal/attribute_colours.hpp"
#include "sim_hal/world/obstacle_map.hpp"
#include "sim_hal/world/scenario.hpp"

namespace dvlc::sim {

constexpr double kBandFraction = 0.4;   // of the object's vertical extent, from its top
constexpr double kDialFraction = 0.45;  // dial radius over the face's smaller side
constexpr hal::Rgb kDialColour{242, 242, 236};
constexpr hal::Rgb kHandColour{20, 20, 20};

class ObjectPainter {
 public:
  ObjectPainter(const Object& o, hal::Rgb class_colour, double z0, double z1);
  // The column's entry point on the object's box and the face it entered by
  // (RayHit::face), seen from `eye`.
  void set_hit(const Box2& box, Vec2 point, int face, Vec2 eye);
  // Colour at height z on the hit face.
  hal::Rgb at(double z) const;
  // Class colour everywhere (no band, no dial): the fast path.
  bool plain() const { return !band_ && !time_; }

 private:
  hal::Rgb base_;
  std::optional<hal::Rgb> band_;
  std::optional<hal::ClockTime> time_;
  double z0_, z1_;
  bool on_dial_face_ = false;
  double s_ = 0, face_width_ = 0;  // viewer's-right coordinate on the face, and the face's width
};

// The colour of dial point (x right, y up), in units of the dial radius.
hal::Rgb dial_pixel(hal::ClockTime t, double x, double y);

}  // namespace dvlc::sim
