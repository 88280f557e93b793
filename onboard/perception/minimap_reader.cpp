// Reading the mini-map legend back from its pixels, and geodesic pixel
// distances over its explored space.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

#include "onboard/mapping/minimap_legend.hpp"
#include "onboard/perception/image_analysis.hpp"
#include "onboard/perception/pixel_components.hpp"

namespace dvlc::onboard {

namespace {

// Labels of the mini-map label image: candidate ids are 0..kMaxCandidateId,
// the marker kinds come after.
constexpr int8_t kLabelSelf = minimap::kMaxCandidateId + 1;
constexpr int8_t kLabelTeammate = kLabelSelf + 1;
constexpr int8_t kLabelTeammateTarget = kLabelSelf + 2;
constexpr int8_t kLabelSelfTarget = kLabelSelf + 3;

bool near(hal::Rgb a, hal::Rgb b, int tol) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

hal::Rgb pixel(const hal::Image& img, size_t i) {
  const uint8_t* p = img.rgb.data() + 3 * i;
  return {p[0], p[1], p[2]};
}

int8_t minimap_label(hal::Rgb c) {
  if (minimap::is_candidate_pixel(c)) return c.r;
  if (near(c, minimap::kSelf, kMinimapTolerance)) return kLabelSelf;
  if (near(c, minimap::kTeammate, kMinimapTolerance)) return kLabelTeammate;
  if (near(c, minimap::kTeammateTarget, kMinimapTolerance)) return kLabelTeammateTarget;
  if (near(c, minimap::kSelfTarget, kMinimapTolerance)) return kLabelSelfTarget;
  return -1;
}

bool valid_image(const hal::Image& img) {
  return !img.empty() && img.rgb.size() >= static_cast<size_t>(img.width) * img.height * 3;
}

MinimapReading::Mark mark_of(const PixelComponent& c, int id) {
  return {id, static_cast<int>(std::lround(c.centre_u())), static_cast<int>(std::lround(c.centre_v()))};
}

bool top_left_first(const MinimapReading::Mark& a, const MinimapReading::Mark& b) {
  return a.v != b.v ? a.v < b.v : a.u < b.u;
}

}  // namespace

MinimapReading read_minimap(const hal::Image& img) {
  MinimapReading out;
  if (!valid_image(img)) return out;
  const size_t n = static_cast<size_t>(img.width) * img.height;
  std::vector<int8_t> labels(n);
  // Runs of one colour are the rule (walls, explored and unknown space): the
  // label of the previous pixel is reused when the colour repeats.
  hal::Rgb last{255, 255, 255};
  int8_t last_label = minimap_label(last);
  for (size_t i = 0; i < n; ++i) {
    const hal::Rgb c = pixel(img, i);
    if (!(c == last)) {
      last = c;
      last_label = minimap_label(c);
    }
    labels[i] = last_label;
  }
  // Digits over a square and crosses over a circle leave gaps of a few pixels.
  const auto comps = label_components(labels, img.width, img.height, kBlobMaxGap, kMinimapMinPixels);

  // Candidates: per id, the largest component plus any other component of
  // the same id within one square's size of it (a square cut by its digits).
  std::array<int, minimap::kMaxCandidateId + 1> largest;
  largest.fill(-1);
  for (size_t k = 0; k < comps.size(); ++k) {
    const int l = comps[k].label;
    if (l > minimap::kMaxCandidateId) continue;
    if (largest[l] < 0 || comps[k].pixels > comps[largest[l]].pixels) largest[l] = static_cast<int>(k);
  }
  const int reach = 2 * minimap::kCandidateHalfSize + 1;
  for (int id = 0; id <= minimap::kMaxCandidateId; ++id) {
    if (largest[id] < 0) continue;
    PixelComponent box = comps[largest[id]];
    for (const auto& c : comps) {
      if (c.label != id) continue;
      if (std::abs(c.centre_u() - comps[largest[id]].centre_u()) > reach ||
          std::abs(c.centre_v() - comps[largest[id]].centre_v()) > reach)
        continue;
      box.u_min = std::min(box.u_min, c.u_min);
      box.v_min = std::min(box.v_min, c.v_min);
      box.u_max = std::max(box.u_max, c.u_max);
      box.v_max = std::max(box.v_max, c.v_max);
    }
    out.candidates.push_back(mark_of(box, id));
  }

  const PixelComponent* self = nullptr;
  const PixelComponent* self_target = nullptr;
  for (const auto& c : comps) {
    if (c.label == kLabelSelf && (!self || c.pixels > self->pixels)) self = &c;
    if (c.label == kLabelSelfTarget && (!self_target || c.pixels > self_target->pixels)) self_target = &c;
    if (c.label == kLabelTeammate) out.teammates.push_back(mark_of(c, -1));
    if (c.label == kLabelTeammateTarget) out.teammate_targets.push_back(mark_of(c, -1));
  }
  if (self) out.self = mark_of(*self, -1);
  if (self_target) out.self_target = mark_of(*self_target, -1);
  std::sort(out.teammates.begin(), out.teammates.end(), top_left_first);
  std::sort(out.teammate_targets.begin(), out.teammate_targets.end(), top_left_first);
  return out;
}

std::vector<float> pixel_distances(const hal::Image& img, int u0, int v0) {
  const int w = img.width, h = img.height;
  std::vector<float> dist(valid_image(img) ? static_cast<size_t>(w) * h : 0, -1.0f);
  if (dist.empty() || u0 < 0 || v0 < 0 || u0 >= w || v0 >= h) return dist;

  // Flags on a grid padded by one impassable pixel on every side (no bounds
  // checks); distances are kept in the output itself (INFINITY until
  // reached). Each queue entry carries both indices, which move in step.
  // Memory is the output plus one byte per pixel.
  constexpr uint8_t kPassable = 1, kSettled = 2;
  const int pw = w + 2;
  std::vector<uint8_t> flags(static_cast<size_t>(pw) * (h + 2), 0);
  const auto passable = [](hal::Rgb c) {
    return c == minimap::kExplored || near(c, minimap::kExplored, kMinimapTolerance) || minimap_label(c) >= 0;
  };
  hal::Rgb last{255, 255, 255};  // runs of one colour: the previous pixel's answer is reused
  bool last_pass = passable(last);
  for (int v = 0; v < h; ++v) {
    const uint8_t* row = img.at(0, v);
    uint8_t* frow = flags.data() + static_cast<size_t>(v + 1) * pw + 1;
    for (int u = 0; u < w; ++u) {
      const hal::Rgb c{row[3 * u], row[3 * u + 1], row[3 * u + 2]};
      if (!(c == last)) {
        last = c;
        last_pass = passable(c);
      }
      frow[u] = last_pass ? kPassable : 0;
    }
  }
  std::fill(dist.begin(), dist.end(), INFINITY);
  struct Entry {
    int padded, plain;
  };
  const Entry start{(v0 + 1) * pw + (u0 + 1), v0 * w + u0};
  flags[start.padded] = kPassable;

  // Dijkstra with buckets one pixel wide: every edge costs >= 1, so a node
  // popped from bucket k cannot be improved by another node of bucket k and
  // each bucket is final when it is processed. Edges cost < 2, so three
  // rotating buckets suffice. Stale entries are skipped.
  constexpr float kDiag = 1.41421356f;
  const std::array<Entry, 4> straight{{{1, 1}, {-1, -1}, {pw, w}, {-pw, -w}}};
  // A diagonal step, and the padded offsets of its two orthogonal neighbours.
  struct Diagonal {
    Entry step;
    int side_a, side_b;
  };
  const std::array<Diagonal, 4> diagonal{{{{pw + 1, w + 1}, 1, pw},
                                          {{pw - 1, w - 1}, -1, pw},
                                          {{-pw + 1, -w + 1}, 1, -pw},
                                          {{-pw - 1, -w - 1}, -1, -pw}}};
  std::array<std::vector<Entry>, 3> buckets;
  for (auto& b : buckets) b.reserve(4 * static_cast<size_t>(w + h));
  dist[start.plain] = 0;
  buckets[0].push_back(start);
  size_t pending = 1;
  const auto relax = [&](Entry n, float nd) {
    if (flags[n.padded] != kPassable || nd >= dist[n.plain]) return;  // blocked, settled, or no better
    dist[n.plain] = nd;
    buckets[static_cast<size_t>(nd) % 3].push_back(n);
    ++pending;
  };
  for (size_t k = 0; pending > 0; ++k) {
    auto& bucket = buckets[k % 3];
    for (size_t q = 0; q < bucket.size(); ++q) {
      const Entry e = bucket[q];
      --pending;
      if (flags[e.padded] & kSettled) continue;  // stale: settled from a lower bucket
      flags[e.padded] |= kSettled;
      const float d = dist[e.plain];
      for (const Entry& s : straight) relax({e.padded + s.padded, e.plain + s.plain}, d + 1.0f);
      for (const auto& s : diagonal)
        if ((flags[e.padded + s.side_a] | flags[e.padded + s.side_b]) & kPassable)
          relax({e.padded + s.step.padded, e.plain + s.step.plain}, d + kDiag);
    }
    bucket.clear();
  }
  for (float& x : dist)
    if (!std::isfinite(x)) x = -1.0f;
  return dist;
}

float pixel_distance_near(const std::vector<float>& dist, int width, int height, int u, int v, int radius) {
  float best = -1.0f;
  if (dist.size() < static_cast<size_t>(width) * height) return best;
  for (int vv = std::max(0, v - radius); vv <= std::min(height - 1, v + radius); ++vv)
    for (int uu = std::max(0, u - radius); uu <= std::min(width - 1, u + radius); ++uu) {
      const float d = dist[static_cast<size_t>(vv) * width + uu];
      if (d >= 0 && (best < 0 || d < best)) best = d;
    }
  return best;
}

}  // namespace dvlc::onboard
