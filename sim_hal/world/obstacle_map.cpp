#include "sim_hal/world/obstacle_map.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace dvlc::sim {

Box2 Box2::around_segment(Vec2 a, Vec2 b, double half_thickness, double ext_a, double ext_b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len = std::hypot(dx, dy);
  Box2 box;
  box.ux = len > 0 ? dx / len : 1.0;
  box.uy = len > 0 ? dy / len : 0.0;
  // Centre shifted by half the difference of the two extensions.
  const double shift = (ext_b - ext_a) / 2;
  box.cx = (a.x + b.x) / 2 + box.ux * shift;
  box.cy = (a.y + b.y) / 2 + box.uy * shift;
  box.hx = len / 2 + (ext_a + ext_b) / 2;
  box.hy = half_thickness;
  return box;
}

Box2 Box2::from_centre(Vec2 c, double yaw, double size_x, double size_y) {
  return Box2{c.x, c.y, std::cos(yaw), std::sin(yaw), size_x / 2, size_y / 2};
}

std::array<Vec2, 4> Box2::corners() const {
  const double vx = -uy, vy = ux;
  auto at = [&](double sx, double sy) {
    return Vec2{cx + sx * hx * ux + sy * hy * vx, cy + sx * hx * uy + sy * hy * vy};
  };
  return {at(-1, -1), at(1, -1), at(1, 1), at(-1, 1)};
}

Aabb Aabb::of(const Box2& b) {
  const double ex = std::abs(b.ux) * b.hx + std::abs(b.uy) * b.hy;
  const double ey = std::abs(b.uy) * b.hx + std::abs(b.ux) * b.hy;
  return {b.cx - ex, b.cy - ey, b.cx + ex, b.cy + ey};
}

void Aabb::expand(const Aabb& o) {
  x0 = std::min(x0, o.x0);
  y0 = std::min(y0, o.y0);
  x1 = std::max(x1, o.x1);
  y1 = std::max(y1, o.y1);
}

std::optional<RayInterval> intersect_ray_box(Vec2 o, Vec2 d, const Box2& b) {
  const double px = o.x - b.cx, py = o.y - b.cy;
  const double lx = px * b.ux + py * b.uy, ly = -px * b.uy + py * b.ux;
  const double dx = d.x * b.ux + d.y * b.uy, dy = -d.x * b.uy + d.y * b.ux;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double tx0 = -kInf, tx1 = kInf, ty0 = -kInf, ty1 = kInf;
  if (std::abs(dx) < 1e-12) {
    if (std::abs(lx) > b.hx) return std::nullopt;
  } else {
    const double inv = 1.0 / dx;
    tx0 = (-b.hx - lx) * inv;
    tx1 = (b.hx - lx) * inv;
    if (tx0 > tx1) std::swap(tx0, tx1);
  }
  if (std::abs(dy) < 1e-12) {
    if (std::abs(ly) > b.hy) return std::nullopt;
  } else {
    const double inv = 1.0 / dy;
    ty0 = (-b.hy - ly) * inv;
    ty1 = (b.hy - ly) * inv;
    if (ty0 > ty1) std::swap(ty0, ty1);
  }
  const double tin = std::max(tx0, ty0), tout = std::min(tx1, ty1);
  if (tin > tout || tout < 0) return std::nullopt;
  return RayInterval{std::max(tin, 0.0), tout, tx0 > ty0 ? 0 : 1};
}

bool circle_overlaps_box(Vec2 c, double r, const Box2& b) {
  const double px = c.x - b.cx, py = c.y - b.cy;
  const double lx = px * b.ux + py * b.uy, ly = -px * b.uy + py * b.ux;
  const double qx = std::max(std::abs(lx) - b.hx, 0.0), qy = std::max(std::abs(ly) - b.hy, 0.0);
  return qx * qx + qy * qy < r * r;
}

int ObstacleMap::add(const Primitive& p, std::optional<Aabb> region) {
  prims_.push_back(p);
  regions_.push_back(region ? *region : Aabb::of(p.box));
  return static_cast<int>(prims_.size()) - 1;
}

