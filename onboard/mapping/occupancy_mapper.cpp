// OccupancyMapper: an OctoMap octree for the 3D occupancy, and a per-column
// summary of the obstacle band that makes the 2D projection O(1) per voxel
// update.
//
// For every grid cell (an octree column; the octree's resolution is the
// grid's) we keep three bit masks over the voxels of the band [min_z, max_z]:
// which were ever observed, which are occupied now, and which are saturated
// (their log-odds sit at a clamping bound, so a further observation of the
// same kind changes nothing: OctoMap itself would abort early). A column is
// occupied when any band voxel is occupied, free when one was observed, and
// unknown otherwise. Saturated voxels are skipped, so a scan of a known room
// costs the ray traversal plus the few voxels that actually change.
//
// The free part of each ray is traversed column by column (a 2D DDA over the
// octree's x-y key grid, the z-levels of each column taken from the ray's
// height where it enters and leaves that column): the voxels OctoMap's
// computeRayKeys visits, one bit-mask OR per column instead of one key per
// voxel. The rays of one LiDAR column (an organised scan's rings: one
// start, one horizontal direction) share one such traversal, each ray
// adding its own levels to the columns it crosses. Voxel updates reach the
// octree's leaves from their cached parent node (BandOcTree): one step down
// instead of OctoMap's two full descents (search, then updateNodeRecurs) per
// update.
#include "onboard/mapping/occupancy_mapper.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace dvlc::onboard {

namespace {
// floor() for coordinates in key units (well inside int range), without a
// library call.
inline int fast_floor(double v) {
  const int i = static_cast<int>(v);
  return i - (v < i ? 1 : 0);
}

// A 2D DDA over the octree's x-y key columns along the segment a -> b (key
// units): the columns in the order the segment crosses them, each with the
// fraction of the segment at which it leaves (1 in b's column).
struct ColumnWalk {
  int kx, ky, ex, ey, sx, sy, max_steps;
  double tmx, tmy, tdx, tdy;
  ColumnWalk(double ax, double ay, double bx, double by)
      : kx(fast_floor(ax)), ky(fast_floor(ay)), ex(fast_floor(bx)), ey(fast_floor(by)) {
    const double dx = bx - ax, dy = by - ay;
    sx = dx > 0 ? 1 : -1;
    sy = dy > 0 ? 1 : -1;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    tmx = tmy = tdx = tdy = kInf;
    if (dx != 0) {
      tmx = (kx + (dx > 0 ? 1 : 0) - ax) / dx;
      tdx = 1.0 / std::abs(dx);
    }
    if (dy != 0) {
      tmy = (ky + (dy > 0 ? 1 : 0) - ay) / dy;
      tdy = 1.0 / std::abs(dy);
    }
    max_steps = std::abs(ex - kx) + std::abs(ey - ky) + 1;
  }
  // The current column is b's (or the walk has run its course).
  bool last(int step) const { return (kx == ex && ky == ey) || step == max_steps; }
  double s_out(bool last_column) const { return last_column ? 1.0 : std::min(1.0, std::min(tmx, tmy)); }
  void advance() {
    if (tmx < tmy) {
      kx += sx;
      tmx += tdx;
    } else {
      ky += sy;
      tmy += tdy;
    }
  }
};

// Inner octree nodes by key, one per 2^shift x 2^shift x 2^shift keys over
// the grid's columns and the band: found once, then reused.
struct NodeCache {
  int shift = 0, x0 = 0, y0 = 0, z0 = 0, nx = 0, ny = 0;
  std::vector<octomap::OcTreeNode*> nodes;
  // Keys kx0 .. kx0 + w - 1, ky0 .. ky0 + h - 1, kz0 .. kz0 + d - 1.
  void cover(int sh, int kx0, int ky0, int kz0, int w, int h, int d) {
    shift = sh;
    x0 = kx0 >> sh;
    y0 = ky0 >> sh;
    z0 = kz0 >> sh;
    nx = ((kx0 + w - 1) >> sh) - x0 + 1;
    ny = ((ky0 + h - 1) >> sh) - y0 + 1;
    const int nz = ((kz0 + d - 1) >> sh) - z0 + 1;
    nodes.assign(static_cast<size_t>(nx) * ny * nz, nullptr);
  }
  octomap::OcTreeNode*& at(const octomap::OcTreeKey& k) {
    return nodes[(static_cast<size_t>((k[2] >> shift) - z0) * ny + static_cast<size_t>((k[1] >> shift) - y0)) * nx +
                 static_cast<size_t>((k[0] >> shift) - x0)];
  }
};

// An OcTree whose leaves are reached from cached inner nodes. Updates are
// lazy as with updateNode(..., lazy_eval = true): inner nodes are not
// refreshed and nothing is ever pruned, so a cached node stays valid and a
// missing child is simply created.
class BandOcTree : public octomap::OcTree {
 public:
  static constexpr int kDepth = 16;       // OctoMap's tree depth (keys of 16 bits)
  static constexpr int kBlockDepth = 13;  // a cached node spans 8 x 8 x 8 voxels
  static constexpr int kPairDepth = 15;   // and one below it 2 x 2 x 2

