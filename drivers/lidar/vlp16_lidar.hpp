#pragma once
// hal::Lidar for a Velodyne VLP-16 on the network: receives its data packets
// on UDP (port 2368 by default), assembles full sweeps and hands out the
// newest one. poll() drains the socket without blocking (the sensor sends
// ~754 packets/s; the socket buffer holds several sweeps between polls), so
// it is safe to call from the agent's single-threaded loop. Scans are stamped
// with the injected clock when their first packet is read.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "drivers/can/setup_status.hpp"
#include "drivers/lidar/vlp16_scan_assembler.hpp"
#include "hal/clock.hpp"
#include "hal/sensors.hpp"

namespace dvlc::drivers {

struct Vlp16LidarConfig {
  std::string bind_address = "0.0.0.0";  // 127.0.0.1 for the simulator on loopback
  uint16_t port = vlp16::kDefaultPort;    // 0 = ephemeral (tests)
  double min_range = 0.3;                 // m
  double max_range = 100.0;               // m
  double mount_height = 0.0;              // m above the body origin
  int receive_buffer_bytes = 4 << 20;
};

struct Vlp16LidarStats {
  uint64_t datagrams = 0;
  uint64_t wrong_size = 0;     // not 1206 bytes (position packets on 8308 never arrive here)
  uint64_t receive_errors = 0;
  hal::Time last_packet{-1};   // clock time of the last datagram, -1 = none yet
};

class Vlp16Lidar final : public hal::Lidar {
 public:
  static std::unique_ptr<Vlp16Lidar> open(const Vlp16LidarConfig& cfg, const hal::Clock& clock,
                                          SetupStatus& status);
  ~Vlp16Lidar() override;
  Vlp16Lidar(const Vlp16Lidar&) = delete;
  Vlp16Lidar& operator=(const Vlp16Lidar&) = delete;

  std::optional<hal::LidarScan> poll() override;
  double max_range() const override { return cfg_.max_range; }
  double mount_height() const override { return cfg_.mount_height; }

  // Blocks until a datagram is readable or the timeout passes (tests, a
  // dedicated reader thread); true when readable.
  bool wait_readable(hal::Duration timeout) const;
  // Ends the sweep in progress now, for a sender that knows where its sweeps
  // end (the simulator on loopback): the next poll() returns it instead of
  // waiting for the next sweep's first packet. True when a sweep was open.
  bool end_sweep() { return assembler_.flush(); }
  uint16_t port() const { return port_; }
  int fd() const { return fd_; }
  const Vlp16LidarStats& stats() const { return stats_; }
  const Vlp16AssemblerStats& assembler_stats() const { return assembler_.stats(); }
  std::string status() const;

 private:
  Vlp16Lidar(const Vlp16LidarConfig& cfg, const hal::Clock& clock, int fd, uint16_t port);

  Vlp16LidarConfig cfg_;
  const hal::Clock& clock_;
  int fd_ = -1;
  uint16_t port_ = 0;
  Vlp16ScanAssembler assembler_;
  Vlp16LidarStats stats_;
};

}  // namespace dvlc::drivers
