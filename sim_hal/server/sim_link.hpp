#pragma once
// The simulator link over Cyclone DDS (C API) on a domain of its own. The
// world opens one writer per robot (topic dvlc_sim_down_<id>) and one reader
// of dvlc_sim_up; a robot the reverse. Everything is reliable keep-last
// (64 per robot instance, far above one tick's samples) and volatile: a
// restarted daemon simply gets the next tick. One writer per topic and
// instance keeps each tick's samples in order (Body, Lidar, Camera..., Tick).
//
//   auto link = SimLink::open_robot({1, "config/cyclonedds.xml"}, 0, &err);
//   link->send(SimKind::Hello, t, 0, encode_text("{...}"));
//   if (link->wait(20ms)) for (auto& m : link->take()) ...
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hal/clock.hpp"
#include "sim_hal/server/sim_wire.hpp"

namespace dvlc::sim {

struct SimLinkConfig {
  int domain_id = 1;
  std::string cyclone_config;  // path, file:// URI or inline XML; "" = Cyclone's defaults
};

struct SimMessage {
  int robot = 0;
  SimKind kind = SimKind::Tick;
  hal::Time time{0};
  uint64_t seq = 0;
  std::vector<uint8_t> payload;
};

struct SimLinkStats {
  uint64_t samples_sent = 0, bytes_sent = 0, samples_received = 0, bytes_received = 0, write_errors = 0;
  std::string last_error;
};

class SimLink {
 public:
  static std::unique_ptr<SimLink> open_world(const SimLinkConfig& cfg, const std::vector<int>& robots,
                                             std::string* error);
  static std::unique_ptr<SimLink> open_robot(const SimLinkConfig& cfg, int robot, std::string* error);
  ~SimLink();
  SimLink(const SimLink&) = delete;
  SimLink& operator=(const SimLink&) = delete;

  // World: to `robot`'s down topic. Robot: up (robot = self).
  bool send(int robot, SimKind kind, hal::Time t, uint64_t seq, const std::vector<uint8_t>& payload);
  bool send(SimKind kind, hal::Time t, uint64_t seq, const std::vector<uint8_t>& payload) {
    return send(self_, kind, t, seq, payload);
  }
  // Everything that has arrived, in order per writer; never blocks.
  std::vector<SimMessage> take();
  // Blocks until data is available or the timeout passes; true when available.
  bool wait(hal::Duration timeout);
  // Writers matched on the reader (world: daemons connected; robot: 1 = world).
  int matched_writers() const;
  const SimLinkStats& stats() const { return stats_; }

 private:
  SimLink() = default;
  bool setup(const SimLinkConfig& cfg, bool world, const std::vector<int>& robots, std::string* error);
  int32_t writer_for(int robot) const;

  bool world_ = false;
  int self_ = -1;
  int32_t domain_ = 0, participant_ = 0, reader_ = 0, waitset_ = 0, readcond_ = 0;
  std::vector<std::pair<int, int32_t>> writers_;  // robot -> writer
  SimLinkStats stats_;
};

}  // namespace dvlc::sim