  explicit BandOcTree(double res) : octomap::OcTree(res) {}

  // OctoMap's coordToKeyChecked, inline: its arithmetic (fast_floor is
  // floor inside int range; scan endpoints lie within max_range of the pose).
  bool key_checked(const octomap::point3d& p, octomap::OcTreeKey& k) const {
    for (unsigned i = 0; i < 3; ++i) {
      const int scaled = fast_floor(resolution_factor * p(i)) + static_cast<int>(tree_max_val);
      if (scaled < 0 || static_cast<unsigned>(scaled) >= 2 * tree_max_val) return false;
      k[i] = static_cast<octomap::key_type>(scaled);
    }
    return true;
  }

  // The node at depth `to` on the path of `k`, from `node` at depth `from`
  // (nullptr: the root), created with log-odds 0 where missing.
  octomap::OcTreeNode* descend(octomap::OcTreeNode* node, const octomap::OcTreeKey& k, int from, int to) {
    if (!node) {
      if (!root) {
        root = new octomap::OcTreeNode();
        ++tree_size;
      }
      node = root;
      from = 0;
    }
    for (int d = from; d < to; ++d) {
      const unsigned pos = octomap::computeChildIdx(k, static_cast<int>(tree_depth) - 1 - d);
      node = nodeChildExists(node, pos) ? getNodeChild(node, pos) : createNodeChild(node, pos);
    }
    return node;
  }
};

constexpr int kMaxLevels = 62;               // band voxels per column (bits of a mask)
constexpr uint64_t kEndBelow = uint64_t{1} << 62;  // endpoint marks outside the band
constexpr uint64_t kEndAbove = uint64_t{1} << 63;
}  // namespace

struct OccupancyMapper::Impl {
  Impl(const GridSpec& g, const MapperConfig& c) : cfg(c), tree(g.resolution), grid(g) {
    const size_t n = static_cast<size_t>(g.width) * g.height;
    own.assign(n, Cell::Unknown);
    team.assign(n, Cell::Unknown);
    known.assign(n, 0);
    occ.assign(n, 0);
    sat.assign(n, 0);
    scan_occ.assign(n, 0);
    scan_free.assign(n, 0);
    scan_end.assign(n, 0);
    touched_flag.assign(n, 0);
    changed_flag.assign(n, 0);
    // key -> cell offsets: the centre of key k lies in cell k - off.
    const double r = g.resolution;
    const double half = 32768.0;  // OctoMap's tree_max_val at depth 16
    kx_off = -static_cast<int>(std::floor(0.5 - half - g.origin_x / r + 1e-9));
    ky_off = -static_cast<int>(std::floor(0.5 - half - g.origin_y / r + 1e-9));
    zk0 = tree.coordToKey(c.min_z);
    const int zk1 = tree.coordToKey(std::max(c.max_z, c.min_z));
    nz = std::clamp(zk1 - zk0 + 1, 1, kMaxLevels);
    z_lo = tree.keyToCoord(zk0) - r / 2;
    z_hi = tree.keyToCoord(static_cast<octomap::key_type>(zk0 + nz - 1)) + r / 2;
    min_log = tree.getClampingThresMinLog();
    max_log = tree.getClampingThresMaxLog();
    hit_log = tree.getProbHitLog();
    miss_log = tree.getProbMissLog();
    inv_res = 1.0 / g.resolution;
    cx_of_key = 32768 - kx_off;
    cy_of_key = 32768 - ky_off;
    lvl_of_key = 32768 - zk0;
    // Node caches over the grid and band: one node per 8 x 8 x 8 keys, and
    // one per 2 x 2 x 2 (the leaves' parents).
    blocks.cover(BandOcTree::kDepth - BandOcTree::kBlockDepth, kx_off, ky_off, zk0, g.width, g.height, nz);
    pairs.cover(BandOcTree::kDepth - BandOcTree::kPairDepth, kx_off, ky_off, zk0, g.width, g.height, nz);
  }

