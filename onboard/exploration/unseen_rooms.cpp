#include "onboard/exploration/unseen_rooms.hpp"

#include <optional>

namespace dvlc::onboard {

namespace {

// The free cell of region `r` that is `margin_m` inside it (clear of the
// walls it shares with other rooms too) nearest its centroid.
std::optional<hal::Vec2> room_viewpoint(const GridMap& map, const RoomSegmentation& seg, const RoomRegion& r,
                                        double margin_m) {
  const CellIndex cc = map.to_cell(r.centroid.x, r.centroid.y);
  long best = -1;
  CellIndex pick{-1, -1};
  for (int y = r.min_y; y <= r.max_y; ++y)
    for (int x = r.min_x; x <= r.max_x; ++x) {
      const CellIndex c{x, y};
      const long d = static_cast<long>(x - cc.x) * (x - cc.x) + static_cast<long>(y - cc.y) * (y - cc.y);
      if (best >= 0 && d >= best) continue;
      if (seg.label_at(map, c) != r.id || map.at(c) != Cell::Free || !seg.well_inside(map, c, r.id, margin_m, true))
        continue;
      best = d;
      pick = c;
    }
  if (best < 0) return std::nullopt;
  return map.to_world(pick);
}

}  // namespace

std::vector<UnseenRoom> unseen_rooms(const GridMap& map, const RoomSegmentation& rooms,
                                     const std::vector<hal::Vec2>& looked_from, double looked_margin_m,
                                     double viewpoint_margin_m) {
  std::vector<UnseenRoom> out;
  for (const auto& r : rooms.rooms) {
    bool looked = false;
    for (const auto& p : looked_from)
      looked = looked || rooms.well_inside(map, map.to_cell(p.x, p.y), r.id, looked_margin_m);
    if (looked) continue;
    if (const auto vp = room_viewpoint(map, rooms, r, viewpoint_margin_m)) out.push_back({r.id, *vp});
  }
  return out;
}

}  // namespace dvlc::onboard
