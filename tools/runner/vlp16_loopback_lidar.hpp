#pragma once
// A simulated robot's LiDAR through the real VLP-16 path (`dvlc run --lidar
// vlp16`): every sweep of the simulated LiDAR is encoded as the 1206-byte data
// packets a VLP-16 would send (Vlp16ScanEncoder), sent over UDP on loopback
// (Vlp16PacketSender) to a Vlp16Lidar driver bound on 127.0.0.1, which
// assembles them into the scan the agent sees.
//
// Conversion: the VLP-16 fires its 16 lasers once every 55.296 us, so turning
// at the simulated sweep rate f it fires 1 / (f x 55.296 us) times per turn
// (4522 at 4 Hz, 0.080 deg apart; the VLP-16 itself turns at 5 to 20 Hz).
// A simulated point lands on the nearest firing of its laser (the lasers'
// elevations, -15..15 deg by 2, are the simulated rings'), its range is
// quantized to 2 mm, and it comes back at the firing's azimuth: at most half
// a firing step (0.04 deg) and 1 mm from where the simulator put it.
//
// Deterministic on the virtual clock: poll() sends the sweep in chunks and
// drains the receiver between them (the socket buffer never overflows), then
// waits (wall time, bounded by max_wait) until every packet of the sweep has
// arrived, and ends the sweep: the agent gets the sweep in the same tick, as
// with the simulated LiDAR. A sweep whose packets did not all arrive in time
// is handed out incomplete and counted (sweeps_incomplete).
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivers/lidar/vlp16_lidar.hpp"
#include "drivers/lidar/vlp16_packet_sender.hpp"
#include "drivers/lidar/vlp16_scan_encoder.hpp"
#include "hal/clock.hpp"
#include "hal/sensors.hpp"

namespace dvlc::sim {
class SimRobot;
}

namespace dvlc::tools {

// The VLP-16's firing cycle (one sequence of its 16 lasers).
constexpr double kVlp16FiringCycleS = 55.296e-6;

struct Vlp16LoopbackConfig {
  double sweep_rate_hz = 10.0;  // of the simulated LiDAR; sets the firing grid
  double min_range = 0.1;       // m, the driver's range filter
  double max_range = 100.0;     // m
  int chunk_packets = 32;       // packets sent between two drains of the receiver
  std::chrono::milliseconds max_wait{2000};  // for the packets of one sweep (wall time)
};

struct Vlp16LoopbackStats {
  uint64_t sweeps_in = 0;         // sweeps of the simulated LiDAR
  uint64_t points_in = 0;         // their points
  uint64_t packets_sent = 0;
  uint64_t send_errors = 0;
  uint64_t packets_received = 0;  // datagrams read by the driver
  uint64_t sweeps_out = 0;        // scans the driver assembled and the agent got
  uint64_t points_out = 0;
  uint64_t sweeps_incomplete = 0; // a packet missing after max_wait
};

class Vlp16LoopbackLidar final : public hal::Lidar {
 public:
  // Firings per turn of a VLP-16 turning at rate_hz (even: two per block).
  static int firings_per_turn(double rate_hz);
  // Binds the driver on 127.0.0.1 (ephemeral port) and connects the sender;
  // nullptr with `error` set when a socket cannot be opened.
  static std::unique_ptr<Vlp16LoopbackLidar> open(hal::Lidar& sim, const hal::Clock& clock,
                                                  const Vlp16LoopbackConfig& cfg, std::string* error);

  std::optional<hal::LidarScan> poll() override;
  double max_range() const override { return std::min(sim_.max_range(), cfg_.max_range); }
  double mount_height() const override { return sim_.mount_height(); }

  const Vlp16LoopbackStats& stats() const { return stats_; }
  const drivers::Vlp16Lidar& driver() const { return *driver_; }
  // The counters for report.json.
  nlohmann::json report() const;

 private:
  Vlp16LoopbackLidar(hal::Lidar& sim, const Vlp16LoopbackConfig& cfg, drivers::Vlp16EncoderConfig enc,
                     std::unique_ptr<drivers::Vlp16Lidar> driver, std::unique_ptr<drivers::Vlp16PacketSender> sender);
  // Reads what has arrived; a scan the driver completed on its own is kept.
  void drain();

  hal::Lidar& sim_;
  Vlp16LoopbackConfig cfg_;
  drivers::Vlp16ScanEncoder encoder_;
  std::unique_ptr<drivers::Vlp16Lidar> driver_;
  std::unique_ptr<drivers::Vlp16PacketSender> sender_;
  std::vector<drivers::Vlp16PacketBytes> packets_;
  std::optional<hal::LidarScan> ready_;
  Vlp16LoopbackStats stats_;
};

// The mission runner's hook: robot's LiDAR (rate and range from its
// configuration) through a new Vlp16LoopbackLidar, which becomes
// robot.hal().lidar; throws std::runtime_error when a socket cannot be opened.
std::unique_ptr<Vlp16LoopbackLidar> route_lidar_through_vlp16(sim::SimRobot& robot, const hal::Clock& clock);

}  // namespace dvlc::tools
