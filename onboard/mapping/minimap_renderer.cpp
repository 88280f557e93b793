// The 640x480 mini-map. The grid's whole extent is fitted into the image with
// one uniform scale, centred; world +y points up in the image.
//
// Candidate squares are filled with candidate_colour(id) and their number is
// printed in black on a small white tag beside the square (never on it), so
// the square stays the pure legend colour and the id can be read both from
// the digits and from the red channel.
#include "onboard/mapping/minimap_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "onboard/mapping/minimap_legend.hpp"

namespace dvlc::onboard {
namespace {

using minimap::kHeight;
using minimap::kWidth;

struct Layout {
  double scale = 1, off_u = 0, off_v = 0;  // pixels per cell, margins
};

Layout layout_of(const GridSpec& g) {
  Layout l;
  const int w = std::max(1, g.width), h = std::max(1, g.height);
  l.scale = std::min(static_cast<double>(kWidth) / w, static_cast<double>(kHeight) / h);
  l.off_u = (kWidth - w * l.scale) / 2;
  l.off_v = (kHeight - h * l.scale) / 2;
  return l;
}

// A 3x5 bitmap font: digits and 'R' (room ids). Each row is 3 bits, MSB left.
constexpr std::array<std::array<uint8_t, 5>, 11> kGlyphs{{
    {7, 5, 5, 5, 7},  // 0
    {2, 6, 2, 2, 7},  // 1
    {7, 1, 7, 4, 7},  // 2
    {7, 1, 7, 1, 7},  // 3
    {5, 5, 7, 1, 1},  // 4
    {7, 4, 7, 1, 7},  // 5
    {7, 4, 7, 5, 7},  // 6
    {7, 1, 2, 2, 2},  // 7
    {7, 5, 7, 5, 7},  // 8
    {7, 5, 7, 1, 7},  // 9
    {6, 5, 6, 5, 5},  // R
}};

class Canvas {
 public:
  explicit Canvas(hal::Image& img) : img_(img) {}
  void put(int u, int v, hal::Rgb c) {
    if (u < 0 || v < 0 || u >= img_.width || v >= img_.height) return;
    uint8_t* p = img_.at(u, v);
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }
  void fill(int u0, int v0, int u1, int v1, hal::Rgb c) {
    for (int v = v0; v <= v1; ++v)
      for (int u = u0; u <= u1; ++u) put(u, v, c);
  }
  // Text of glyph indices at (u, v) top-left, `scale` pixels per font pixel.
  void text(const std::string& s, int u, int v, int scale, hal::Rgb c) {
    for (char ch : s) {
      const int gi = ch == 'R' ? 10 : (ch >= '0' && ch <= '9' ? ch - '0' : -1);
      if (gi >= 0) {
        const auto& g = kGlyphs[static_cast<size_t>(gi)];
        for (int row = 0; row < 5; ++row)
          for (int col = 0; col < 3; ++col)
            if (g[static_cast<size_t>(row)] & (4 >> col))
              fill(u + col * scale, v + row * scale, u + col * scale + scale - 1, v + row * scale + scale - 1, c);
      }
      u += 4 * scale;
    }
  }
  static int text_width(const std::string& s, int scale) { return static_cast<int>(s.size()) * 4 * scale - scale; }
  void cross(int u, int v, hal::Rgb c) {
    constexpr int kArm = 4;  // 9 px across
    for (int t = -kArm; t <= kArm; ++t)
      for (int k = -1; k <= 1; ++k) {
        put(u + t, v + k, c);
        put(u + k, v + t, c);
      }
  }
  void ring(int u, int v, hal::Rgb c) {
    constexpr double kR = 7.0;
    for (int dv = -8; dv <= 8; ++dv)
      for (int du = -8; du <= 8; ++du) {
        const double d = std::hypot(du, dv);
        if (d >= kR - 1.2 && d <= kR + 0.5) put(u + du, v + dv, c);
      }
  }