  MapperConfig cfg;
  BandOcTree tree;
  GridMap grid;                 // own fused with teammates'
  std::vector<Cell> own, team;  // the two layers
  std::vector<uint64_t> known, occ, sat;
  std::vector<uint64_t> scan_occ, scan_free;
  std::vector<uint64_t> scan_end;  // endpoint voxels already cast this scan
  std::vector<uint32_t> touched;
  std::vector<uint8_t> touched_flag;
  std::vector<uint32_t> changed;
  std::vector<uint8_t> changed_flag;
  int kx_off = 0, ky_off = 0, zk0 = 0, nz = 1;
  double z_lo = 0, z_hi = 0;
  float min_log = 0, max_log = 0, hit_log = 0, miss_log = 0;
  double inv_res = 10;
  int cx_of_key = 0, cy_of_key = 0, lvl_of_key = 0;  // cell = floor(coord / res) + these
  NodeCache blocks, pairs;
  MapperStats stats;

  uint64_t all_levels() const { return nz >= 64 ? ~uint64_t{0} : ((uint64_t{1} << nz) - 1); }

  static Cell merge(Cell own_v, Cell team_v) {
    if (own_v == Cell::Occupied || team_v == Cell::Occupied) return Cell::Occupied;
    if (own_v == Cell::Free || team_v == Cell::Free) return Cell::Free;
    return Cell::Unknown;
  }

  void set_own(size_t i, Cell v) {
    if (own[i] == v) return;
    own[i] = v;
    ++stats.cells_changed;
    if (!changed_flag[i]) {
      changed_flag[i] = 1;
      changed.push_back(static_cast<uint32_t>(i));
    }
    grid.cells()[i] = merge(own[i], team[i]);
  }

  void project(size_t i) {
    set_own(i, occ[i] ? Cell::Occupied : (known[i] ? Cell::Free : Cell::Unknown));
  }

  // Marks a band voxel of this scan; false when outside the band or grid.
  bool mark(const octomap::OcTreeKey& k, bool occupied) {
    const int lvl = static_cast<int>(k[2]) - zk0;
    if (lvl < 0 || lvl >= nz) return false;
    const int cx = static_cast<int>(k[0]) - kx_off, cy = static_cast<int>(k[1]) - ky_off;
    if (cx < 0 || cy < 0 || cx >= grid.width() || cy >= grid.height()) return true;  // in band, off the map
    const size_t i = static_cast<size_t>(cy) * grid.width() + cx;
    if (!touched_flag[i]) {
      touched_flag[i] = 1;
      touched.push_back(static_cast<uint32_t>(i));
    }
    (occupied ? scan_occ : scan_free)[i] |= uint64_t{1} << lvl;
    return true;
  }

  // One ray per endpoint voxel and scan (OctoMap's "discretize"): nearby
  // points of a dense scan share their voxel and almost all of their ray.
  // True when this endpoint's voxel was already cast in this scan.
  bool seen_end(const octomap::OcTreeKey& k) {
    const int cx = static_cast<int>(k[0]) - kx_off, cy = static_cast<int>(k[1]) - ky_off;
    if (cx < 0 || cy < 0 || cx >= grid.width() || cy >= grid.height()) return false;
    const int lvl = static_cast<int>(k[2]) - zk0;
    const uint64_t bit = lvl < 0 ? kEndBelow : (lvl >= nz ? kEndAbove : uint64_t{1} << lvl);
    const size_t i = static_cast<size_t>(cy) * grid.width() + cx;
    if (scan_end[i] & bit) return true;
    scan_end[i] |= bit;
    if (!touched_flag[i]) {
      touched_flag[i] = 1;
      touched.push_back(static_cast<uint32_t>(i));
    }
    return false;
  }

