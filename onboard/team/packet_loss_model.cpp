#include "onboard/team/packet_loss_model.hpp"

#include <algorithm>

namespace dvlc::onboard {

namespace {

double uniform(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

}  // namespace

PacketLossModel::PacketLossModel(PacketLossConfig cfg, uint64_t seed)
    : cfg_(cfg), first_(seed), rexmit_(seed ^ 0x9e3779b97f4a7c15ull), drop_(seed ^ 0xc2b2ae3d27d4eb4full) {
  set_packet_loss(cfg.packet_loss);
  set_message_drop(cfg.message_drop);
  cfg_.fragment_bytes = std::max<uint32_t>(1, cfg_.fragment_bytes);
  cfg_.max_retransmits = std::max(0, cfg_.max_retransmits);
}

void PacketLossModel::set_packet_loss(double p) { cfg_.packet_loss = std::clamp(p, 0.0, 1.0); }
void PacketLossModel::set_message_drop(double p) { cfg_.message_drop = std::clamp(p, 0.0, 1.0); }

void PacketLossModel::forget(int robot) {
  std::erase_if(last_due_, [robot](const auto& kv) {
    return std::get<0>(kv.first) == robot || std::get<1>(kv.first) == robot;
  });
}

PacketLossModel::Outcome PacketLossModel::offer(int sender, int receiver, TeamTopic topic, uint32_t wire_bytes,
                                                hal::Time sent, hal::Duration latency) {
  ++stats_.offered;
  Outcome out;
  // Every stream draws whatever the rates, so that one fault's pattern does
  // not depend on the other's rate.
  const bool dropped = uniform(drop_) < cfg_.message_drop;
  const uint32_t n = std::max<uint32_t>(1, (wire_bytes + cfg_.fragment_bytes - 1) / cfg_.fragment_bytes);
  uint32_t missing = 0;
  for (uint32_t i = 0; i < n; ++i) missing += uniform(first_) < cfg_.packet_loss;
  if (dropped) {
    ++stats_.drops;
    return out;
  }
  stats_.packets += n;
  stats_.packets_lost += missing;
  if (missing > 0 && !topic_reliable(topic)) {
    ++stats_.best_effort_lost;
    return out;
  }
  while (missing > 0 && out.rounds < cfg_.max_retransmits) {
    ++out.rounds;
    stats_.packets += missing;
    stats_.retransmissions += missing;
    uint32_t still = 0;
    for (uint32_t i = 0; i < missing; ++i) still += uniform(rexmit_) < cfg_.packet_loss;
    stats_.packets_lost += still;
    missing = still;
  }
  if (out.rounds > 0) ++stats_.messages_retransmitted;
  if (missing > 0) {
    ++stats_.gave_up;
    return out;
  }
  const hal::Time on_time = sent + latency;
  out.due = on_time + out.rounds * cfg_.retransmit_interval;
  if (topic_reliable(topic)) {
    auto [it, fresh] = last_due_.try_emplace({sender, receiver, topic}, out.due);
    if (!fresh) {
      out.due = std::max(out.due, it->second);
      it->second = out.due;
    }
  }
  out.delivered = true;
  if (out.due > on_time) {
    const double late = hal::to_seconds(out.due - on_time);
    ++stats_.delayed;
    stats_.extra_delay_s += late;
    stats_.max_extra_delay_s = std::max(stats_.max_extra_delay_s, late);
  }
  return out;
}

}  // namespace dvlc::onboard
