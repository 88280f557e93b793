#pragma once
// The Reasoner: where a robot's high-level decisions come from. A request is
// submitted and answered later (a VLM call takes seconds; the robot keeps
// moving meanwhile); the agent polls for the reply on its own clock.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "hal/clock.hpp"
#include "onboard/reasoning/contracts.hpp"

namespace dvlc::onboard {

using Ticket = uint64_t;

struct ReasonerReply {
  Ticket ticket = 0;
  PromptType type = PromptType::Termination;
  bool ok = false;         // false: transport failure or timeout, `error` says why
  Json reply;              // the model's JSON object (not yet validated)
  std::string error;
  hal::Duration latency{0};
  int prompt_tokens = 0, completion_tokens = 0;
  int retries = 0;
};

struct ReasonerStats {
  uint64_t calls = 0, failures = 0, fallbacks = 0, invalid_replies = 0;
  double latency_total_s = 0;
  uint64_t prompt_tokens = 0, completion_tokens = 0;
  uint64_t retries = 0;  // transport retries of the answered calls (the transcript's "retries", summed)
};

class Reasoner {
 public:
  virtual ~Reasoner() = default;
  virtual Ticket submit(ReasonerRequest request) = 0;
  // The reply for a ticket once it is ready (exactly once), or nothing yet.
  virtual std::optional<ReasonerReply> poll(Ticket ticket) = 0;
  // Drops a pending request whose answer is no longer wanted.
  virtual void cancel(Ticket ticket) = 0;
  virtual const ReasonerStats& stats() const = 0;
  virtual std::string name() const = 0;
};

// Something that answers a request at once (the built-in reasoner, a replay
// file, a fake in tests). Wrapped by LatencyReasoner to become a Reasoner.
class ImmediateAnswerer {
 public:
  virtual ~ImmediateAnswerer() = default;
  virtual ReasonerReply answer(const ReasonerRequest& request) = 0;
  virtual std::string name() const = 0;
  // LatencyReasoner announces each request when it is submitted (expect,
  // with its ticket), asks for its answer once due (answer_expected) or
  // drops it (forget). An answerer that answers from the request alone may
  // start on it ahead; the default answers when asked.
  virtual void expect(uint64_t /*ticket*/, std::shared_ptr<const ReasonerRequest> /*request*/) {}
  virtual ReasonerReply answer_expected(uint64_t /*ticket*/, const ReasonerRequest& request) { return answer(request); }
  virtual void forget(uint64_t /*ticket*/) {}
};

}  // namespace dvlc::onboard
