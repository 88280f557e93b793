#include "sim_hal/sensors/object_painter.hpp"

#include <cmath>

namespace dvlc::sim {

namespace {
// Hands: length and half width in dial radii.
constexpr double kMinuteLength = 0.88, kMinuteHalfWidth = 0.05;
constexpr double kHourLength = 0.52, kHourHalfWidth = 0.09;
constexpr double kHubRadius = 0.08;

bool on_hand(double x, double y, double angle, double length, double half_width) {
  const double hx = std::sin(angle), hy = std::cos(angle);  // clockwise from 12
  const double along = x * hx + y * hy, across = std::abs(x * hy - y * hx);
  return along >= 0 && along <= length && across <= half_width;
}
}  // namespace

hal::Rgb dial_pixel(hal::ClockTime t, double x, double y) {
  const double minute_angle = t.minute * (2 * M_PI / 60);
  const double hour_angle = ((t.hour % 12) + t.minute / 60.0) * (2 * M_PI / 12);
  if (std::hypot(x, y) <= kHubRadius || on_hand(x, y, minute_angle, kMinuteLength, kMinuteHalfWidth) ||
      on_hand(x, y, hour_angle, kHourLength, kHourHalfWidth))
    return kHandColour;
  return kDialColour;
}

ObjectPainter::ObjectPainter(const Object& o, hal::Rgb class_colour, double z0, double z1)
    : base_(class_colour), z0_(z0), z1_(z1) {
  if (!o.color.empty())
    if (const auto* a = hal::find_attribute_colour(o.color)) band_ = a->shade;
  if (!o.shows.empty()) time_ = hal::parse_clock_time(o.shows);
}

void ObjectPainter::set_hit(const Box2& box, Vec2 p, int face, Vec2 eye) {
  on_dial_face_ = false;
  if (!time_) return;
  // The large faces carry the dial: local-y faces when the box is wider
  // along its local x, local-x faces otherwise.
  const bool wide_x = box.hx >= box.hy;
  if ((face == 1) != wide_x) return;
  const Vec2 ax = wide_x ? Vec2{box.ux, box.uy} : Vec2{-box.uy, box.ux};   // along the face
  Vec2 n = wide_x ? Vec2{-box.uy, box.ux} : Vec2{box.ux, box.uy};           // face normal
  if ((eye.x - box.cx) * n.x + (eye.y - box.cy) * n.y < 0) n = {-n.x, -n.y};  // towards the viewer
  // The viewer looks along -n; their right is (-n.y, n.x).
  const Vec2 right{-n.y, n.x};
  const double sign = ax.x * right.x + ax.y * right.y >= 0 ? 1.0 : -1.0;
  s_ = sign * ((p.x - box.cx) * ax.x + (p.y - box.cy) * ax.y);
  face_width_ = 2 * (wide_x ? box.hx : box.hy);
  on_dial_face_ = true;
}

hal::Rgb ObjectPainter::at(double z) const {
  if (on_dial_face_) {
    const double radius = kDialFraction * std::min(face_width_, z1_ - z0_);
    const double zc = 0.5 * (z0_ + z1_);
    const double x = s_ / radius, y = (z - zc) / radius;
    if (x * x + y * y <= 1.0) return dial_pixel(*time_, x, y);
    return base_;
  }
  if (band_ && z >= z1_ - kBandFraction * (z1_ - z0_)) return *band_;
  return base_;
}

}  // namespace dvlc::sim
