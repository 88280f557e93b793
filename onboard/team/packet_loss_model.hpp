#pragma once
// Team-message loss as the deployed transport (Cyclone DDS, QoS by topic in
// team_topics.hpp) turns it into delay or loss, for the in-process bus.
//
// Two independent faults, each drawn per message and receiver:
//  - packet loss P (transport): a message is sent as ceil(bytes /
//    fragment_bytes) packets (Cyclone's General/FragmentSize, 1344 B), each
//    lost with probability P. On a best-effort topic (dvlc_state) a message
//    with a lost packet is lost. On a reliable topic every round of
//    retransmission (the reader NACKs what the writer's next heartbeat says
//    it missed) resends the missing packets after `retransmit_interval`
//    (Cyclone's HeartbeatInterval and NackDelay are both 100 ms), each lost
//    again with P, until all are through: the message arrives rounds *
//    interval late, and never before an earlier message of the same sender
//    on the same topic (in order per writer, so one loss delays what follows
//    it). After `max_retransmits` rounds it is given up (counted).
//  - message drop D (application level, every topic): the message vanishes,
//    whatever its topic. Harsher than any reliable transport.
// Deterministic for a seed: the first transmission's draws depend only on the
// seed and the message sizes (not on P), retransmissions and drops draw from
// streams of their own. Writer history depth is not modelled (a reliable
// message is never superseded by a newer one on its topic).
#include <cstdint>
#include <map>
#include <random>
#include <tuple>

#include "hal/clock.hpp"
#include "onboard/team/team_topics.hpp"

namespace dvlc::onboard {

struct PacketLossConfig {
  double packet_loss = 0;   // per packet and receiver, [0, 1]
  double message_drop = 0;  // per message and receiver, every topic, [0, 1]
  hal::Duration retransmit_interval = std::chrono::milliseconds(100);
  int max_retransmits = 40;        // rounds before a reliable message is given up
  uint32_t fragment_bytes = 1344;  // packet payload size
};

struct PacketLossStats {
  uint64_t offered = 0;  // messages x receivers
  // packet loss
  uint64_t packets = 0, packets_lost = 0;
  uint64_t retransmissions = 0;        // packets resent
  uint64_t messages_retransmitted = 0; // reliable messages that needed at least one round
  uint64_t delayed = 0;                // reliable messages late (own rounds or behind an earlier one)
  uint64_t best_effort_lost = 0, gave_up = 0;
  double extra_delay_s = 0, max_extra_delay_s = 0;  // sum and max over delayed messages
  // message drop
  uint64_t drops = 0;
  uint64_t dropped() const { return best_effort_lost + gave_up + drops; }
  double mean_extra_delay_s() const { return delayed ? extra_delay_s / static_cast<double>(delayed) : 0.0; }
};

class PacketLossModel {
 public:
  PacketLossModel(PacketLossConfig cfg, uint64_t seed);

  struct Outcome {
    bool delivered = false;
    hal::Time due{0};  // when the receiver has it (delivered only)
    int rounds = 0;    // retransmission rounds it took
  };
  // One message of `wire_bytes` from sender to receiver on `topic`, sent at
  // `sent` with the link's one-way `latency`.
  Outcome offer(int sender, int receiver, TeamTopic topic, uint32_t wire_bytes, hal::Time sent,
                hal::Duration latency);

  void set_packet_loss(double p);
  void set_message_drop(double p);
  void set_retransmit_interval(hal::Duration d) { cfg_.retransmit_interval = d; }
  // The robot's streams start afresh (it went down: a new writer, a new reader).
  void forget(int robot);
  const PacketLossConfig& config() const { return cfg_; }
  const PacketLossStats& stats() const { return stats_; }

 private:
  PacketLossConfig cfg_;
  std::mt19937_64 first_, rexmit_, drop_;
  std::map<std::tuple<int, int, TeamTopic>, hal::Time> last_due_;  // (sender, receiver, topic)
  PacketLossStats stats_;
};

}  // namespace dvlc::onboard
