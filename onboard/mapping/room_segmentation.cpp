// Morphological room segmentation.
//
// 1. Free cells form a binary mask (unknown and occupied are not free).
// 2. The mask is eroded with a disc of radius door_width / 2: every passage
//    narrower than door_width vanishes, so rooms joined by doors part.
// 3. The connected components of what remains are the room seeds.
// 4. Labels grow back from the seeds over free cells, breadth first: first
//    over the opening (cells covered by a disc centred in a seed), then, for
//    the corners a disc cannot reach, up to r + 1 steps more but only inside
//    the rectangle of the opening. A room regains its own floor up to its
//    walls but does not flood through a doorway into the next space. Free
//    cells no seed reaches stay unlabelled (-1): doorways, narrow corridors,
//    partly seen space beyond an opening.
// 5. With narrow_regions, the same once more at a body's scale, over the
//    cells still unlabelled:
//    seeds where a disc of kNarrowSeedRadiusM fits, grown over the
//    unlabelled free cells such discs cover (the opening at that scale).
//    Space no wider than a doorway anywhere (a garage with a car in it, a
//    narrow corridor or closet) is a region too; LiDAR ray fingers fanning
//    out beyond an opening are not covered, and slivers seed nothing.
// 6. Regions smaller than min_room_area are dropped.
#include "onboard/mapping/room_segmentation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace dvlc::onboard {

namespace {
// Buffers kept between calls (one set per thread): a segmentation runs at
// every decision on a map of fixed size.
constexpr double kNarrowSeedRadiusM = 0.3;

struct SegScratch {
  cv::Mat free_mask, eroded, cc, reach, narrow, narrow_cc, narrow_reach;
  std::vector<uint8_t> fl;
  std::vector<int> lab;
  std::vector<uint32_t> frontier, next;
};
}  // namespace

