#include "sim_hal/sensors/lidar_sim.hpp"

#include <bit>
#include <cmath>

#include "sim_hal/world/world.hpp"

namespace dvlc::sim {

LidarSim::LidarSim(const World& world, LidarParams params, uint64_t seed)
    : world_(world), params_(params), rng_(seed), rng_before_(seed) {
  const int n = std::max(1, params_.rings);
  for (int k = 0; k < n; ++k) {
    const double el = n == 1 ? 0.0
                             : (params_.elevation_min_deg +
                                (params_.elevation_max_deg - params_.elevation_min_deg) * k / (n - 1)) *
                                   M_PI / 180.0;
    tan_.push_back(std::tan(el));
    sec_.push_back(1.0 / std::cos(el));
  }
  for (int c = 0; c < params_.columns; ++c) {
    const double az = 2 * M_PI * c / params_.columns;
    cos_az_.push_back(std::cos(az));
    sin_az_.push_back(std::sin(az));
  }
  for (int i = 0; i < kChunks; ++i) chunks_.emplace_back(world.obstacles());
  range_h_.assign(static_cast<size_t>(std::max(0, params_.columns)) * tan_.size(), 0.0);
}

LidarSim::GeometryKey LidarSim::key_of(const hal::Pose& body) const {
  const double h = body.z + params_.mount_height;
  return {std::bit_cast<uint64_t>(body.x), std::bit_cast<uint64_t>(body.y), std::bit_cast<uint64_t>(h),
          std::bit_cast<uint64_t>(body.yaw), world_.obstacles().version(), true};
}

void LidarSim::prepare(const hal::Pose& body, int chunk) {
  if (chunk < 0 || chunk >= kChunks) return;
  Chunk& ch = chunks_[static_cast<size_t>(chunk)];
  const GeometryKey key = key_of(body);
  if (ch.key == key) return;  // already cast from here
  const int c0 = params_.columns * chunk / kChunks, c1 = params_.columns * (chunk + 1) / kChunks;
  const double h = body.z + params_.mount_height;
  const double cy = std::cos(body.yaw), sy = std::sin(body.yaw);
  const Vec2 o{body.x, body.y};
  const size_t rings = tan_.size();
  for (int c = c0; c < c1; ++c) {
    const double ca = cos_az_[c], sa = sin_az_[c];
    const Vec2 d{cy * ca - sy * sa, sy * ca + cy * sa};
    ch.caster.cast(o, d, params_.max_range, params_.mask, ch.hits);
    double* out = range_h_.data() + static_cast<size_t>(c) * rings;
    for (size_t k = 0; k < rings; ++k) out[k] = RayCaster::resolve(ch.hits, h, tan_[k]);
  }
  ch.key = key;
}

hal::LidarScan LidarSim::scan(const hal::Pose& body, hal::Time stamp) {
  hal::LidarScan s;
  scan_into(body, stamp, s);
  return s;
}

void LidarSim::scan_into(const hal::Pose& body, hal::Time stamp, hal::LidarScan& out) {
  if (pending_) {
    if (pending_key_ == key_of(body) && pending_stamp_ == stamp) {
      pending_ = false;
      std::swap(out, pending_scan_);
      stats_.scans += pending_stats_.scans;
      stats_.points += pending_stats_.points;
      stats_.dropped += pending_stats_.dropped;
      return;
    }
    drop_pending();
  }
  for (int i = 0; i < kChunks; ++i) prepare(body, i);  // what was not prepared ahead
  render(stamp, out, stats_);
}

void LidarSim::prefinish(const hal::Pose& body, hal::Time stamp) {
  const GeometryKey key = key_of(body);
  if (pending_) {
    if (pending_key_ == key && pending_stamp_ == stamp) return;
    drop_pending();
  }
  for (int i = 0; i < kChunks; ++i) prepare(body, i);
  rng_before_ = rng_;
  pending_stats_ = {};
  render(stamp, pending_scan_, pending_stats_);
  pending_ = true;
  pending_key_ = key;
  pending_stamp_ = stamp;
}

void LidarSim::drop_pending() {
  pending_ = false;
  rng_ = rng_before_;
}

void LidarSim::render(hal::Time stamp, hal::LidarScan& out, LidarStats& st) {
  out.stamp = stamp;
  out.points.clear();
  out.ring.clear();
  const size_t cap = static_cast<size_t>(params_.columns) * tan_.size();
  out.points.reserve(cap);
  out.ring.reserve(cap);
  ++st.scans;
  const int rings = static_cast<int>(tan_.size());
  const double rmin = params_.min_range, rmax = params_.max_range;
  const bool noisy = params_.range_sigma > 0, drops = params_.dropout_rate > 0;
  for (int c = 0; c < params_.columns; ++c) {
    const double ca = cos_az_[c], sa = sin_az_[c];
    const double* range_h = range_h_.data() + static_cast<size_t>(c) * rings;
    for (int k = 0; k < rings; ++k) {
      const double dh = range_h[k];
      double r = dh * sec_[k];
      if (!(r >= rmin && r <= rmax)) continue;
      if (drops && rng_.uniform() < params_.dropout_rate) {
        ++st.dropped;
        continue;
      }
      if (noisy) r += params_.range_sigma * rng_.gaussian();
      const double s = r / sec_[k];  // noisy horizontal distance
      out.points.push_back({static_cast<float>(s * ca), static_cast<float>(s * sa), static_cast<float>(s * tan_[k])});
      out.ring.push_back(static_cast<uint8_t>(k));
    }
  }
  st.points += out.points.size();
}

}  // namespace dvlc::sim
