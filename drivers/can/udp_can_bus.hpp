#pragma once
// udp:239.x.y.z:PORT — a CAN bus shared by processes on one host through UDP
// multicast on the loopback interface (IP_MULTICAST_LOOP), one cannelloni v2
// packet per frame. Each member receives on the group port and sends from a
// socket of its own (127.0.0.1, ephemeral port); datagrams whose source is the
// member's own send socket are dropped, so every frame reaches every OTHER
// member, as on a bus. Timestamps come from the injected clock.
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "drivers/can/setup_status.hpp"
#include "hal/can_bus.hpp"

namespace dvlc::drivers {

class UdpCanBus final : public hal::CanBus {
 public:
  // "239.1.2.3", 20000. On failure returns null and says why in `status`.
  static std::unique_ptr<UdpCanBus> open(const std::string& group, uint16_t port, const hal::Clock& clock,
                                         SetupStatus& status);
  ~UdpCanBus() override;
  UdpCanBus(const UdpCanBus&) = delete;
  UdpCanBus& operator=(const UdpCanBus&) = delete;

  hal::IoResult send(const hal::CanFrame& frame, hal::Duration deadline) override;
  hal::IoResult receive(hal::CanFrame& frame, hal::Duration timeout) override;
  bool set_filters(std::span<const hal::CanFilter> filters) override;
  hal::CanBusState state() const override { return hal::CanBusState::ErrorActive; }
  hal::CanBusStats stats() const override;
  std::string status() const override;
  std::string uri() const override;

  // The port this member sends from (its identity on the bus).
  uint16_t sender_port() const { return own_port_; }

 private:
  UdpCanBus(const hal::Clock& clock) : clock_(clock) {}
  bool pop_pending(hal::CanFrame& frame);
  // Reads every datagram that is ready without waiting.
  void drain_socket();

  const hal::Clock& clock_;
  std::string group_;
  uint16_t port_ = 0;
  uint32_t group_addr_ = 0;  // network order
  int rx_fd_ = -1;
  int tx_fd_ = -1;
  uint16_t own_port_ = 0;
  uint8_t seq_no_ = 0;
  mutable std::mutex mu_;
  std::deque<hal::CanFrame> pending_;
  std::vector<hal::CanFilter> filters_;
  hal::CanBusStats stats_;
  std::string last_error_;
};

}  // namespace dvlc::drivers
