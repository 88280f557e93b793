#pragma once
// A single-threaded CANopen master on one hal::CanBus: NMT, the heartbeat
// producer (every kHeartbeatPeriod), an optional SYNC producer, the SDO
// client, heartbeat consumption of its drives, EMCY and TPDO dispatch to the
// CiA 402 drives it owns. Its owner calls poll() from its loop; nothing here
// sleeps or starts a thread.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "drivers/canopen/can_config.hpp"
#include "drivers/canopen/canopen_codec.hpp"
#include "drivers/canopen/cia402_drive.hpp"
#include "drivers/canopen/sdo_client.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"

namespace dvlc::drivers::canopen {

struct MasterStats {
  uint64_t polls = 0, frames_in = 0, heartbeats_sent = 0, syncs_sent = 0, emcy = 0, unhandled = 0, send_failures = 0;
  uint64_t nodes_lost = 0;
};

struct NodeInfo {
  std::optional<NmtState> state;
  hal::Time last_heartbeat{0};
  bool lost = false;
};

class CanopenMaster {
 public:
  static constexpr int kMaxFramesPerPoll = 512;

  CanopenMaster(hal::CanBus& bus, const hal::Clock& clock, const MasterConfig& cfg = {});
  CanopenMaster(const CanopenMaster&) = delete;
  CanopenMaster& operator=(const CanopenMaster&) = delete;

  // A drive of this master (owned by it); configure() or enable() it next.
  Cia402Drive& add_drive(const DriveConfig& cfg);
  Cia402Drive* drive(uint8_t node);

  // Reads every pending frame, runs the timers (heartbeat, SYNC, SDO) and
  // every drive. Call every few milliseconds (10 ms or faster).
  void poll(hal::Time now);
  void poll() { poll(clock_.now()); }

  void send_nmt(NmtCommand cmd, uint8_t node);
  SdoClient& sdo() { return sdo_; }
  const NodeInfo* node(uint8_t id) const;
  hal::CanBus& bus() { return bus_; }
  const hal::Clock& clock() const { return clock_; }
  const MasterConfig& config() const { return cfg_; }
  const MasterStats& stats() const { return stats_; }
  // Several lines: the master, the bus, one per drive.
  std::string status() const;

 private:
  void dispatch(const hal::CanFrame& f, hal::Time now);

  hal::CanBus& bus_;
  const hal::Clock& clock_;
  MasterConfig cfg_;
  SdoClient sdo_;
  std::vector<std::unique_ptr<Cia402Drive>> drives_;
  std::map<uint8_t, NodeInfo> nodes_;
  std::optional<hal::Time> last_heartbeat_, last_sync_;
  uint8_t sync_counter_ = 0;
  MasterStats stats_;
};

}  // namespace dvlc::drivers::canopen
