#include "onboard/team/memory_team_link.hpp"

#include <algorithm>

namespace dvlc::onboard {

MemoryTeamBus::MemoryTeamBus(const hal::Clock& clock, hal::Duration latency, double loss, uint64_t seed)
    : clock_(clock), latency_(latency), loss_(PacketLossConfig{.packet_loss = loss}, seed) {}

int MemoryTeamBus::slot(int robot) const {
  const auto it = std::find(members_.begin(), members_.end(), robot);
  return it == members_.end() ? -1 : static_cast<int>(it - members_.begin());
}

void MemoryTeamBus::attach(int robot) {
  if (slot(robot) >= 0) return;
  members_.push_back(robot);
  queues_.emplace_back();
  seq_.push_back(0);
  held_.emplace_back();
}

void MemoryTeamBus::defer_posts(bool on) {
  if (!on) flush_posts();
  deferred_ = on;
}

void MemoryTeamBus::flush_posts() {
  for (size_t s = 0; s < held_.size(); ++s) {
    auto held = std::move(held_[s]);
    held_[s].clear();
    for (auto& h : held) deliver(static_cast<int>(s), std::move(h.msg), h.wire_bytes);
  }
}

void MemoryTeamBus::set_down(int robot, bool down) {
  down_.erase(std::remove(down_.begin(), down_.end(), robot), down_.end());
  if (down) down_.push_back(robot);
  if (down) {
    loss_.forget(robot);
    const int s = slot(robot);
    if (s >= 0) queues_[s].clear();
  }
}

void MemoryTeamBus::post(int sender, TeamMessage msg, uint32_t wire_bytes) {
  const int s = slot(sender);
  if (s < 0 || std::find(down_.begin(), down_.end(), sender) != down_.end()) return;
  if (deferred_) {
    held_[s].push_back({std::move(msg), wire_bytes});
    return;
  }
  deliver(s, std::move(msg), wire_bytes);
}

void MemoryTeamBus::deliver(int s, TeamMessage msg, uint32_t wire_bytes) {
  const int sender = members_[s];
  if (std::find(down_.begin(), down_.end(), sender) != down_.end()) return;
  Envelope env{sender, ++seq_[s], clock_.now(), wire_bytes, std::move(msg)};
  const TeamTopic topic = topic_of(env.body);
  for (size_t i = 0; i < members_.size(); ++i) {
    if (static_cast<int>(i) == s) continue;
    if (std::find(down_.begin(), down_.end(), members_[i]) != down_.end()) continue;
    const auto o = loss_.offer(sender, members_[i], topic, wire_bytes, env.sent, latency_);
    if (o.delivered) queues_[i].emplace(o.due, env);
  }
}

std::optional<Envelope> MemoryTeamBus::take(int receiver) {
  const int s = slot(receiver);
  if (s < 0) return std::nullopt;
  auto& q = queues_[s];
  if (q.empty() || q.begin()->first > clock_.now()) return std::nullopt;
  Envelope e = std::move(q.begin()->second);
  q.erase(q.begin());
  return e;
}

MemoryTeamLink::MemoryTeamLink(MemoryTeamBus& bus, int self) : bus_(bus), self_(self) { bus_.attach(self); }

void MemoryTeamLink::publish(const TeamMessage& msg) {
  const size_t n = encoded_size(msg);
  ++stats_.sent;
  stats_.bytes_sent += n;
  stats_.bytes_sent_by_kind[message_kind(msg)] += n;
  bus_.post(self_, msg, static_cast<uint32_t>(n));
}

std::optional<Envelope> MemoryTeamLink::receive() {
  auto e = bus_.take(self_);
  if (e) {
    ++stats_.received;
    stats_.bytes_received += e->wire_bytes;
  }
  return e;
}

}  // namespace dvlc::onboard
