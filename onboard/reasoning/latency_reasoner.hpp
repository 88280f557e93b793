#pragma once
// A Reasoner from an ImmediateAnswerer plus a latency model on an injected
// clock: poll() hands the answer out only once clock.now() >= submit time +
// latency. The answer is computed then, at the first poll that finds it due
// (never for a cancelled request), so the caller's submit costs no reasoning
// compute; the answerer must answer from the request alone (the built-in
// reasoner does), as the order of answer() calls follows the polls. Each
// request is announced to the answerer at submit (ImmediateAnswerer::expect),
// which may start on it ahead (tools' AheadAnswerer, on its own thread). Latency per call = mean (per prompt
// type, else the default) x (1 + jitter x u), u uniform in [-1, 1) from a
// counter-based hash of (seed, call number): deterministic for a seed and
// the order of calls.
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "hal/clock.hpp"
#include "onboard/reasoning/reasoner.hpp"

namespace dvlc::onboard {

struct LatencyModel {
  double mean_s = 2.0;
  std::map<PromptType, double> mean_by_type_s;  // overrides mean_s
  double jitter = 0.3;                          // +-30 %
  uint64_t seed = 1;
  double mean_for(PromptType t) const;
};

class LatencyReasoner final : public Reasoner {
 public:
  LatencyReasoner(std::unique_ptr<ImmediateAnswerer> answerer, const hal::Clock& clock, LatencyModel model = {});
  Ticket submit(ReasonerRequest request) override;
  std::optional<ReasonerReply> poll(Ticket ticket) override;
  void cancel(Ticket ticket) override;
  const ReasonerStats& stats() const override { return stats_; }
  std::string name() const override;

  size_t pending() const { return pending_.size(); }
  // The latency the next call of type t will get (for tests and planning).
  hal::Duration peek_latency(PromptType t) const;

 private:
  hal::Duration latency_for(PromptType t, uint64_t call) const;
  struct Pending {
    hal::Time ready{0};
    hal::Duration latency{0};
    std::shared_ptr<const ReasonerRequest> request;  // answered at the first poll once ready (or ahead)
  };
  std::unique_ptr<ImmediateAnswerer> answerer_;
  const hal::Clock& clock_;
  LatencyModel model_;
  Ticket next_ = 1;
  uint64_t call_ = 0;
  std::map<Ticket, Pending> pending_;
  ReasonerStats stats_;
};

}  // namespace dvlc::onboard
