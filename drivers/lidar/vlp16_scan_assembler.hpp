#pragma once
// Assembles VLP-16 packets into full sweeps (hal::LidarScan). A sweep ends
// when the firing azimuth passes the cut angle (0 deg, the forward axis)
// going forward; a firing whose azimuth moves backwards (interpolation
// jitter) stays in the current sweep. The scan is stamped with the receive
// time of its first packet. Points keep the VLP-16 ring numbering of
// vlp16_codec.hpp (ring 0 = -15 deg), as the simulated LiDAR does.
#include <cstdint>
#include <optional>
#include <span>

#include "drivers/lidar/vlp16_codec.hpp"
#include "hal/types.hpp"

namespace dvlc::drivers {

struct Vlp16AssemblerConfig {
  double min_range = 0.1;    // m: closer returns are dropped (the sensor's own body)
  double max_range = 100.0;  // m: VLP-16 nominal range
};

struct Vlp16AssemblerStats {
  uint64_t packets = 0;
  uint64_t bad_packets = 0;     // decode errors
  uint64_t scans = 0;           // completed sweeps
  uint64_t scans_overwritten = 0;  // completed but not taken before the next one
  uint64_t points = 0;
  uint64_t out_of_range = 0;
  vlp16::DecodeResult last_error = vlp16::DecodeResult::Ok;
};

class Vlp16ScanAssembler {
 public:
  explicit Vlp16ScanAssembler(Vlp16AssemblerConfig cfg = {}) : cfg_(cfg) {}

  // One datagram; true when a sweep completed (take() returns it).
  bool add_packet(std::span<const uint8_t> bytes, hal::Time received);
  bool add_packet(const vlp16::Packet& packet, hal::Time received);
  // The newest completed sweep, once.
  std::optional<hal::LidarScan> take();
  // Ends the sweep in progress now (end of a recording, tests).
  bool flush();

  const Vlp16AssemblerStats& stats() const { return stats_; }
  size_t points_in_progress() const { return current_.points.size(); }

 private:
  void add_point(const vlp16::Point& p);
  void complete();

  Vlp16AssemblerConfig cfg_;
  hal::LidarScan current_;
  bool current_started_ = false;
  std::optional<hal::LidarScan> done_;
  int prev_az_ = -1;
  Vlp16AssemblerStats stats_;
};

}  // namespace dvlc::drivers
