#pragma once
// The fallback wrapper (issue 4): every reply of the primary Reasoner is
// checked by validate_reply before the agent sees it.
//  - valid: passed on (a reply given as text is reduced to its JSON object);
//  - invalid: counted in stats().invalid_replies and resubmitted once with the
//    validation error in the user JSON as "previous_reply_error";
//  - still invalid, or the call failed (transport, timeout): answered by the
//    fallback ImmediateAnswerer (the built-in reasoner) on the original
//    request, counted in stats().fallbacks (failures in stats().failures).
// Whatever the primary does, the agent gets exactly one valid reply per ticket.
// Tokens and stats().retries are summed over every reply of the primary
// (resubmissions included), as the transcript under it records them; the
// resubmissions themselves are counted as invalid_replies, not as retries.
#include <map>
#include <memory>
#include <set>
#include <string>

#include "onboard/reasoning/reasoner.hpp"

namespace dvlc::onboard {

class ValidatingReasoner final : public Reasoner {
 public:
  // team_ids: robot ids a reply may name (empty: the request's swarm_situations).
  ValidatingReasoner(std::unique_ptr<Reasoner> primary, std::unique_ptr<ImmediateAnswerer> fallback,
                     std::set<int> team_ids = {});
  Ticket submit(ReasonerRequest request) override;
  std::optional<ReasonerReply> poll(Ticket ticket) override;
  void cancel(Ticket ticket) override;
  const ReasonerStats& stats() const override { return stats_; }
  std::string name() const override;

  const Reasoner& primary() const { return *primary_; }
  const std::string& last_error() const { return last_error_; }
  std::string status() const;

 private:
  struct Entry {
    ReasonerRequest request;
    Ticket inner = 0;
    int attempt = 0;
    hal::Duration latency{0};
  };
  std::unique_ptr<Reasoner> primary_;
  std::unique_ptr<ImmediateAnswerer> fallback_;
  std::set<int> team_ids_;
  std::map<Ticket, Entry> entries_;
  Ticket next_ = 1;
  ReasonerStats stats_;
  std::string last_error_;
};

}  // namespace dvlc::onboard