 private:
  hal::Image& img_;
};

}  // namespace

void MinimapRenderer::world_to_pixel(const GridSpec& g, hal::Vec2 p, int& u, int& v) {
  const Layout l = layout_of(g);
  const double cx = (p.x - g.origin_x) / g.resolution, cy = (p.y - g.origin_y) / g.resolution;
  u = static_cast<int>(std::floor(l.off_u + cx * l.scale));
  v = static_cast<int>(std::floor(l.off_v + (g.height - cy) * l.scale));
}

hal::Vec2 MinimapRenderer::pixel_to_world(const GridSpec& g, int u, int v) {
  const Layout l = layout_of(g);
  const double cx = (u + 0.5 - l.off_u) / l.scale, cy = g.height - (v + 0.5 - l.off_v) / l.scale;
  return {g.origin_x + cx * g.resolution, g.origin_y + cy * g.resolution};
}

hal::Image MinimapRenderer::render(const MinimapInput& in) const {
  hal::Image img;
  img.width = kWidth;
  img.height = kHeight;
  img.rgb.assign(static_cast<size_t>(kWidth) * kHeight * 3, 255);  // unknown white
  if (!in.map) return img;
  const GridMap& map = *in.map;
  const GridSpec& g = map.spec();
  const Layout l = layout_of(g);
  Canvas cv(img);

  // Map layer: each pixel takes the cell under its centre.
  std::array<int, kWidth> col_x{};
  for (int u = 0; u < kWidth; ++u) {
    const int x = static_cast<int>(std::floor((u + 0.5 - l.off_u) / l.scale));
    col_x[static_cast<size_t>(u)] = (x >= 0 && x < g.width) ? x : -1;
  }
  const std::vector<Cell>& cells = map.cells();
  for (int v = 0; v < kHeight; ++v) {
    const int y = static_cast<int>(std::floor(g.height - (v + 0.5 - l.off_v) / l.scale));
    if (y < 0 || y >= g.height) continue;
    const Cell* row = cells.data() + static_cast<size_t>(y) * g.width;
    uint8_t* px = img.at(0, v);
    for (int u = 0; u < kWidth; ++u, px += 3) {
      const int x = col_x[static_cast<size_t>(u)];
      if (x < 0) continue;
      const Cell c = row[x];
      if (c == Cell::Unknown) continue;
      const hal::Rgb& rgb = c == Cell::Free ? minimap::kExplored : minimap::kWall;
      px[0] = rgb.r;
      px[1] = rgb.g;
      px[2] = rgb.b;
    }
  }

  // Room ids, small and grey, at the centroids.
  if (in.rooms) {
    constexpr hal::Rgb kRoomText{110, 110, 110};
    for (const RoomRegion& r : in.rooms->rooms) {
      int u, v;
      world_to_pixel(g, r.centroid, u, v);
      const std::string s = "R" + std::to_string(r.id);
      cv.text(s, u - Canvas::text_width(s, 1) / 2, v - 2, 1, kRoomText);
    }
  }

  // Candidate number tags first, squares over them: a square is always pure.
  constexpr int kHalf = minimap::kCandidateHalfSize;
  constexpr int kTextScale = 2;
  for (const MinimapCandidate& c : in.candidates) {
    int u, v;
    world_to_pixel(g, c.position, u, v);
    const std::string s = std::to_string(std::clamp(c.id, 0, minimap::kMaxCandidateId));
    const int tw = Canvas::text_width(s, kTextScale), th = 5 * kTextScale;
    int tu = u + kHalf + 3;                           // right of the square
    if (tu + tw + 1 >= kWidth) tu = u - kHalf - 3 - tw;  // or left of it
    const int tv = std::clamp(v - th / 2, 1, kHeight - th - 1);
    cv.fill(tu - 1, tv - 1, tu + tw, tv + th, minimap::kUnknown);
    cv.text(s, tu, tv, kTextScale, minimap::kWall);
  }
  for (const MinimapCandidate& c : in.candidates) {
    int u, v;
    world_to_pixel(g, c.position, u, v);
    cv.fill(u - kHalf, v - kHalf, u + kHalf, v + kHalf,
            minimap::candidate_colour(std::clamp(c.id, 0, minimap::kMaxCandidateId)));
  }

  // Targets, then positions; this robot last, so it is never hidden.
  for (const MinimapTeammate& t : in.teammates) {
    if (!t.target) continue;
    int u, v;
    world_to_pixel(g, *t.target, u, v);
    cv.ring(u, v, minimap::kTeammateTarget);
  }
  for (const MinimapTeammate& t : in.teammates) {
    int u, v;
    world_to_pixel(g, t.position, u, v);
    cv.cross(u, v, minimap::kTeammate);
  }
  if (in.self_target) {
    int u, v;
    world_to_pixel(g, *in.self_target, u, v);
    cv.ring(u, v, minimap::kSelfTarget);
  }
  int u, v;
  world_to_pixel(g, in.self, u, v);
  cv.cross(u, v, minimap::kSelf);
  return img;
}

}  // namespace dvlc::onboard
