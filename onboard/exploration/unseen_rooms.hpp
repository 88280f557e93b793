#pragma once
// Rooms that the map holds but that nobody has looked at from inside: a
// LiDAR maps a room through its doorway at once, so its frontiers close,
// while the cameras saw only what the doorway lets through (a closed door in
// its far wall, too far to be told for one). For each such room, a viewpoint
// in its open middle.
#include <vector>

#include "onboard/mapping/grid_map.hpp"
#include "onboard/mapping/room_segmentation.hpp"

namespace dvlc::onboard {

struct UnseenRoom {
  int room_id = -1;
  hal::Vec2 viewpoint;  // free, `viewpoint_margin_m` well inside the room, nearest its centroid
};

// `looked_from`: where the scene descriptions were made (by any robot). A
// room counts as looked at when one of them lies `looked_margin_m` inside it
// (a description from its doorway sees its near corner only). Rooms with no
// free cell that far inside are left out.
std::vector<UnseenRoom> unseen_rooms(const GridMap& map, const RoomSegmentation& rooms,
                                     const std::vector<hal::Vec2>& looked_from, double looked_margin_m,
                                     double viewpoint_margin_m);

}  // namespace dvlc::onboard