RoomSegmentation segment_rooms(const GridMap& map, const RoomSegConfig& cfg) {
  const int w = map.width(), h = map.height();
  const double res = map.resolution();
  RoomSegmentation out;
  out.labels.assign(static_cast<size_t>(w) * h, -1);
  if (w <= 0 || h <= 0) return out;

  thread_local SegScratch scratch;
  SegScratch& sc = scratch;
  const std::vector<Cell>& cells = map.cells();
  cv::Mat& free_mask = sc.free_mask;
  free_mask.create(h, w, CV_8U);
  for (int y = 0; y < h; ++y) {
    uint8_t* row = free_mask.ptr<uint8_t>(y);
    const Cell* c = cells.data() + static_cast<size_t>(y) * w;
    for (int x = 0; x < w; ++x) row[x] = c[x] == Cell::Free ? 255 : 0;
  }
  const int r = std::max(1, static_cast<int>(std::lround(cfg.door_width / 2.0 / res)));
  const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1));
  cv::Mat& eroded = sc.eroded;
  cv::erode(free_mask, eroded, disc, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat& cc = sc.cc;
  const int n_wide = std::max(0, cv::connectedComponents(eroded, cc, 8, CV_32S) - 1);  // label 0 is background
  cv::Mat& reach = sc.reach;
  cv::dilate(eroded, reach, disc, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));

  // The growth works on a copy padded by one cell of non-free border, so a
  // neighbour is one offset away and needs no bounds check. Bit 0 of `fl`:
  // free; bit 1: inside the opening (reach).
  const int W = w + 2;
  const size_t n_pad = static_cast<size_t>(W) * (h + 2);
  std::vector<uint8_t>& fl = sc.fl;
  std::vector<int>& lab = sc.lab;
  std::vector<uint32_t>& frontier = sc.frontier;
  std::vector<uint32_t>& next = sc.next;
  fl.assign(n_pad, 0);
  lab.assign(n_pad, -1);
  frontier.clear();
  for (int y = 0; y < h; ++y) {
    const uint8_t* fm = free_mask.ptr<uint8_t>(y);
    const uint8_t* rm = reach.ptr<uint8_t>(y);
    const int* cm = cc.ptr<int>(y);
    const size_t p0 = static_cast<size_t>(y + 1) * W + 1;
    for (int x = 0; x < w; ++x) {
      fl[p0 + x] = static_cast<uint8_t>((fm[x] ? 1 : 0) | (rm[x] ? 2 : 0));
      if (cm[x] > 0) {
        lab[p0 + x] = cm[x] - 1;
        frontier.push_back(static_cast<uint32_t>(p0 + x));
      }
    }
  }
  // Neighbour offsets in the order dy = -1..1, dx = -1..1 (the centre left out).
  struct Nb {
    int off, ox, oy;  // offset of the neighbour; of its two orthogonal cells (diagonal only, else 0)
  };
  std::array<Nb, 8> nbs{};
  {
    int k = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        nbs[static_cast<size_t>(k++)] = {dy * W + dx, dx && dy ? dx : 0, dx && dy ? dy * W : 0};
      }
  }
  // One breadth-first step from `frontier`; `allowed` decides where a label may go.
  auto grow = [&](auto&& allowed) {
    next.clear();
    for (uint32_t i : frontier) {
      const int li = lab[i];
      for (const Nb& nb : nbs) {
        const size_t j = i + nb.off;
        if (!(fl[j] & 1) || lab[j] >= 0) continue;
        if (nb.ox && !((fl[i + nb.ox] & 1) && (fl[i + nb.oy] & 1))) continue;  // no corner cutting
        if (!allowed(j, li)) continue;
        lab[j] = li;
        next.push_back(static_cast<uint32_t>(j));
      }
    }
    frontier.swap(next);
  };
  // Phase 1: the opening. Labels spread from the seeds, breadth first, over
  // the free cells that some disc centred in a seed covers.
  while (!frontier.empty()) grow([&](size_t j, int) { return (fl[j] & 2) != 0; });

  struct Box {
    int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max(), x1 = -1, y1 = -1;
  };
  std::vector<Box> box;
  // Phase 2: the corners the disc cannot reach, up to `steps` + 1 steps
  // further, but never beyond the region's rectangle: a label does not flow
  // out through a doorway into the space beyond. Only labels from `first` on
  // move, and only labelled cells next to an unlabelled free one can pass a
  // label on: the others are left out of the first frontier (the order of the
  // rest is kept, so the result is the same).
  auto fill_corners = [&](int first, int n_labels, int steps) {
    box.assign(static_cast<size_t>(n_labels), Box{});
    for (int y = 0; y < h; ++y) {
      const int* lr = lab.data() + static_cast<size_t>(y + 1) * W + 1;
      for (int x = 0; x < w; ++x) {
        if (lr[x] < first) continue;
        Box& b = box[static_cast<size_t>(lr[x])];
        b.x0 = std::min(b.x0, x);
        b.y0 = std::min(b.y0, y);
        b.x1 = std::max(b.x1, x);
        b.y1 = std::max(b.y1, y);
      }
    }
    frontier.clear();
    for (int y = 0; y < h; ++y) {
      const size_t p0 = static_cast<size_t>(y + 1) * W + 1;
      for (int x = 0; x < w; ++x) {
        const size_t i = p0 + x;
        if (lab[i] < first) continue;
        bool open = false;
        for (const Nb& nb : nbs) open = open || ((fl[i + nb.off] & 1) && lab[i + nb.off] < 0);
        if (open) frontier.push_back(static_cast<uint32_t>(i));
      }
    }
    for (int step = 0; step <= steps && !frontier.empty(); ++step)
      grow([&](size_t j, int l) {
        const Box& b = box[static_cast<size_t>(l)];
        const int x = static_cast<int>(j % W) - 1, y = static_cast<int>(j / W) - 1;
        return x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1;
      });
  };
  fill_corners(0, n_wide, r);

  // Phase 3: the space still unlabelled, at a body's scale.
  int n_seeds = n_wide;
  {
    const int rn = std::max(1, static_cast<int>(std::lround(kNarrowSeedRadiusM / res)));
    if (cfg.narrow_regions && rn < r) {
      const cv::Mat small = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * rn + 1, 2 * rn + 1));
      cv::Mat& narrow = sc.narrow;
      cv::erode(free_mask, narrow, small, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
      for (int y = 0; y < h; ++y) {
        uint8_t* row = narrow.ptr<uint8_t>(y);
        const int* lr = lab.data() + static_cast<size_t>(y + 1) * W + 1;
        for (int x = 0; x < w; ++x)
          if (lr[x] >= 0) row[x] = 0;
      }
      cv::Mat& ncc = sc.narrow_cc;
      const int n_narrow = cv::connectedComponents(narrow, ncc, 8, CV_32S) - 1;
      if (n_narrow > 0) {
        cv::Mat& nreach = sc.narrow_reach;
        cv::dilate(narrow, nreach, small, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
        frontier.clear();
        for (int y = 0; y < h; ++y) {
          const int* cm = ncc.ptr<int>(y);
          const uint8_t* rm = nreach.ptr<uint8_t>(y);
          const size_t p0 = static_cast<size_t>(y + 1) * W + 1;
          for (int x = 0; x < w; ++x) {
            if (rm[x]) fl[p0 + x] |= 4;
            if (cm[x] > 0) {
              lab[p0 + x] = n_wide + cm[x] - 1;
              frontier.push_back(static_cast<uint32_t>(p0 + x));
            }
          }
        }
        while (!frontier.empty()) grow([&](size_t j, int) { return (fl[j] & 4) != 0; });
        n_seeds += n_narrow;
        fill_corners(n_wide, n_seeds, rn);
      }
    }
  }
  if (n_seeds <= 0) return out;

  // Region statistics, size filter, renumbering in seed order.
  struct Acc {
    int count = 0, min_x = std::numeric_limits<int>::max(), min_y = std::numeric_limits<int>::max(), max_x = -1,
        max_y = -1;
    double sx = 0, sy = 0;
  };
  std::vector<Acc> acc(static_cast<size_t>(n_seeds));
  for (int y = 0; y < h; ++y) {
    const int* lr = lab.data() + static_cast<size_t>(y + 1) * W + 1;
    for (int x = 0; x < w; ++x) {
      const int l = lr[x];
      if (l < 0) continue;
      Acc& a = acc[static_cast<size_t>(l)];
      ++a.count;
      a.min_x = std::min(a.min_x, x);
      a.min_y = std::min(a.min_y, y);
      a.max_x = std::max(a.max_x, x);
      a.max_y = std::max(a.max_y, y);
      a.sx += x;
      a.sy += y;
    }
  }
  std::vector<int> remap(static_cast<size_t>(n_seeds), -1);
  for (int l = 0; l < n_seeds; ++l) {
    const Acc& a = acc[static_cast<size_t>(l)];
    const double area = a.count * res * res;
    if (a.count == 0 || area < cfg.min_room_area) continue;
    RoomRegion room;
    room.id = static_cast<int>(out.rooms.size());
    room.min_x = a.min_x;
    room.min_y = a.min_y;
    room.max_x = a.max_x;
    room.max_y = a.max_y;
    room.area_m2 = area;
    room.centroid = {map.spec().origin_x + (a.sx / a.count + 0.5) * res, map.spec().origin_y + (a.sy / a.count + 0.5) * res};
    room.area_type = "Unknown";
    remap[static_cast<size_t>(l)] = room.id;
    out.rooms.push_back(room);
  }
  for (int y = 0; y < h; ++y) {
    const int* lr = lab.data() + static_cast<size_t>(y + 1) * W + 1;
    int* o = out.labels.data() + static_cast<size_t>(y) * w;
    for (int x = 0; x < w; ++x) o[x] = lr[x] >= 0 ? remap[static_cast<size_t>(lr[x])] : -1;
  }
  return out;
}