  octomap::OcTreeKey key_of(size_t i, int lvl) const {
    const int cx = static_cast<int>(i % grid.width()), cy = static_cast<int>(i / grid.width());
    return octomap::OcTreeKey(static_cast<octomap::key_type>(cx + kx_off), static_cast<octomap::key_type>(cy + ky_off),
                              static_cast<octomap::key_type>(zk0 + lvl));
  }

  // The leaf of a band key on the grid: one step down from its cached
  // parent, which is found once from its cached block.
  octomap::OcTreeNode* leaf(const octomap::OcTreeKey& k) {
    octomap::OcTreeNode*& pair = pairs.at(k);
    if (!pair) {
      octomap::OcTreeNode*& block = blocks.at(k);
      if (!block) block = tree.descend(nullptr, k, 0, BandOcTree::kBlockDepth);
      pair = tree.descend(block, k, BandOcTree::kBlockDepth, BandOcTree::kPairDepth);
    }
    return tree.descend(pair, k, BandOcTree::kPairDepth, static_cast<int>(tree.getTreeDepth()));
  }

  // Free voxels of the segment a -> b (coordinates already divided by the
  // resolution): every voxel the segment passes through but b's own, as
  // OctoMap's computeRayKeys. Columns off the grid are skipped.
  void mark_free_segment(double ax, double ay, double az, double bx, double by, double bz) {
    ColumnWalk w(ax, ay, bx, by);
    const double dz = bz - az;
    const int end_lvl = fast_floor(bz) + lvl_of_key;
    const int W = grid.width(), H = grid.height();
    // The level where the ray enters a column is the one where it left the
    // previous column (the same s, so the same z): floored once.
    int lvl_in = fast_floor(az) + lvl_of_key;
    for (int step = 0; step <= w.max_steps; ++step) {
      const bool last = w.last(step);
      const double s_out = w.s_out(last);
      const int lvl_out = fast_floor(az + dz * s_out) + lvl_of_key;
      const int cx = w.kx + cx_of_key, cy = w.ky + cy_of_key;
      if (cx >= 0 && cy >= 0 && cx < W && cy < H)
        if (const uint64_t bits = level_bits(lvl_in, lvl_out, last ? end_lvl : -1))
          mark_free_bits(static_cast<size_t>(cy) * W + cx, bits);
      if (last || s_out >= 1.0) break;
      lvl_in = lvl_out;
      w.advance();
    }
  }

  // The band levels a ray covers in one column, entering at lvl_in and
  // leaving at lvl_out, but end_lvl (its end voxel's level; -1: none here).
  uint64_t level_bits(int lvl_in, int lvl_out, int end_lvl) const {
    // floor(min(z0, z1)) = min(floor(z0), floor(z1)): floor is monotone.
    int l0 = std::min(lvl_in, lvl_out);
    int l1 = std::max(lvl_in, lvl_out);
    if (l1 < 0 || l0 >= nz) return 0;
    l0 = std::max(l0, 0);
    l1 = std::min(l1, nz - 1);
    uint64_t bits = ((uint64_t{2} << l1) - 1) & ~((uint64_t{1} << l0) - 1);
    if (end_lvl >= 0 && end_lvl < nz) bits &= ~(uint64_t{1} << end_lvl);
    return bits;
  }

  void mark_free_bits(size_t i, uint64_t bits) {
    if (!touched_flag[i]) {
      touched_flag[i] = 1;
      touched.push_back(static_cast<uint32_t>(i));
    }
    scan_free[i] |= bits;
  }

  // The rays of one LiDAR column: segments from a common start `a` whose
  // horizontal directions agree (the rings of an organised scan), as in
  // mark_free_segment each, with one 2D traversal along the longest of them.
  // Each ray's z-levels come from its own slope over the same cells; a ray
  // leaves the traversal in the cell where it ends.
  struct FanRay {
    double bx, by, bz;  // end, key units
    double len2;        // squared horizontal length
    double s_end = 1;   // where it ends, as a fraction of the longest ray
    double m = 0;       // z change per unit of that fraction
    int end_lvl = 0, lvl_in = 0;
  };
  std::vector<FanRay> fan;
  double fan_ax = 0, fan_ay = 0, fan_az = 0;

