#pragma once
// Synthetic images and requests for the reasoning tests.
#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "hal/object_vocabulary.hpp"
#include "hal/types.hpp"
#include "onboard/reasoning/contracts.hpp"

namespace dvlc::onboard::test {

inline hal::Image blank(int w, int h, hal::Rgb c = {128, 128, 128}) {
  hal::Image img;
  img.width = w;
  img.height = h;
  img.rgb.resize(static_cast<size_t>(w) * h * 3);
  for (size_t i = 0; i < img.rgb.size(); i += 3) {
    img.rgb[i] = c.r;
    img.rgb[i + 1] = c.g;
    img.rgb[i + 2] = c.b;
  }
  return img;
}

inline void fill(hal::Image& img, int u0, int v0, int u1, int v1, hal::Rgb c) {  // [u0,u1) x [v0,v1)
  for (int v = std::max(0, v0); v < std::min(img.height, v1); ++v)
    for (int u = std::max(0, u0); u < std::min(img.width, u1); ++u) {
      uint8_t* p = img.at(u, v);
      p[0] = c.r;
      p[1] = c.g;
      p[2] = c.b;
    }
}

inline hal::Rgb class_colour(const char* name) { return hal::find_object_class(name)->colour; }

inline std::set<std::string> keys(const Json& j) {
  std::set<std::string> k;
  for (auto it = j.begin(); it != j.end(); ++it) k.insert(it.key());
  return k;
}

// Words as a reader counts them: whitespace-separated.
inline size_t word_count(const std::string& s) {
  size_t n = 0;
  bool in = false;
  for (char c : s) {
    const bool sp = c == ' ' || c == '\n' || c == '\t';
    if (!sp && !in) ++n;
    in = !sp;
  }
  return n;
}

inline std::vector<RobotDescription> home_team() {
  return {{0, "drone", "quadcopter with cameras and a lidar", {"search", "fly"}},
          {1, "drone", "quadcopter with cameras and a lidar", {"search", "fly"}},
          {2, "mobile_manipulator", "wheeled base with an arm", {"search", "navigate", "open_door", "pick_up", "place"}}};
}

}  // namespace dvlc::onboard::test
