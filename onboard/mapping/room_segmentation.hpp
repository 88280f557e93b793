#pragma once
// Morphological room segmentation of the explored map (OpenCV inside the
// .cpp): free space is eroded until narrow passages (doorways) part, the
// remaining blobs are the room seeds, and every free cell is given the label
// of the nearest seed it reaches. Each region keeps the scene description
// nearest to it.
#include <optional>
#include <string>
#include <vector>

#include "onboard/mapping/grid_map.hpp"

namespace dvlc::onboard {

struct RoomSegConfig {
  double door_width = 1.5;   // passages narrower than this split regions (m)
  double min_room_area = 3.0;  // m^2; smaller blobs are not rooms
  // Also segment, at a body's scale, the space no wider than a doorway
  // anywhere (see room_segmentation.cpp, step 5). For telling what a room is
  // and whether a robot is in it; not for exploration candidates, which
  // need the space beyond the rooms left unlabelled (a room seen only
  // through its doorway would look explored).
  bool narrow_regions = false;
};

struct RoomRegion {
  int id = 0;
  int min_x = 0, min_y = 0, max_x = 0, max_y = 0;  // bounding rectangle, cells
  hal::Vec2 centroid;  // world
  double area_m2 = 0;
  std::string description;  // nearest scene description, "" if none
  hal::Vec2 description_at;  // where that description was made
  std::vector<double> description_bearings;  // its photos' camera axes (world, rad), by photo index
  std::string area_type;    // classification (Unknown until classified)
};

struct RoomSegmentation {
  std::vector<RoomRegion> rooms;
  std::vector<int> labels;  // per grid cell: room id, or -1
  int label_at(const GridMap& g, CellIndex c) const { return g.in_bounds(c) ? labels[g.index(c)] : -1; }
  // The label at c or, where c is in no room (an object's own cells, a
  // wall), the label of the nearest labelled cell within radius_m (ties: the
  // first in row order of the nearest ring); -1 when there is none.
  int label_near(const GridMap& g, CellIndex c, double radius_m) const;
  // The region a camera at `from` looks into along `bearing`: the label of
  // the last cell short of the first occupied one, within reach_m (the
  // near part of a photo tells whose it is: from a doorway, the room behind
  // or the room ahead). -1 for an unlabelled cell there (a doorway, the
  // unknown).
  int region_ahead(const GridMap& g, hal::Vec2 from, double bearing, double reach_m) const;
  // True when cell c is in room `room` and no free cell of another label lies
  // in sight (no occupied cell between) within margin_m of it: a robot there
  // has entered the room, it is not standing in a doorway that the region
  // happens to reach past. The room behind a thin wall does not count, unless
  // `through_walls` (then c is also margin_m clear of the walls it shares
  // with other explored rooms: a goal in the room's open middle).
  bool well_inside(const GridMap& g, CellIndex c, int room, double margin_m, bool through_walls = false) const;
  // The free cell of `region` well inside it (as above) nearest `from`, the
  // first in row order among equally near ones, and farther than avoid_m
  // from every point of `avoid` (places already looked from); none when no
  // cell is.
  std::optional<CellIndex> nearest_well_inside(const GridMap& g, const RoomRegion& region, CellIndex from,
                                               double margin_m, bool through_walls,
                                               const std::vector<hal::Vec2>& avoid = {}, double avoid_m = 0) const;
};

RoomSegmentation segment_rooms(const GridMap& map, const RoomSegConfig& cfg);

// Gives every room the description whose position is nearest to it (within
// the room, or the closest room when none is inside).
struct PlacedDescription {
  hal::Vec2 position;
  std::string description;
  std::vector<double> photo_bearings;  // camera axis of each photo (world, rad), by index; may be empty
};
void attach_descriptions(const GridMap& map, RoomSegmentation& seg, const std::vector<PlacedDescription>& d);

}  // namespace dvlc::onboard
