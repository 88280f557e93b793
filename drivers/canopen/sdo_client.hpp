#pragma once
// Expedited SDO client: one transfer in flight per node, the rest queued;
// every transfer ends in its callback with the value, or with a readable
// error (server abort with its code and text, or a timeout, after which the
// client sends an abort 0x05040000 to the server).
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "drivers/canopen/canopen_codec.hpp"
#include "hal/can_bus.hpp"

namespace dvlc::drivers::canopen {

struct SdoResult {
  bool ok = false;
  uint32_t value = 0;       // upload: the value read
  uint32_t abort_code = 0;  // set on a server abort or a timeout
  std::string error;        // "node 3 SDO write 0x6060:00: 0x06090030 invalid value for parameter"
};

using SdoCallback = std::function<void(const SdoResult&)>;

struct SdoClientStats {
  uint64_t requests = 0, completed = 0, aborted = 0, timeouts = 0, send_failures = 0;
};

class SdoClient {
 public:
  SdoClient(hal::CanBus& bus, hal::Duration timeout, hal::Duration send_deadline);

  void write(uint8_t node, uint16_t index, uint8_t sub, uint32_t value, uint8_t size, SdoCallback cb);
  void read(uint8_t node, uint16_t index, uint8_t sub, SdoCallback cb);
  // Consumes SDO responses; true when the frame was one.
  bool handle(const hal::CanFrame& f, hal::Time now);
  // Starts queued transfers and expires the overdue one.
  void poll(hal::Time now);
  bool idle(uint8_t node) const;
  // Drops every queued and in-flight transfer of a node (callbacks not called).
  void cancel(uint8_t node);
  const SdoClientStats& stats() const { return stats_; }

 private:
  struct Transfer {
    bool write = false;
    uint8_t node = 0;
    uint16_t index = 0;
    uint8_t sub = 0;
    uint32_t value = 0;
    uint8_t size = 4;
    SdoCallback cb;
    std::optional<hal::Time> sent_at;
  };
  std::string describe(const Transfer& t) const;
  void finish(uint8_t node, SdoResult r);

  hal::CanBus& bus_;
  hal::Duration timeout_;
  hal::Duration send_deadline_;
  std::map<uint8_t, std::deque<Transfer>> queues_;
  SdoClientStats stats_;
};

}  // namespace dvlc::drivers::canopen