void ObstacleMap::finalize() {
  Aabb all{0, 0, 1, 1};
  for (const auto& r : regions_) all.expand(r);
  ox_ = all.x0 - kCellSize;
  oy_ = all.y0 - kCellSize;
  nx_ = static_cast<int>(std::ceil((all.x1 - ox_) / kCellSize)) + 1;
  ny_ = static_cast<int>(std::ceil((all.y1 - oy_) / kCellSize)) + 1;
  std::vector<std::vector<uint32_t>> cells(static_cast<size_t>(nx_) * ny_);
  for (size_t i = 0; i < prims_.size(); ++i) {
    const Aabb& r = regions_[i];
    const int x0 = std::clamp(static_cast<int>((r.x0 - ox_) / kCellSize), 0, nx_ - 1);
    const int x1 = std::clamp(static_cast<int>((r.x1 - ox_) / kCellSize), 0, nx_ - 1);
    const int y0 = std::clamp(static_cast<int>((r.y0 - oy_) / kCellSize), 0, ny_ - 1);
    const int y1 = std::clamp(static_cast<int>((r.y1 - oy_) / kCellSize), 0, ny_ - 1);
    const bool fixed = prims_[i].kind != kPrimDoorPanel;
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix) {
        if (fixed) {
          // Exact test for boxes that never move: the cell square against the box.
          Box2 cellbox{ox_ + (ix + 0.5) * kCellSize, oy_ + (iy + 0.5) * kCellSize, 1, 0, kCellSize / 2, kCellSize / 2};
          bool overlap = false;
          for (const Vec2& c : prims_[i].box.corners())
            if (std::abs(c.x - cellbox.cx) <= cellbox.hx && std::abs(c.y - cellbox.cy) <= cellbox.hy) overlap = true;
          if (!overlap) {
            // Separating axes of the box (cell axes are covered by the AABB range).
            const Box2& b = prims_[i].box;
            const double px = cellbox.cx - b.cx, py = cellbox.cy - b.cy;
            const double lx = std::abs(px * b.ux + py * b.uy), ly = std::abs(-px * b.uy + py * b.ux);
            const double rx = cellbox.hx * (std::abs(b.ux) + std::abs(b.uy));
            overlap = lx <= b.hx + rx && ly <= b.hy + rx;
          }
          if (!overlap) continue;
        }
        cells[static_cast<size_t>(iy) * nx_ + ix].push_back(static_cast<uint32_t>(i));
      }
  }
  offsets_.assign(cells.size() + 1, 0);
  items_.clear();
  for (size_t c = 0; c < cells.size(); ++c) {
    items_.insert(items_.end(), cells[c].begin(), cells[c].end());
    offsets_[c + 1] = static_cast<uint32_t>(items_.size());
  }
  ++version_;
}

void ObstacleMap::update_box(int prim, const Box2& box) {
  prims_[prim].box = box;
  ++version_;
}

std::optional<int> ObstacleMap::first_overlap(Vec2 c, double r, double z0, double z1, PrimMask mask) const {
  if (nx_ == 0) return std::nullopt;
  const int x0 = std::clamp(static_cast<int>((c.x - r - ox_) / kCellSize), 0, nx_ - 1);
  const int x1 = std::clamp(static_cast<int>((c.x + r - ox_) / kCellSize), 0, nx_ - 1);
  const int y0 = std::clamp(static_cast<int>((c.y - r - oy_) / kCellSize), 0, ny_ - 1);
  const int y1 = std::clamp(static_cast<int>((c.y + r - oy_) / kCellSize), 0, ny_ - 1);
  for (int iy = y0; iy <= y1; ++iy)
    for (int ix = x0; ix <= x1; ++ix)
      for (uint32_t i : cell(ix, iy)) {
        const Primitive& p = prims_[i];
        if (!(p.kind & mask) || p.z1 <= z0 || p.z0 >= z1) continue;
        if (circle_overlaps_box(c, r, p.box)) return static_cast<int>(i);
      }
  return std::nullopt;
}

}  // namespace dvlc::sim