  // A fan ray from the current start, in the current fan when it points the
  // same way as its first ray.
  bool fan_accepts(double bx, double by) const {
    if (fan.empty()) return true;
    const double ux = fan.front().bx - fan_ax, uy = fan.front().by - fan_ay;
    const double vx = bx - fan_ax, vy = by - fan_ay;
    const double cross = ux * vy - uy * vx, dot = ux * vx + uy * vy;
    return dot > 0 && cross * cross <= 1e-10 * (ux * ux + uy * uy) * (vx * vx + vy * vy);
  }

  void flush_fan() {
    if (fan.size() == 1) {
      const FanRay& r = fan.front();
      mark_free_segment(fan_ax, fan_ay, fan_az, r.bx, r.by, r.bz);
    } else if (!fan.empty()) {
      mark_free_fan();
    }
    fan.clear();
  }

  void mark_free_fan() {
    std::sort(fan.begin(), fan.end(), [](const FanRay& p, const FanRay& q) { return p.len2 > q.len2; });
    const double ax = fan_ax, ay = fan_ay, az = fan_az;
    const FanRay& ref = fan.front();
    const double ref_len = std::sqrt(ref.len2);
    const int lvl0 = fast_floor(az) + lvl_of_key;
    size_t active = fan.size();
    for (FanRay& r : fan) {
      r.s_end = std::sqrt(r.len2) / ref_len;
      r.m = r.s_end > 0 ? (r.bz - az) / r.s_end : 0.0;
      r.end_lvl = fast_floor(r.bz) + lvl_of_key;
      r.lvl_in = lvl0;
    }
    ColumnWalk w(ax, ay, ref.bx, ref.by);
    const int W = grid.width(), H = grid.height();
    for (int step = 0; step <= w.max_steps && active > 0; ++step) {
      const bool last = w.last(step);
      const double s_out = w.s_out(last);
      uint64_t bits = 0;
      for (size_t j = 0; j < active; ++j) {
        FanRay& r = fan[j];
        const bool ends = last || s_out >= r.s_end;
        const int lvl_out = fast_floor(az + r.m * (ends ? r.s_end : s_out)) + lvl_of_key;
        bits |= level_bits(r.lvl_in, lvl_out, ends ? r.end_lvl : -1);
        r.lvl_in = lvl_out;
      }
      // The fan is sorted longest first: the rays that ended are its tail.
      while (active > 0 && (last || s_out >= fan[active - 1].s_end)) --active;
      const int cx = w.kx + cx_of_key, cy = w.ky + cy_of_key;
      if (bits && cx >= 0 && cy >= 0 && cx < W && cy < H) mark_free_bits(static_cast<size_t>(cy) * W + cx, bits);
      if (last || s_out >= 1.0) break;
      w.advance();
    }
  }

  void apply_voxel(size_t i, int lvl, bool occupied) {
    const uint64_t bit = uint64_t{1} << lvl;
    const bool is_occ = (occ[i] & bit) != 0;
    if ((sat[i] & bit) && is_occ == occupied) return;  // clamped: no change possible
    octomap::OcTreeNode* node = leaf(key_of(i, lvl));
    // OctoMap's updateNodeLogOdds, inline: OcTreeNode::addValue (a float
    // add), then the clamping.
    float v = node->getLogOdds() + (occupied ? hit_log : miss_log);
    if (v < min_log)
      v = min_log;
    else if (v > max_log)
      v = max_log;
    node->setLogOdds(v);
    ++stats.voxel_updates;
    known[i] |= bit;
    const float l = node->getLogOdds();
    if (tree.isNodeOccupied(node))
      occ[i] |= bit;
    else
      occ[i] &= ~bit;
    if (l <= min_log + 1e-4f || l >= max_log - 1e-4f)
      sat[i] |= bit;
    else
      sat[i] &= ~bit;
  }
};

OccupancyMapper::OccupancyMapper(const GridSpec& grid, const MapperConfig& cfg)
    : impl_(std::make_unique<Impl>(grid, cfg)) {}
OccupancyMapper::~OccupancyMapper() = default;

