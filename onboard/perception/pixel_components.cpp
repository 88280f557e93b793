#include "onboard/perception/pixel_components.hpp"

#include <algorithm>
#include <numeric>

namespace dvlc::onboard {

namespace {

class DisjointSets {
 public:
  explicit DisjointSets(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int a) {
    while (parent_[a] != a) {
      parent_[a] = parent_[parent_[a]];
      a = parent_[a];
    }
    return a;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (a < b) std::swap(a, b);
    parent_[a] = b;  // the smaller index (earlier pixel) stays the root
  }

 private:
  std::vector<int> parent_;
};

}  // namespace

std::vector<PixelComponent> label_components(const std::vector<int16_t>& labels, int width, int height,
                                             int max_gap, int min_pixels) {
  std::vector<PixelComponent> out;
  if (width <= 0 || height <= 0 || labels.size() < static_cast<size_t>(width) * height) return out;
  const auto at = [&](int u, int v) { return labels[static_cast<size_t>(v) * width + u]; };
  DisjointSets sets(static_cast<size_t>(width) * height);

  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const int16_t l = at(u, v);
      if (l < 0) continue;
      const int p = v * width + u;
      // 8-neighbour links forward (right, and the three below).
      if (u + 1 < width && at(u + 1, v) == l) sets.unite(p, p + 1);
      if (v + 1 < height) {
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du;
          if (uu >= 0 && uu < width && at(uu, v + 1) == l) sets.unite(p, p + width + du);
        }
      }
      // Gap bridging along the row: skip unlabelled pixels up to max_gap.
      if (u + 1 < width && at(u + 1, v) < 0) {
        for (int uu = u + 2; uu < width && uu - u - 1 <= max_gap; ++uu) {
          const int16_t m = at(uu, v);
          if (m < 0) continue;
          if (m == l) sets.unite(p, v * width + uu);
          break;
        }
      }
      // ... and along the column.
      if (v + 1 < height && at(u, v + 1) < 0) {
        for (int vv = v + 2; vv < height && vv - v - 1 <= max_gap; ++vv) {
          const int16_t m = at(u, vv);
          if (m < 0) continue;
          if (m == l) sets.unite(p, vv * width + u);
          break;
        }
      }
    }
  }

  // Gather: root pixel -> component slot, in order of the roots' first pixel.
  std::vector<int> slot(static_cast<size_t>(width) * height, -1);
  std::vector<PixelComponent> comps;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const int16_t l = at(u, v);
      if (l < 0) continue;
      const int root = sets.find(v * width + u);
      int& s = slot[root];
      if (s < 0) {
        s = static_cast<int>(comps.size());
        PixelComponent c;
        c.label = l;
        c.u_min = c.u_max = u;
        c.v_min = c.v_max = v;
        comps.push_back(c);
      }
      PixelComponent& c = comps[s];
      c.u_min = std::min(c.u_min, u);
      c.u_max = std::max(c.u_max, u);
      c.v_min = std::min(c.v_min, v);
      c.v_max = std::max(c.v_max, v);
      ++c.pixels;
      c.sum_u += u;
      c.sum_v += v;
    }
  }
  for (auto& c : comps)
    if (c.pixels >= min_pixels) out.push_back(c);
  return out;
}

}  // namespace dvlc::onboard
