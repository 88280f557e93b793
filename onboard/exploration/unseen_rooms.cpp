#include "onboard/exploration/unseen_rooms.hpp"

namespace dvlc::onboard {

std::vector<UnseenRoom> unseen_rooms(const GridMap& map, const RoomSegmentation& rooms,
                                     const std::vector<hal::Vec2>& looked_from, double looked_margin_m,
                                     double viewpoint_margin_m) {
  std::vector<UnseenRoom> out;
  for (const auto& r : rooms.rooms) {
    bool looked = false;
    for (const auto& p : looked_from)
      looked = looked || rooms.well_inside(map, map.to_cell(p.x, p.y), r.id, looked_margin_m);
    if (looked) continue;
    // Nearest the centroid, clear of the walls it shares with other rooms.
    const CellIndex centre = map.to_cell(r.centroid.x, r.centroid.y);
    if (const auto c = rooms.nearest_well_inside(map, r, centre, viewpoint_margin_m, true))
      out.push_back({r.id, map.to_world(*c)});
  }
  return out;
}

}  // namespace dvlc::onboard
