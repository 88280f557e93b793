#pragma once
// The in-process team bus: every robot's MemoryTeamLink is attached to one
// MemoryTeamBus; a message reaches the others after `latency`, or is lost
// with probability `loss` (deterministic for a seed). Time from the injected
// clock.
#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <vector>

#include "hal/clock.hpp"
#include "onboard/team/team_link.hpp"

namespace dvlc::onboard {

class MemoryTeamBus {
 public:
  MemoryTeamBus(const hal::Clock& clock, hal::Duration latency, double loss, uint64_t seed);
  void attach(int robot);
  void post(int sender, TeamMessage msg, uint32_t wire_bytes);
  std::optional<Envelope> take(int receiver);
  void set_latency(hal::Duration d) { latency_ = d; }
  void set_loss(double p) { loss_ = p; }
  // A robot that is down neither sends nor receives.
  void set_down(int robot, bool down);
  uint64_t dropped() const { return dropped_; }

 private:
  struct Pending {
    hal::Time due;
    Envelope env;
  };
  const hal::Clock& clock_;
  hal::Duration latency_;
  double loss_;
  std::mt19937_64 rng_;
  std::vector<int> members_;
  std::vector<int> down_;
  std::vector<std::deque<Pending>> queues_;  // by member slot
  std::vector<uint64_t> seq_;
  uint64_t dropped_ = 0;
  int slot(int robot) const;
};

class MemoryTeamLink final : public TeamLink {
 public:
  MemoryTeamLink(MemoryTeamBus& bus, int self);
  int self_id() const override { return self_; }
  void publish(const TeamMessage& msg) override;
  std::optional<Envelope> receive() override;
  const LinkStats& stats() const override { return stats_; }

 private:
  MemoryTeamBus& bus_;
  int self_;
  LinkStats stats_;
};

}  // namespace dvlc::onboard