void attach_descriptions(const GridMap& map, RoomSegmentation& seg, const std::vector<PlacedDescription>& d) {
  if (seg.rooms.empty()) return;
  // Distance from a point to a room's bounding rectangle (0 inside it).
  auto rect_dist = [&](const RoomRegion& r, hal::Vec2 p) {
    const hal::Vec2 lo = map.to_world({r.min_x, r.min_y}), hi = map.to_world({r.max_x, r.max_y});
    const double half = map.resolution() / 2;
    const double dx = std::max({lo.x - half - p.x, 0.0, p.x - hi.x - half});
    const double dy = std::max({lo.y - half - p.y, 0.0, p.y - hi.y - half});
    return std::hypot(dx, dy);
  };
  auto take = [&](size_t room, const PlacedDescription& pd) {
    seg.rooms[room].description = pd.description;
    seg.rooms[room].description_at = pd.position;
    seg.rooms[room].description_bearings = pd.photo_bearings;
  };
  std::vector<double> best(seg.rooms.size(), std::numeric_limits<double>::infinity());
  std::vector<bool> inside_found(seg.rooms.size(), false);
  // Descriptions inside a room go to that room (the one nearest its centroid wins).
  for (const auto& pd : d) {
    const int l = seg.label_at(map, map.to_cell(pd.position.x, pd.position.y));
    if (l < 0) continue;
    const RoomRegion& r = seg.rooms[static_cast<size_t>(l)];
    const double dist = std::hypot(pd.position.x - r.centroid.x, pd.position.y - r.centroid.y);
    if (dist < best[static_cast<size_t>(l)]) {
      best[static_cast<size_t>(l)] = dist;
      inside_found[static_cast<size_t>(l)] = true;
      take(static_cast<size_t>(l), pd);
    }
  }
  // A description that lies in no room (made in a doorway or a corridor) goes
  // to the one room without a description of its own that it is nearest to:
  // one corridor view through a garage door once labelled three rooms as the
  // garage.
  for (const auto& pd : d) {
    if (seg.label_at(map, map.to_cell(pd.position.x, pd.position.y)) >= 0) continue;
    size_t nearest = seg.rooms.size();
    double nearest_dist = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < seg.rooms.size(); ++k) {
      if (inside_found[k]) continue;
      const double dist = rect_dist(seg.rooms[k], pd.position);
      if (dist < nearest_dist) nearest_dist = dist, nearest = k;
    }
    if (nearest < seg.rooms.size() && nearest_dist < best[nearest]) {
      best[nearest] = nearest_dist;
      take(nearest, pd);
    }
  }
}

