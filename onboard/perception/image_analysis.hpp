#pragma once
// Pixel-level analysis the built-in reasoner does in place of a VLM: blobs of
// reserved class colours, a closed door panel, and reading the mini-map's
// legend back from its pixels. Pure functions on hal::Image.
#include <optional>
#include <string>
#include <vector>

#include "hal/object_vocabulary.hpp"
#include "hal/types.hpp"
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
// pixels; -1 where unreachable. Size width*height.
std::vector<float> pixel_distances(const hal::Image& minimap, int u, int v);

}  // namespace dvlc::onboard
