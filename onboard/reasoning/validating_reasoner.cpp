#include "onboard/reasoning/validating_reasoner.hpp"

#include "onboard/reasoning/reply_validator.hpp"

namespace dvlc::onboard {

ValidatingReasoner::ValidatingReasoner(std::unique_ptr<Reasoner> primary, std::unique_ptr<ImmediateAnswerer> fallback,
                                       std::set<int> team_ids)
    : primary_(std::move(primary)), fallback_(std::move(fallback)), team_ids_(std::move(team_ids)) {}

std::string ValidatingReasoner::name() const { return "validating(" + (primary_ ? primary_->name() : "none") + ")"; }

Ticket ValidatingReasoner::submit(ReasonerRequest request) {
  const Ticket t = next_++;
  Entry e;
  e.inner = primary_->submit(request);
  e.request = std::move(request);
  entries_.emplace(t, std::move(e));
  ++stats_.calls;
  return t;
}

std::optional<ReasonerReply> ValidatingReasoner::poll(Ticket ticket) {
  auto it = entries_.find(ticket);
  if (it == entries_.end()) return std::nullopt;
  Entry& e = it->second;
  auto r = primary_->poll(e.inner);
  if (!r) return std::nullopt;
  e.latency += r->latency;
  stats_.prompt_tokens += static_cast<uint64_t>(std::max(0, r->prompt_tokens));
  stats_.completion_tokens += static_cast<uint64_t>(std::max(0, r->completion_tokens));
  stats_.retries += static_cast<uint64_t>(std::max(0, r->retries));  // before the validator adds its own

  std::string err;
  Json obj;
  bool failed = !r->ok;
  if (failed) {
    err = "call failed: " + r->error;
    ++stats_.failures;
  } else {
    obj = r->reply;
    if (obj.is_string()) {
      auto p = extract_json_object(obj.get<std::string>());
      if (p.ok()) obj = std::move(*p.value);
      else err = p.error;
    }
    if (err.empty()) err = validate_reply(e.request, obj, team_ids_);
    if (!err.empty()) ++stats_.invalid_replies;
  }

  if (err.empty()) {
    r->reply = std::move(obj);
    r->ticket = ticket;
    r->latency = e.latency;
    r->retries += e.attempt;
    stats_.latency_total_s += hal::to_seconds(e.latency);
    entries_.erase(it);
    return r;
  }
  last_error_ = std::string(prompt_type_name(e.request.type)) + ": " + err;
  if (!failed && e.attempt == 0) {
    e.attempt = 1;
    ReasonerRequest retry = e.request;
    retry.user["previous_reply_error"] = err;
    e.inner = primary_->submit(std::move(retry));
    return std::nullopt;
  }
  ++stats_.fallbacks;
  ReasonerReply fb = fallback_ ? fallback_->answer(e.request) : ReasonerReply{};
  fb.ticket = ticket;
  fb.type = e.request.type;
  fb.latency = e.latency;
  fb.retries = e.attempt;
  if (!fallback_) {
    fb.ok = false;
    fb.error = err;
  }
  stats_.latency_total_s += hal::to_seconds(e.latency);
  entries_.erase(it);
  return fb;
}

void ValidatingReasoner::cancel(Ticket ticket) {
  auto it = entries_.find(ticket);
  if (it == entries_.end()) return;
  primary_->cancel(it->second.inner);
  entries_.erase(it);
}

std::string ValidatingReasoner::status() const {
  return name() + ": calls " + std::to_string(stats_.calls) + ", invalid " + std::to_string(stats_.invalid_replies) +
         ", failures " + std::to_string(stats_.failures) + ", fallbacks " + std::to_string(stats_.fallbacks) +
         (last_error_.empty() ? "" : ", last error: " + last_error_);
}

}  // namespace dvlc::onboard
