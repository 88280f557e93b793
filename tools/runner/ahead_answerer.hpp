#pragma once
// An ImmediateAnswerer that answers the requests announced to it (expect,
// at submit) on a worker thread of its own while the mission goes on, and
// hands the answer out when asked for it (answer_expected, once the modelled
// latency has passed), waiting if the worker is still on it and answering at
// once if it has not started. The inner answerer must answer from the
// request alone and may be called from two threads at once (the built-in
// reasoner: pure functions, per-thread caches compared in full), so the
// answers, and the mission, are the same whichever thread computed them and
// when.
//
//   auto a = std::make_unique<AheadAnswerer>(std::make_unique<BuiltinReasoner>(seed));
//   LatencyReasoner r(std::move(a), clock, model);
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "onboard/reasoning/reasoner.hpp"

namespace dvlc::tools {

struct AheadAnswererStats {
  uint64_t ahead = 0;    // answered by the worker before they were asked for
  uint64_t waited = 0;   // asked for while the worker was on them
  uint64_t inline_ = 0;  // asked for before the worker started: answered by the caller
  uint64_t wasted = 0;   // answered by the worker, then forgotten
};

class AheadAnswerer final : public onboard::ImmediateAnswerer {
 public:
  explicit AheadAnswerer(std::unique_ptr<onboard::ImmediateAnswerer> inner);
  ~AheadAnswerer() override;
  AheadAnswerer(const AheadAnswerer&) = delete;
  AheadAnswerer& operator=(const AheadAnswerer&) = delete;

  onboard::ReasonerReply answer(const onboard::ReasonerRequest& request) override { return inner_->answer(request); }
  std::string name() const override { return inner_->name(); }
  void expect(uint64_t ticket, std::shared_ptr<const onboard::ReasonerRequest> request) override;
  onboard::ReasonerReply answer_expected(uint64_t ticket, const onboard::ReasonerRequest& request) override;
  void forget(uint64_t ticket) override;
  AheadAnswererStats stats() const;

 private:
  enum class State { Queued, Running, Done };
  struct Job {
    State state = State::Queued;
    bool forgotten = false;
    std::shared_ptr<const onboard::ReasonerRequest> request;  // shared with the LatencyReasoner, never changed
    std::optional<onboard::ReasonerReply> reply;
  };
  void work();

  std::unique_ptr<onboard::ImmediateAnswerer> inner_;
  mutable std::mutex mu_;
  std::condition_variable wake_, done_;
  std::map<uint64_t, Job> jobs_;
  std::deque<uint64_t> queue_;
  bool stop_ = false;
  AheadAnswererStats stats_;
  std::thread worker_;  // last: started once everything above exists
};

}  // namespace dvlc::tools
