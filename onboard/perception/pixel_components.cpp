#include "onboard/perception/pixel_components.hpp"

#include <algorithm>
#include <numeric>

namespace dvlc::onboard {

namespace {

// Horizontal runs of one label; a run may span bridged gaps on its row.
struct Run {
  int v = 0, u0 = 0, u1 = 0;  // inclusive columns
  int label = -1;
  int pixels = 0;
  double sum_u = 0;
};

class DisjointSets {
 public:
  int add() {
    parent_.push_back(static_cast<int>(parent_.size()));
    return parent_.back();
  }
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
    parent_[a] = b;  // the earlier run stays the root: components keep row-major order
  }

 private:
  std::vector<int> parent_;
};

// The last labelled pixel seen in a column while scanning rows downwards.
struct ColumnMark {
  int v = -1000000;
  int run = -1;
  int label = -1;
};

}  // namespace

// Works on runs rather than pixels so that memory is O(width + runs): on
// some hosts a fresh page costs more than the whole scan.
std::vector<PixelComponent> label_components(const std::vector<int8_t>& labels, int width, int height,
                                             int max_gap, int min_pixels) {
  std::vector<PixelComponent> out;
  if (width <= 0 || height <= 0 || labels.size() < static_cast<size_t>(width) * height) return out;
  std::vector<Run> runs;
  DisjointSets sets;
  std::vector<ColumnMark> last(static_cast<size_t>(width));
  const auto link_column = [&](int u, int v, int run, int label) {
    // Same column, above: adjacent, or across at most max_gap unlabelled pixels.
    const ColumnMark& m = last[u];
    if (m.label == label && v - m.v - 1 <= max_gap) sets.unite(run, m.run);
  };
  const auto link_diagonal = [&](int u, int v, int run, int label) {
    if (u < 0 || u >= width) return;
    const ColumnMark& m = last[u];
    if (m.v == v - 1 && m.label == label) sets.unite(run, m.run);
  };

  for (int v = 0; v < height; ++v) {
    const int8_t* row = labels.data() + static_cast<size_t>(v) * width;
    int u = 0;
    int prev_run = -1;  // the previous run on this row, for gap bridging
    while (u < width) {
      if (row[u] < 0) {
        ++u;
        continue;
      }
      const int label = row[u];
      int end = u;
      while (end + 1 < width && row[end + 1] == label) ++end;
      const int id = sets.add();
      runs.push_back({v, u, end, label, end - u + 1, 0.5 * (u + end) * (end - u + 1)});
      if (prev_run >= 0) {
        const Run& p = runs[prev_run];
        if (p.label == label && u - p.u1 - 1 <= max_gap) sets.unite(id, prev_run);
      }
      for (int c = u; c <= end; ++c) {
        link_column(c, v, id, label);
        link_diagonal(c - 1, v, id, label);
        link_diagonal(c + 1, v, id, label);
      }
      prev_run = id;
      u = end + 1;
    }
    // Update the column marks after the whole row (diagonals look at v-1 only).
    for (int r = static_cast<int>(runs.size()) - 1; r >= 0 && runs[r].v == v; --r)
      for (int c = runs[r].u0; c <= runs[r].u1; ++c) last[c] = {v, r, runs[r].label};
  }

  std::vector<int> slot(runs.size(), -1);
  std::vector<PixelComponent> comps;
  for (size_t r = 0; r < runs.size(); ++r) {
    const Run& run = runs[r];
    const int root = sets.find(static_cast<int>(r));
    if (slot[root] < 0) {
      slot[root] = static_cast<int>(comps.size());
      PixelComponent c;
      c.label = run.label;
      c.u_min = run.u0;
      c.u_max = run.u1;
      c.v_min = c.v_max = run.v;
      comps.push_back(c);
    }
    PixelComponent& c = comps[slot[root]];
    c.u_min = std::min(c.u_min, run.u0);
    c.u_max = std::max(c.u_max, run.u1);
    c.v_min = std::min(c.v_min, run.v);
    c.v_max = std::max(c.v_max, run.v);
    c.pixels += run.pixels;
    c.sum_u += run.sum_u;
    c.sum_v += static_cast<double>(run.v) * run.pixels;
  }
  for (auto& c : comps)
    if (c.pixels >= min_pixels) out.push_back(c);
  return out;
}

}  // namespace dvlc::onboard