void OccupancyMapper::insert_scan(const hal::LidarScan& scan, const hal::Pose& pose) {
  Impl& m = *impl_;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const octomap::point3d origin(static_cast<float>(pose.x), static_cast<float>(pose.y), static_cast<float>(pose.z));
  const size_t stride = static_cast<size_t>(std::max(1, m.cfg.point_stride));
  const double max_range = m.cfg.max_range;
  ++m.stats.scans;

  for (size_t pi = 0; pi < scan.points.size(); pi += stride) {
    const hal::Point3f& q = scan.points[pi];
    const double range = std::sqrt(double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z);
    if (!(range > 1e-3) || !std::isfinite(range)) continue;
    ++m.stats.points;
    const bool hit = range <= max_range;
    const double f = hit ? 1.0 : max_range / range;
    const double wx = pose.x + f * (c * q.x - s * q.y);
    const double wy = pose.y + f * (s * q.x + c * q.y);
    const double wz = pose.z + f * q.z;
    const octomap::point3d end(static_cast<float>(wx), static_cast<float>(wy), static_cast<float>(wz));
    octomap::OcTreeKey ek;
    if (!m.tree.key_checked(end, ek)) continue;
    if (m.seen_end(ek)) continue;

    if (hit && !m.mark(ek, true) && m.cfg.map_outside_band) {
      m.tree.updateNode(ek, true, true);  // outside the band: the 3D map only
      ++m.stats.voxel_updates;
    }
    // Free space: the part of the ray inside the band.
    const double dz = wz - pose.z;
    double t0 = 0, t1 = 1;
    if (std::abs(dz) < 1e-9) {
      if (pose.z < m.z_lo || pose.z > m.z_hi) continue;
    } else {
      const double ta = (m.z_lo - pose.z) / dz, tb = (m.z_hi - pose.z) / dz;
      t0 = std::max(0.0, std::min(ta, tb));
      t1 = std::min(1.0, std::max(ta, tb));
      if (t0 >= t1) continue;
    }
    const octomap::point3d d = end - origin;
    const octomap::point3d a = origin + d * static_cast<float>(t0);
    const octomap::point3d b = origin + d * static_cast<float>(t1);
    const double r = m.inv_res;
    const double ax = a.x() * r, ay = a.y() * r, az = a.z() * r;
    const double bx = b.x() * r, by = b.y() * r, bz = b.z() * r;
    if (t0 > 0) {  // starts where it enters the band: a segment of its own
      m.mark_free_segment(ax, ay, az, bx, by, bz);
    } else {
      // From the sensor: one fan per LiDAR column.
      if (!m.fan_accepts(bx, by)) m.flush_fan();
      if (m.fan.empty()) {
        m.fan_ax = ax;
        m.fan_ay = ay;
        m.fan_az = az;
      }
      const double len2 = (bx - ax) * (bx - ax) + (by - ay) * (by - ay);
      m.fan.push_back({bx, by, bz, len2});
      if (len2 < 1e-12) m.flush_fan();  // straight up or down: no direction to share
    }
    if (!hit && t1 >= 1.0) m.mark(ek, false);  // a cut ray is free up to its end
  }
  m.flush_fan();

  // Occupied wins over free within one scan (as in OctoMap's insertPointCloud).
  for (uint32_t i : m.touched) {
    const uint64_t o = m.scan_occ[i];
    // Saturated voxels observed as they already are cannot change.
    uint64_t fr = m.scan_free[i] & ~o & ~(m.sat[i] & ~m.occ[i]);
    uint64_t ob = o & ~(m.sat[i] & m.occ[i]);
    while (fr) {
      m.apply_voxel(i, std::countr_zero(fr), false);
      fr &= fr - 1;
    }
    while (ob) {
      m.apply_voxel(i, std::countr_zero(ob), true);
      ob &= ob - 1;
    }
    m.scan_occ[i] = m.scan_free[i] = m.scan_end[i] = 0;
    m.touched_flag[i] = 0;
    m.project(i);
  }
  m.touched.clear();
}

void OccupancyMapper::fuse(const MapDeltaMsg& delta) {
  Impl& m = *impl_;
  const size_t n = m.own.size();
  for (const auto& [idx, v] : decode_delta(delta)) {
    if (idx >= n) continue;
    ++m.stats.cells_fused;
    m.team[idx] = v;
    m.grid.cells()[idx] = Impl::merge(m.own[idx], v);
  }
}

