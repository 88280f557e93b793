#pragma once
// Sends a sweep as VLP-16 data packets over UDP (the simulator's side of the
// VLP-16 path: a simulated LiDAR scan -> Vlp16ScanEncoder -> datagrams to the
// daemon's Vlp16Lidar, e.g. on 127.0.0.1:2368).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "drivers/can/setup_status.hpp"
#include "drivers/lidar/vlp16_scan_encoder.hpp"
#include "hal/can_bus.hpp"

namespace dvlc::drivers {

struct Vlp16SenderStats {
  uint64_t scans = 0;
  uint64_t datagrams = 0;
  uint64_t send_errors = 0;
};

class Vlp16PacketSender {
 public:
  static std::unique_ptr<Vlp16PacketSender> open(const std::string& host, uint16_t port, Vlp16EncoderConfig enc,
                                                 SetupStatus& status);
  ~Vlp16PacketSender();
  Vlp16PacketSender(const Vlp16PacketSender&) = delete;
  Vlp16PacketSender& operator=(const Vlp16PacketSender&) = delete;

  // Encodes and sends one sweep; Error if any datagram could not be sent.
  hal::IoResult send_scan(const hal::LidarScan& scan);
  hal::IoResult send_packet(const Vlp16PacketBytes& packet);

  const Vlp16SenderStats& stats() const { return stats_; }
  const Vlp16ScanEncoder& encoder() const { return encoder_; }

 private:
  Vlp16PacketSender(int fd, Vlp16EncoderConfig enc) : fd_(fd), encoder_(enc) {}
  int fd_ = -1;
  Vlp16ScanEncoder encoder_;
  std::vector<Vlp16PacketBytes> packets_;
  Vlp16SenderStats stats_;
};

}  // namespace dvlc::drivers
