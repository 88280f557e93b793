#include "tools/runner/vlm_fault_reasoner.hpp"

namespace dvlc::tools {

namespace {
uint64_t mix(uint64_t x) {  // splitmix64 finaliser
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
constexpr const char* kMalformedReply =
    "Looking at the map, I would go to the area on the left, it seems the most promising. {area: left";
}  // namespace

VlmFaultReasoner::VlmFaultReasoner(std::unique_ptr<onboard::Reasoner> inner, const hal::Clock& clock,
                                   VlmFaultConfig cfg)
    : inner_(std::move(inner)), clock_(clock), cfg_(cfg) {}

double VlmFaultReasoner::draw(uint64_t call, uint64_t salt) const {
  return static_cast<double>(mix(cfg_.seed * 0x100000001b3ULL ^ mix(call * 4 + salt)) >> 11) * 0x1.0p-53;
}

onboard::Ticket VlmFaultReasoner::submit(onboard::ReasonerRequest request) {
  const uint64_t call = fstats_.calls++;
  const double t = hal::to_seconds(clock_.now());
  Entry e;
  e.type = request.type;
  if (t >= cfg_.outage_from_s && t < cfg_.outage_to_s) {
    ++fstats_.unreachable;
    e.fail_at_s = t + cfg_.connect_s;
    e.error = "model endpoint unreachable (connection refused)";
  } else if (draw(call, 1) < cfg_.timeout) {
    ++fstats_.timeouts;
    e.fail_at_s = t + cfg_.timeout_s;
    e.error = "model call timed out";
  } else {
    e.malformed = draw(call, 2) < cfg_.malformed;
    e.inner = inner_->submit(std::move(request));
  }
  const onboard::Ticket k = next_++;
  entries_.emplace(k, std::move(e));
  return k;
}

std::optional<onboard::ReasonerReply> VlmFaultReasoner::poll(onboard::Ticket ticket) {
  auto it = entries_.find(ticket);
  if (it == entries_.end()) return std::nullopt;
  Entry& e = it->second;
  const double t = hal::to_seconds(clock_.now());
  std::optional<onboard::ReasonerReply> r;
  if (e.inner == 0) {
    if (t < e.fail_at_s) return std::nullopt;
    r = onboard::ReasonerReply{};
    r->type = e.type;
    r->ok = false;
    r->error = e.error;
    r->latency = hal::from_seconds(e.error.find("timed out") != std::string::npos ? cfg_.timeout_s : cfg_.connect_s);
    if (fstats_.first_failure_s < 0) fstats_.first_failure_s = t;
  } else {
    r = inner_->poll(e.inner);
    if (!r) return std::nullopt;
    if (e.malformed && r->ok) {
      ++fstats_.malformed;
      r->reply = onboard::Json(kMalformedReply);
    } else if (r->ok) {
      fstats_.answered_s.push_back(t);
    }
  }
  r->ticket = ticket;
  entries_.erase(it);
  return r;
}

void VlmFaultReasoner::cancel(onboard::Ticket ticket) {
  auto it = entries_.find(ticket);
  if (it == entries_.end()) return;
  if (it->second.inner != 0) inner_->cancel(it->second.inner);
  entries_.erase(it);
}

}  // namespace dvlc::tools
