#pragma once
// Appearance attributes of objects: the colour words a scenario object may
// carry (`color: red`) and the shade the simulated camera paints them in (the
// object's upper band; the rest keeps its reserved class colour). Every shade
// is dark (no channel above 90) so it is never a reserved colour
// (is_reserved_colour needs a channel of 90 or more) and never taken for a
// class; it is saturated, so it is never a wall, floor or ceiling shade.
// Also the clock times objects may show (`shows: "3:40"`).
#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

#include "hal/object_vocabulary.hpp"

namespace dvlc::hal {

struct AttributeColour {
  std::string_view name;
  Rgb shade;
};

inline constexpr AttributeColour kAttributeColours[] = {
    {"red", {88, 8, 8}},    {"orange", {88, 44, 0}}, {"yellow", {78, 78, 0}}, {"green", {8, 80, 8}},
    {"cyan", {0, 70, 80}},  {"blue", {10, 10, 88}},  {"purple", {56, 0, 88}}, {"pink", {88, 0, 54}},
};

// The colour a colour text names: its last word ("dark red" -> red).
inline const AttributeColour* find_attribute_colour(std::string_view name) {
  if (const auto space = name.find_last_of(' '); space != std::string_view::npos) name = name.substr(space + 1);
  if (name == "magenta") name = "pink";
  if (name == "violet") name = "purple";
  for (const auto& c : kAttributeColours)
    if (c.name == name) return &c;
  return nullptr;
}

// The attribute colour a pixel is painted in, within `tolerance` per channel.
inline const AttributeColour* attribute_colour_of(Rgb c, int tolerance = 14) {
  const AttributeColour* best = nullptr;
  int best_d = tolerance + 1;
  for (const auto& a : kAttributeColours) {
    const int d = std::max({std::abs(a.shade.r - c.r), std::abs(a.shade.g - c.g), std::abs(a.shade.b - c.b)});
    if (d < best_d) best_d = d, best = &a;
  }
  return best;
}

// A time on a 12-hour dial: "3:40", "12:05", "10:10".
struct ClockTime {
  int hour = 12;   // 1..12
  int minute = 0;  // 0..59
  int minutes_of_dial() const { return (hour % 12) * 60 + minute; }  // 0..719
};

inline std::optional<ClockTime> parse_clock_time(std::string_view s) {
  const auto colon = s.find(':');
  if (colon == std::string_view::npos || colon == 0 || colon > 2 || s.size() != colon + 3) return std::nullopt;
  int h = 0, m = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    if (i == colon) continue;
    if (s[i] < '0' || s[i] > '9') return std::nullopt;
    (i < colon ? h : m) = (i < colon ? h : m) * 10 + (s[i] - '0');
  }
  if (h < 0 || h > 12 || m > 59) return std::nullopt;
  if (h == 0) h = 12;
  return ClockTime{h, m};
}

// Minutes between two dial times, the short way round the 12-hour dial.
inline int dial_difference(ClockTime a, ClockTime b) {
  const int d = std::abs(a.minutes_of_dial() - b.minutes_of_dial());
  return std::min(d, 720 - d);
}

inline std::string to_string(ClockTime t) {
  return std::to_string(t.hour) + ":" + (t.minute < 10 ? "0" : "") + std::to_string(t.minute);
}

}  // namespace dvlc::hal
