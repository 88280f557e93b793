#pragma once
// The inverse of the VLP-16 driver: a hal::LidarScan (sensor frame, 16 rings
// over +-15 deg, as the simulated LiDAR produces) to the data packets a
// VLP-16 would send for it, so that a simulated robot's LiDAR can go through
// the real driver. Points are binned into `columns` firings per turn (two
// firings per block, 12 blocks per packet, starting at azimuth 0); a bin
// keeps its nearest point. Range is quantized to 2 mm and azimuth to the
// firing grid: decoding gives each point back at its firing's azimuth and its
// laser's exact elevation.
#include <array>
#include <cstdint>
#include <vector>

#include "drivers/lidar/vlp16_codec.hpp"
#include "hal/types.hpp"

namespace dvlc::drivers {

struct Vlp16EncoderConfig {
  int columns = 1800;            // firings per turn (even; 1800 = 0.2 deg at 10 Hz)
  double scan_period_s = 0.1;    // spreads the packet timestamps over one turn
  uint8_t reflectivity = 100;    // written for every return
};

struct Vlp16EncoderStats {
  uint64_t scans = 0;
  uint64_t packets = 0;
  uint64_t points = 0;
  uint64_t points_merged = 0;     // a nearer point already held the bin
  uint64_t points_out_of_range = 0;  // beyond 131 m or at the origin
};

using Vlp16PacketBytes = std::array<uint8_t, vlp16::kPacketSize>;

class Vlp16ScanEncoder {
 public:
  explicit Vlp16ScanEncoder(Vlp16EncoderConfig cfg = {});
  // The packets of one turn, in firing order; `out` is cleared first.
  void encode(const hal::LidarScan& scan, std::vector<Vlp16PacketBytes>& out);
  int packets_per_scan() const { return packets_per_scan_; }
  const Vlp16EncoderStats& stats() const { return stats_; }

 private:
  Vlp16EncoderConfig cfg_;
  int packets_per_scan_ = 0;
  std::vector<uint16_t> bins_;  // columns x 16 lasers, distance units
  Vlp16EncoderStats stats_;
};

}  // namespace dvlc::drivers
