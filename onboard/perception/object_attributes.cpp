#include "onboard/perception/object_attributes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace dvlc::onboard {

namespace {

hal::Rgb pixel(const hal::Image& img, int u, int v) {
  const uint8_t* p = img.at(u, v);
  return {p[0], p[1], p[2]};
}

bool usable(const hal::Image& img) {
  return !img.empty() && img.rgb.size() >= static_cast<size_t>(img.width) * img.height * 3;
}

int spread(hal::Rgb c) { return std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}); }
bool is_light(hal::Rgb c) { return std::min({c.r, c.g, c.b}) >= 200 && spread(c) <= 30; }
bool is_dark(hal::Rgb c) { return std::max({c.r, c.g, c.b}) <= 60 && spread(c) <= 25; }
bool is_ink(hal::Rgb c) { return (c.r == 0 && c.g == 0 && c.b == 0) || (c.r == 255 && c.g == 255 && c.b == 255); }

double wrap(double a) {
  a = std::fmod(a, 2 * M_PI);
  return a < 0 ? a + 2 * M_PI : a;
}
double angular_distance(double a, double b) {
  const double d = std::fabs(wrap(a) - wrap(b));
  return std::min(d, 2 * M_PI - d);
}

}  // namespace

std::optional<std::string> colour_attribute(const hal::Image& img, const BoundingBox& b) {
  if (!usable(img)) return std::nullopt;
  const int h = std::max(2, b.height());
  std::array<int, std::size(hal::kAttributeColours)> counts{};
  for (int v = std::max(0, b.y_min - h); v < std::min(img.height, b.y_max); ++v)
    for (int u = std::max(0, b.x_min); u < std::min(img.width, b.x_max); ++u)
      if (const auto* a = hal::attribute_colour_of(pixel(img, u, v))) ++counts[a - hal::kAttributeColours];
  const auto best = std::max_element(counts.begin(), counts.end());
  if (*best < kMinAttributePixels) return std::nullopt;
  return std::string(hal::kAttributeColours[best - counts.begin()].name);
}

double support_fraction(const hal::Image& img, const BoundingBox& b, std::string_view support_class) {
  if (!usable(img)) return 0;
  int support = 0, total = 0;
  for (int v = std::max(0, b.y_max); v < std::min(img.height, b.y_max + kSupportRows); ++v)
    for (int u = std::max(0, b.x_min); u < std::min(img.width, b.x_max); ++u) {
      const hal::Rgb c = pixel(img, u, v);
      if (is_ink(c) || hal::attribute_colour_of(c)) continue;
      ++total;
      const auto* cls = hal::object_class_by_colour(c);
      if (cls && cls->name == support_class) ++support;
    }
  return total ? static_cast<double>(support) / total : 0.0;
}

std::optional<hal::ClockTime> read_clock(const hal::Image& img, const BoundingBox& b) {
  if (!usable(img)) return std::nullopt;
  const int u0 = std::max(0, b.x_min), u1 = std::min(img.width, b.x_max);
  const int v0 = std::max(0, b.y_min), v1 = std::min(img.height, b.y_max);
  int lu0 = 1 << 30, lu1 = -1, lv0 = 1 << 30, lv1 = -1, light = 0;
  for (int v = v0; v < v1; ++v)
    for (int u = u0; u < u1; ++u)
      if (is_light(pixel(img, u, v))) {
        ++light;
        lu0 = std::min(lu0, u), lu1 = std::max(lu1, u), lv0 = std::min(lv0, v), lv1 = std::max(lv1, v);
      }
  if (light < 20) return std::nullopt;
  const double cu = 0.5 * (lu0 + lu1), cv = 0.5 * (lv0 + lv1);
  const double rx = 0.5 * (lu1 - lu0 + 1), ry = 0.5 * (lv1 - lv0 + 1);
  if (rx < kMinDialRadius || ry < kMinDialRadius) return std::nullopt;
  struct Px {
    double u, v;
  };
  std::vector<Px> dark;
  for (int v = lv0; v <= lv1; ++v)
    for (int u = lu0; u <= lu1; ++u)
      if (is_dark(pixel(img, u, v)) && std::hypot((u - cu) / rx, (v - cv) / ry) <= 0.97) dark.push_back({1.0 * u, 1.0 * v});
  auto radius = [&](const Px& p, Px c) { return std::hypot((p.u - c.u) / rx, (p.v - c.v) / ry); };
  auto angle = [&](const Px& p, Px c) { return wrap(std::atan2((p.u - c.u) / rx, (c.v - p.v) / ry)); };  // clockwise from 12
  // The hub (a perspective view moves it off the dial's box centre): the
  // centroid of the dark pixels right around the box centre.
  Px hub{cu, cv}, sum{0, 0};
  int n_hub = 0;
  for (const auto& p : dark)
    if (radius(p, hub) < 0.14) sum.u += p.u, sum.v += p.v, ++n_hub;
  if (n_hub >= 3) hub = {sum.u / n_hub, sum.v / n_hub};
  // The minute hand: from the hub to its far pixels.
  Px far{0, 0};
  int n_far = 0;
  for (const auto& p : dark)
    if (radius(p, hub) > 0.62) far.u += p.u, far.v += p.v, ++n_far;
  if (n_far < 2) return std::nullopt;
  far = {far.u / n_far, far.v / n_far};
  const double minute_angle = angle(far, hub);
  const int minute = static_cast<int>(std::lround(minute_angle / (2 * M_PI) * 60)) % 60;
  // The hour hand, past the hour by half a degree a minute: of the twelve
  // places it can be at this minute, the one off the minute hand with the
  // most inner dark pixels; when none has a hand's worth (about as many as
  // the minute hand has in the ring of the same width), the hands overlap.
  constexpr double kHandWindow = 12 * M_PI / 180;
  std::vector<double> inner_angles;
  for (const auto& p : dark)
    if (const double r = radius(p, hub); r > 0.18 && r < 0.48) inner_angles.push_back(angle(p, hub));
  const double minute_inner = n_far * (0.30 / 0.26);
  int hour = -1, overlap = 0;
  double best = 0;
  for (int h = 0; h < 12; ++h) {
    const double expected = wrap((h + minute / 60.0) * 2 * M_PI / 12);
    if (angular_distance(expected, minute_angle) < kHandWindow) {
      overlap = h;
      continue;
    }
    double n = 0;
    for (double a : inner_angles) n += angular_distance(a, expected) < kHandWindow;
    if (n > best) best = n, hour = h;
  }
  if (hour < 0 || best < std::max(2.0, 0.35 * minute_inner)) hour = overlap;
  return hal::ClockTime{hour == 0 ? 12 : hour, minute};
}

}  // namespace dvlc::onboard
