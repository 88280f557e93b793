#pragma once
// Connected components of a label image (one small label, 0..127, per pixel,
// -1 for none), 8-neighbour, with small gaps bridged: two pixels of the same
// label on one row or one column are joined when only unlabelled pixels
// (at most `max_gap` of them) lie between them. This is what lets a blob
// survive label text drawn across it. Used by the colour-blob finder and the
// mini-map reader; pure and allocation-bounded (O(width*height)).
#include <cstdint>
#include <vector>

namespace dvlc::onboard {

struct PixelComponent {
  int label = -1;
  int u_min = 0, v_min = 0, u_max = 0, v_max = 0;  // inclusive pixel bounds
  int pixels = 0;
  double sum_u = 0, sum_v = 0;  // for the centroid
  double centre_u() const { return 0.5 * (u_min + u_max); }
  double centre_v() const { return 0.5 * (v_min + v_max); }
};

// `labels` has width*height entries, row-major. Components with fewer than
// `min_pixels` pixels are dropped. The result is ordered by the first pixel
// of each component in row-major order (deterministic).
std::vector<PixelComponent> label_components(const std::vector<int8_t>& labels, int width, int height,
                                             int max_gap, int min_pixels);

}  // namespace dvlc::onboard