MapDeltaMsg OccupancyMapper::take_delta() {
  Impl& m = *impl_;
  std::vector<std::pair<uint32_t, Cell>> changes;
  changes.reserve(m.changed.size());
  for (uint32_t i : m.changed) {
    changes.emplace_back(i, m.own[i]);
    m.changed_flag[i] = 0;
  }
  m.changed.clear();
  return encode_delta(changes);
}

const GridMap& OccupancyMapper::grid() const { return impl_->grid; }

Cell OccupancyMapper::own_at(CellIndex c) const {
  return impl_->grid.in_bounds(c) ? impl_->own[impl_->grid.index(c)] : Cell::Unknown;
}

OccupancyMapper::BandColumn OccupancyMapper::band_column(CellIndex c) const {
  if (!impl_->grid.in_bounds(c)) return {};
  const size_t i = impl_->grid.index(c);
  return {impl_->known[i], impl_->occ[i]};
}

int OccupancyMapper::band_levels() const { return impl_->nz; }

// The cells whose centre lies within `half_width` of the segment a-b become free
// (a point when a == b).
void OccupancyMapper::clear_strip(hal::Vec2 a, hal::Vec2 b, double half_width) {
  Impl& m = *impl_;
  const GridMap& g = m.grid;
  const CellIndex c0 = g.to_cell(std::min(a.x, b.x) - half_width, std::min(a.y, b.y) - half_width);
  const CellIndex c1 = g.to_cell(std::max(a.x, b.x) + half_width, std::max(a.y, b.y) + half_width);
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  for (int y = std::max(0, c0.y); y <= std::min(g.height() - 1, c1.y); ++y) {
    for (int x = std::max(0, c0.x); x <= std::min(g.width() - 1, c1.x); ++x) {
      const hal::Vec2 w = g.to_world({x, y});
      const double f = len2 > 0 ? std::clamp(((w.x - a.x) * dx + (w.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
      if (std::hypot(w.x - (a.x + f * dx), w.y - (a.y + f * dy)) > half_width) continue;
      const size_t i = g.index({x, y});
      // One free observation, not a clamped one: a leaf that stood there
      // for many sweeps is gone at once, and anything that is really there
      // (the jamb, a wall end next to a doorway) is occupied again at its
      // next LiDAR hit.
      for (int lvl = 0; lvl < m.nz; ++lvl) m.tree.setNodeValue(m.key_of(i, lvl), m.miss_log, true);
      m.known[i] = m.all_levels();
      m.sat[i] = 0;
      m.occ[i] = 0;
      if (m.team[i] == Cell::Occupied) m.team[i] = Cell::Unknown;
      m.project(i);
      m.grid.cells()[i] = Impl::merge(m.own[i], m.team[i]);
    }
  }
}

void OccupancyMapper::clear_disc(hal::Vec2 centre, double radius) { clear_strip(centre, centre, radius); }

void OccupancyMapper::mark_obstacle(hal::Vec2 p) {
  Impl& m = *impl_;
  const CellIndex c = m.grid.to_cell(p.x, p.y);
  if (!m.grid.in_bounds(c)) return;
  const size_t i = m.grid.index(c);
  for (int lvl = 0; lvl < m.nz; ++lvl) m.tree.setNodeValue(m.key_of(i, lvl), 2 * m.hit_log, true);
  m.known[i] = m.all_levels();
  m.occ[i] = m.all_levels();
  m.sat[i] = 0;
  m.project(i);  // own and merged cell, and the delta
}

void OccupancyMapper::unmark_obstacle(hal::Vec2 p) {
  const CellIndex c = impl_->grid.to_cell(p.x, p.y);
  if (!impl_->grid.in_bounds(c)) return;
  const hal::Vec2 centre = impl_->grid.to_world(c);
  clear_strip(centre, centre, 0.25 * impl_->grid.resolution());
}

size_t OccupancyMapper::memory_bytes() const {
  const Impl& m = *impl_;
  const size_t n = m.own.size();
  return m.tree.memoryUsage() + n * (3 * sizeof(Cell) + 6 * sizeof(uint64_t) + 2) +
         (m.touched.capacity() + m.changed.capacity()) * sizeof(uint32_t) +
         (m.blocks.nodes.capacity() + m.pairs.nodes.capacity()) * sizeof(octomap::OcTreeNode*);
}

const MapperStats& OccupancyMapper::stats() const { return impl_->stats; }

}  // namespace dvlc::onboard