int RoomSegmentation::region_ahead(const GridMap& g, hal::Vec2 from, double bearing, double reach_m) const {
  const double step = 0.5 * g.resolution();
  const double dx = std::cos(bearing), dy = std::sin(bearing);
  CellIndex last = g.to_cell(from.x, from.y);
  for (double t = step; t <= reach_m; t += step) {
    const CellIndex c = g.to_cell(from.x + t * dx, from.y + t * dy);
    if (!g.in_bounds(c) || g.at(c) == Cell::Occupied) break;
    last = c;
  }
  return label_at(g, last);
}

int RoomSegmentation::label_near(const GridMap& g, CellIndex c, double radius_m) const {
  if (const int own = label_at(g, c); own >= 0) return own;
  const int r = static_cast<int>(std::floor(radius_m / g.resolution()));
  int best = -1;
  long best_d2 = static_cast<long>(r) * r + 1;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const long d2 = static_cast<long>(dx) * dx + static_cast<long>(dy) * dy;
      if (d2 >= best_d2) continue;
      const int l = label_at(g, {c.x + dx, c.y + dy});
      if (l < 0) continue;
      best = l;
      best_d2 = d2;
    }
  return best;
}

bool RoomSegmentation::well_inside(const GridMap& g, CellIndex c, int room, double margin_m, bool through_walls) const {
  if (label_at(g, c) != room || room < 0) return false;
  const int r = std::max(0, static_cast<int>(std::ceil(margin_m / g.spec().resolution)));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      if (dx * dx + dy * dy > r * r) continue;
      const CellIndex n{c.x + dx, c.y + dy};
      if (g.at(n) != Cell::Free || label_at(g, n) == room) continue;
      // Another region's cell counts only where it is in sight: the room
      // next door, behind a wall a cell thick, is not "near".
      bool in_sight = true;
      if (through_walls) return false;
      const int steps = std::max(std::abs(dx), std::abs(dy));
      for (int k = 1; k < steps && in_sight; ++k) {
        const CellIndex m{c.x + static_cast<int>(std::lround(double(dx) * k / steps)),
                          c.y + static_cast<int>(std::lround(double(dy) * k / steps))};
        in_sight = g.at(m) != Cell::Occupied;
      }
      if (in_sight) return false;
    }
  return true;
}

std::optional<CellIndex> RoomSegmentation::nearest_well_inside(const GridMap& g, const RoomRegion& region,
                                                                CellIndex from, double margin_m,
                                                                bool through_walls, const std::vector<hal::Vec2>& avoid,
                                                                double avoid_m) const {
  long best = -1;
  CellIndex pick{-1, -1};
  const auto near_avoided = [&](CellIndex c) {
    const hal::Vec2 w = g.to_world(c);
    return std::any_of(avoid.begin(), avoid.end(),
                       [&](const hal::Vec2& a) { return std::hypot(w.x - a.x, w.y - a.y) <= avoid_m; });
  };
  for (int y = region.min_y; y <= region.max_y; ++y)
    for (int x = region.min_x; x <= region.max_x; ++x) {
      const long d = static_cast<long>(x - from.x) * (x - from.x) + static_cast<long>(y - from.y) * (y - from.y);
      if (best >= 0 && d >= best) continue;
      const CellIndex c{x, y};
      if (g.at(c) != Cell::Free || near_avoided(c) || !well_inside(g, c, region.id, margin_m, through_walls)) continue;
      best = d;
      pick = c;
    }
  if (best < 0) return std::nullopt;
  return pick;
}

}  // namespace dvlc::onboard
