#include "drivers/lidar/vlp16_scan_encoder.hpp"

#include <algorithm>
#include <cmath>

namespace dvlc::drivers {

Vlp16ScanEncoder::Vlp16ScanEncoder(Vlp16EncoderConfig cfg) : cfg_(cfg) {
  cfg_.columns = std::max(2, cfg_.columns + (cfg_.columns % 2));
  const int blocks = cfg_.columns / 2;
  packets_per_scan_ = (blocks + vlp16::kBlocks - 1) / vlp16::kBlocks;
  bins_.assign(static_cast<size_t>(cfg_.columns) * vlp16::kLasers, 0);
}

void Vlp16ScanEncoder::encode(const hal::LidarScan& scan, std::vector<Vlp16PacketBytes>& out) {
  out.clear();
  std::fill(bins_.begin(), bins_.end(), 0);
  const int n = cfg_.columns;
  const double step_deg = 360.0 / n;
  const bool have_rings = scan.ring.size() == scan.points.size();
  for (size_t i = 0; i < scan.points.size(); ++i) {
    const auto& p = scan.points[i];
    const double xy = std::hypot(double(p.x), double(p.y));
    const double r = std::hypot(xy, double(p.z));
    const double counts = std::round(r / vlp16::kDistanceUnit);
    if (!(counts >= 1 && counts <= 65535)) {
      ++stats_.points_out_of_range;
      continue;
    }
    int ring = 0;
    if (have_rings) {
      ring = scan.ring[i];
    } else {
      ring = static_cast<int>(std::lround((std::atan2(double(p.z), xy) * 180.0 / M_PI + 15.0) / 2.0));
    }
    ring = std::clamp(ring, 0, vlp16::kLasers - 1);
    double az = std::atan2(-double(p.y), double(p.x)) * 180.0 / M_PI;  // clockwise from forward
    if (az < 0) az += 360.0;
    const int col = static_cast<int>(std::lround(az / step_deg)) % n;
    uint16_t& bin = bins_[static_cast<size_t>(col) * vlp16::kLasers + vlp16::ring_to_laser(ring)];
    const auto c = static_cast<uint16_t>(counts);
    if (bin != 0) ++stats_.points_merged;
    if (bin == 0 || c < bin) bin = c;
  }
  const auto stamp_us = static_cast<uint64_t>(scan.stamp.count() / 1000);
  const double packet_us = cfg_.scan_period_s * 1e6 / packets_per_scan_;
  out.resize(static_cast<size_t>(packets_per_scan_));
  for (int k = 0; k < packets_per_scan_; ++k) {
    vlp16::Packet pkt;
    pkt.timestamp_us = static_cast<uint32_t>((stamp_us + static_cast<uint64_t>(k * packet_us)) % 3600000000ULL);
    for (int b = 0; b < vlp16::kBlocks; ++b) {
      const int block = k * vlp16::kBlocks + b;
      const int col0 = 2 * block;
      pkt.blocks[b].azimuth = static_cast<uint16_t>(std::lround(col0 * step_deg * 100.0) % 36000);
      for (int seq = 0; seq < 2; ++seq) {
        const int col = col0 + seq;
        if (col >= n) continue;  // padding after the last firing of the turn
        for (int l = 0; l < vlp16::kLasers; ++l) {
          const uint16_t d = bins_[static_cast<size_t>(col) * vlp16::kLasers + l];
          auto& ret = pkt.blocks[b].returns[seq * vlp16::kLasers + l];
          ret.distance = d;
          ret.reflectivity = d ? cfg_.reflectivity : 0;
          if (d) ++stats_.points;
        }
      }
    }
    out[static_cast<size_t>(k)] = vlp16::encode_packet(pkt);
  }
  ++stats_.scans;
  stats_.packets += static_cast<uint64_t>(packets_per_scan_);
}

}  // namespace dvlc::drivers
