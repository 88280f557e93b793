#include "onboard/agent/doorway_view.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dvlc::onboard {

namespace {
constexpr int kMaxBridgedBins = 2;
}  // namespace

const char* to_string(DoorwayState s) {
  switch (s) {
    case DoorwayState::Closed: return "closed";
    case DoorwayState::Open: return "open";
    case DoorwayState::Unknown: break;
  }
  return "unknown";
}

DoorwayView view_doorway(const hal::LidarScan& scan, const hal::Pose& sensor, hal::Vec2 door, hal::Vec2 normal,
                         const DoorwayViewConfig& cfg) {
  DoorwayView out;
  const double nn = std::hypot(normal.x, normal.y);
  if (nn < 1e-9 || cfg.bin <= 0) return out;
  const hal::Vec2 n{normal.x / nn, normal.y / nn};
  const hal::Vec2 u{-n.y, n.x};  // along the door's line
  const int bins = std::max(1, static_cast<int>(std::lround(2 * cfg.half_span / cfg.bin)));
  std::vector<int> blocked(bins, 0), through(bins, 0);
  auto bin_of = [&](double t) {
    const int k = static_cast<int>(std::floor((t + cfg.half_span) / cfg.bin));
    return k >= 0 && k < bins ? k : -1;
  };
  const double c = std::cos(sensor.yaw), s = std::sin(sensor.yaw);
  // The sensor's offset from the line (positive on its own side).
  const double s0 = (sensor.x - door.x) * n.x + (sensor.y - door.y) * n.y;
  const double t0 = (sensor.x - door.x) * u.x + (sensor.y - door.y) * u.y;
  for (const auto& q : scan.points) {
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) continue;
    const double wz = sensor.z + q.z;
    if (wz < cfg.min_z || wz > cfg.max_z) continue;
    const double wx = sensor.x + c * q.x - s * q.y, wy = sensor.y + s * q.x + c * q.y;
    const double off = (wx - door.x) * n.x + (wy - door.y) * n.y;
    const double along = (wx - door.x) * u.x + (wy - door.y) * u.y;
    if (std::fabs(off) <= cfg.plane_band) {
      if (const int k = bin_of(along); k >= 0) ++blocked[k];
      continue;
    }
    // Beyond the line: where the ray crossed it.
    if (off < -cfg.plane_band && s0 > cfg.plane_band) {
      const double f = s0 / (s0 - off);
      if (const int k = bin_of(t0 + f * (along - t0)); k >= 0) ++through[k];
    }
  }
  // The widest run of bins with rays through and none stopped, up to two bins
  // no ray reached (between rings) bridged inside a run.
  int best = 0, best_end = -1, run = 0, pending = 0;
  for (int k = 0; k < bins; ++k) {
    out.blocked_bins += blocked[k] > 0;
    out.through_bins += through[k] > 0 && blocked[k] == 0;
    if (blocked[k] > 0) {
      run = pending = 0;
    } else if (through[k] > 0) {
      run += pending + 1;
      pending = 0;
      if (run > best) {
        best = run;
        best_end = k;
      }
    } else if (run > 0 && ++pending > kMaxBridgedBins) {
      run = pending = 0;
    }
  }
  out.gap_m = best * cfg.bin;
  const double t1 = -cfg.half_span + (best_end + 1) * cfg.bin, ta = t1 - out.gap_m;
  out.gap_a = best > 0 ? hal::Vec2{door.x + ta * u.x, door.y + ta * u.y} : door;
  out.gap_b = best > 0 ? hal::Vec2{door.x + t1 * u.x, door.y + t1 * u.y} : door;
  if (out.gap_m >= cfg.min_gap)
    out.state = DoorwayState::Open;
  else if (out.blocked_bins >= cfg.min_blocked_bins)
    out.state = DoorwayState::Closed;
  return out;
}

}  // namespace dvlc::onboard
