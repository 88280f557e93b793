#pragma once
// hal::PoseSource fed by external odometry datagrams (odometry_datagram.hpp)
// over UDP. latest() drains the socket without blocking and returns the
// newest pose, stamped with the injected clock when it was read, or nothing
// when no pose arrived within the staleness limit: a stalled odometry
// process stops the robot's motion instead of steering it on an old pose.
// Datagrams older than the newest (by seq) are dropped; a seq jump back by
// more than kRestartGap is taken as a restarted sender and accepted.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "drivers/can/setup_status.hpp"
#include "drivers/odometry/odometry_datagram.hpp"
#include "hal/clock.hpp"
#include "hal/sensors.hpp"

namespace dvlc::drivers {

using namespace std::chrono_literals;

struct UdpPoseSourceConfig {
  std::string bind_address = "127.0.0.1";  // the odometry process runs on the robot's computer
  uint16_t port = odometry::kDefaultPort;  // 0 = ephemeral (tests)
  hal::Duration staleness = 200ms;
};

struct UdpPoseSourceStats {
  uint64_t datagrams = 0;
  uint64_t accepted = 0;
  uint64_t malformed = 0;
  uint64_t out_of_order = 0;
  uint64_t stale_reads = 0;  // latest() calls that returned nothing because the pose was too old
  odometry::DecodeResult last_error = odometry::DecodeResult::Ok;
};

class UdpPoseSource final : public hal::PoseSource {
 public:
  static constexpr uint32_t kRestartGap = 1000;

  static std::unique_ptr<UdpPoseSource> open(const UdpPoseSourceConfig& cfg, const hal::Clock& clock,
                                             SetupStatus& status);
  ~UdpPoseSource() override;
  UdpPoseSource(const UdpPoseSource&) = delete;
  UdpPoseSource& operator=(const UdpPoseSource&) = delete;

  std::optional<hal::PoseStamped> latest() override;

  bool wait_readable(hal::Duration timeout) const;
  uint16_t port() const { return port_; }
  // Age of the newest pose on the injected clock (nothing before the first).
  std::optional<hal::Duration> age() const;
  const UdpPoseSourceStats& stats() const { return stats_; }
  std::string status() const;

 private:
  UdpPoseSource(const UdpPoseSourceConfig& cfg, const hal::Clock& clock, int fd, uint16_t port);
  void drain();

  UdpPoseSourceConfig cfg_;
  const hal::Clock& clock_;
  int fd_ = -1;
  uint16_t port_ = 0;
  std::optional<hal::PoseStamped> last_;
  uint32_t last_seq_ = 0;
  UdpPoseSourceStats stats_;
};

}  // namespace dvlc::drivers
