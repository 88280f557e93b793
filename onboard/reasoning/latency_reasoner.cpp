#include "onboard/reasoning/latency_reasoner.hpp"

#include <algorithm>

namespace dvlc::onboard {

namespace {
uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
}  // namespace

double LatencyModel::mean_for(PromptType t) const {
  auto it = mean_by_type_s.find(t);
  return it != mean_by_type_s.end() ? it->second : mean_s;
}

LatencyReasoner::LatencyReasoner(std::unique_ptr<ImmediateAnswerer> answerer, const hal::Clock& clock, LatencyModel model)
    : answerer_(std::move(answerer)), clock_(clock), model_(std::move(model)) {}

std::string LatencyReasoner::name() const { return answerer_ ? answerer_->name() : "none"; }

hal::Duration LatencyReasoner::latency_for(PromptType t, uint64_t call) const {
  const uint64_t h = splitmix64(model_.seed * 0x100000001b3ULL ^ splitmix64(call));
  const double u = static_cast<double>(h >> 11) / static_cast<double>(1ULL << 53) * 2.0 - 1.0;  // [-1, 1)
  const double s = std::max(0.0, model_.mean_for(t) * (1.0 + model_.jitter * u));
  return hal::from_seconds(s);
}

hal::Duration LatencyReasoner::peek_latency(PromptType t) const { return latency_for(t, call_); }

Ticket LatencyReasoner::submit(ReasonerRequest request) {
  const Ticket t = next_++;
  Pending p;
  p.latency = latency_for(request.type, call_++);
  p.ready = clock_.now() + p.latency;
  p.request = std::make_shared<const ReasonerRequest>(std::move(request));
  ++stats_.calls;
  if (answerer_) answerer_->expect(t, p.request);
  pending_.emplace(t, std::move(p));
  return t;
}

std::optional<ReasonerReply> LatencyReasoner::poll(Ticket ticket) {
  auto it = pending_.find(ticket);
  if (it == pending_.end() || clock_.now() < it->second.ready) return std::nullopt;
  const Pending& p = it->second;
  ReasonerReply r;
  if (answerer_) {
    r = answerer_->answer_expected(ticket, *p.request);
  } else {
    r.ok = false;
    r.error = "no answerer";
  }
  r.ticket = ticket;
  r.type = p.request->type;
  r.latency = p.latency;
  pending_.erase(it);
  stats_.latency_total_s += hal::to_seconds(r.latency);
  stats_.prompt_tokens += static_cast<uint64_t>(std::max(0, r.prompt_tokens));
  stats_.completion_tokens += static_cast<uint64_t>(std::max(0, r.completion_tokens));
  stats_.retries += static_cast<uint64_t>(std::max(0, r.retries));
  if (!r.ok) ++stats_.failures;
  return r;
}

void LatencyReasoner::cancel(Ticket ticket) {
  if (pending_.erase(ticket) && answerer_) answerer_->forget(ticket);
}

}  // namespace dvlc::onboard
