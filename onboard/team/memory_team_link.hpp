#pragma once
// The in-process team bus: every robot's MemoryTeamLink is attached to one
// MemoryTeamBus; a message reaches the others after `latency`. Loss is that
// of PacketLossModel (packet_loss_model.hpp): packet loss `loss` as Cyclone
// DDS turns it into delay (reliable topics, retransmitted, in order per
// sender and topic) or loss (best-effort state), and, separately, message
// drop on every topic (set_drop). Deterministic for a seed; time from the
// injected clock.
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "hal/clock.hpp"
#include "onboard/team/packet_loss_model.hpp"
#include "onboard/team/team_link.hpp"

namespace dvlc::onboard {

class MemoryTeamBus {
 public:
  // loss: packet loss probability (PacketLossConfig::packet_loss).
  MemoryTeamBus(const hal::Clock& clock, hal::Duration latency, double loss, uint64_t seed);
  void attach(int robot);
  void post(int sender, TeamMessage msg, uint32_t wire_bytes);
  std::optional<Envelope> take(int receiver);
  void set_latency(hal::Duration d) { latency_ = d; }
  void set_loss(double p) { loss_.set_packet_loss(p); }   // packet loss (transport)
  void set_drop(double p) { loss_.set_message_drop(p); }  // message drop, every topic
  void set_retransmit_interval(hal::Duration d) { loss_.set_retransmit_interval(d); }
  // A robot that is down neither sends nor receives.
  void set_down(int robot, bool down);
  // Agents ticking on several threads: while deferred, each sender's posts
  // are held (a sender posts only from its own thread) and flush_posts()
  // delivers them sender by sender, in the order of members, as if the
  // agents had ticked one after the other. The clock must not move between
  // the posts and the flush; take() meanwhile sees only earlier posts (with a
  // latency > 0, exactly what it would have seen).
  void defer_posts(bool on);
  void flush_posts();
  // Messages (x receivers) never delivered: best-effort lost, given up, dropped.
  uint64_t dropped() const { return loss_.stats().dropped(); }
  const PacketLossStats& loss_stats() const { return loss_.stats(); }
  const PacketLossConfig& loss_config() const { return loss_.config(); }

 private:
  const hal::Clock& clock_;
  hal::Duration latency_;
  PacketLossModel loss_;
  std::vector<int> members_;
  std::vector<int> down_;
  // By member slot, by due time (equal times in posting order).
  std::vector<std::multimap<hal::Time, Envelope>> queues_;
  std::vector<uint64_t> seq_;
  bool deferred_ = false;
  struct Held {
    TeamMessage msg;
    uint32_t wire_bytes;
  };
  std::vector<std::vector<Held>> held_;  // by member slot
  int slot(int robot) const;
  void deliver(int s, TeamMessage msg, uint32_t wire_bytes);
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
