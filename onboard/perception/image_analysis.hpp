#pragma once
// Pixel-level analysis the built-in reasoner does in place of a VLM: blobs of
// reserved class colours, a closed door panel, and reading the mini-map's
// legend back from its pixels. Pure functions on hal::Image.
//
// Boxes are in pixel coordinates, half-open: a blob covering columns
// u0..u1 (inclusive) has x_min = u0, x_max = u1 + 1, so width() is its pixel
// width; likewise rows. Mini-map marks are pixel indices (u column, v row).
#include <optional>
#include <string>
#include <vector>

#include "hal/object_vocabulary.hpp"
#include "hal/types.hpp"
#include "onboard/mapping/minimap_legend.hpp"
#include "onboard/reasoning/contracts.hpp"

namespace dvlc::onboard {

struct ColourBlob {
  const hal::ObjectClass* cls = nullptr;  // null for door blobs
  std::string name;                       // class name, or "closed door" / "door handle" / "open door"
  BoundingBox box;
  int pixels = 0;
};

// Connected components (8-neighbour, small gaps bridged) of pixels within
// `tolerance` of a reserved colour; blobs smaller than min_pixels dropped.
// A gap is up to kBlobMaxGap non-reserved pixels on a row or a column
// between two pixels of the same colour (label text drawn across an
// object). Ordered by pixel count, largest first (ties: top-left first).
constexpr int kBlobMaxGap = 4;
std::vector<ColourBlob> find_colour_blobs(const hal::Image& img, int min_pixels = 12, int tolerance = 10);

// The largest closed-door panel whose blob covers a doorway-like region
// (taller than wide, min size), with the handle blob inside it when visible.
struct DoorSighting {
  BoundingBox panel;
  std::optional<BoundingBox> handle;
  int pixels = 0;
};
std::optional<DoorSighting> find_closed_door(const hal::Image& img, int min_pixels = 150);

// What the mini-map's pixels say: candidate squares and their ids, own
// position, teammates, targets, and which pixels are explored free space.
// Each mark is the centre of its connected component's bounding box (the
// square's, cross's or circle's centre, even with digits drawn over it).
// Colours are matched within kMinimapTolerance per channel; components
// under kMinimapMinPixels are ignored. One candidate per id (its largest
// square); candidates ordered by id, the others top-left first.
constexpr int kMinimapTolerance = 8;
constexpr int kMinimapMinPixels = 5;
struct MinimapReading {
  struct Mark {
    int id = -1;  // candidate id; -1 for robots and targets
    int u = 0, v = 0;
  };
  std::vector<Mark> candidates;
  std::optional<Mark> self;
  std::vector<Mark> teammates;
  std::vector<Mark> teammate_targets;
  std::optional<Mark> self_target;
};
MinimapReading read_minimap(const hal::Image& minimap);

// Geodesic distance in pixels from (u, v) over explored (pink) and marker
// pixels; -1 where unreachable. Size width*height, index v*width+u.
// 8-neighbour moves, diagonals cost sqrt(2) and may not squeeze between two
// blocked orthogonal neighbours (no crossing a one-pixel diagonal wall).
// The start pixel counts as passable whatever its colour; a start outside
// the image gives all -1. Exact (bucketed Dijkstra), O(width*height).
std::vector<float> pixel_distances(const hal::Image& minimap, int u, int v);

// The smallest non-negative distance of `dist` (from pixel_distances) within
// `radius` pixels (Chebyshev) of (u, v), -1 when none: a candidate's centre
// may be a digit pixel, which is not passable.
float pixel_distance_near(const std::vector<float>& dist, int width, int height, int u, int v,
                          int radius = minimap::kCandidateHalfSize);

}  // namespace dvlc::onboard
