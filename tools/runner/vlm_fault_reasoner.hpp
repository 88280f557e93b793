#pragma once
// Fault injection for the model (issue 9): a Reasoner wrapped around the
// robot's model backend, under the validating wrapper (so the robot sees what
// a deployed robot would). On the injected clock, deterministically for a seed:
//  - malformed: the model's reply is replaced by prose with no JSON in it;
//  - timeout: the call never answers and fails after `timeout_s`;
//  - outage [from, to): every call submitted then fails after `connect_s`
//    ("unreachable"), without reaching the model.
// The times of the model's real answers are kept, to tell whether the robot
// resumed using it after an outage.
#include <map>
#include <memory>
#include <vector>

#include "hal/clock.hpp"
#include "onboard/reasoning/reasoner.hpp"

namespace dvlc::tools {

struct VlmFaultConfig {
  double malformed = 0;      // probability per reply
  double timeout = 0;        // probability per call
  double timeout_s = 20.0;
  double outage_from_s = -1, outage_to_s = -1;
  double connect_s = 1.0;
  uint64_t seed = 1;
};

struct VlmFaultStats {
  uint64_t calls = 0, malformed = 0, timeouts = 0, unreachable = 0;
  std::vector<double> answered_s;  // sim times of the model's genuine answers
  double first_failure_s = -1;     // when the first failure reached the robot
};

class VlmFaultReasoner final : public onboard::Reasoner {
 public:
  VlmFaultReasoner(std::unique_ptr<onboard::Reasoner> inner, const hal::Clock& clock, VlmFaultConfig cfg);
  onboard::Ticket submit(onboard::ReasonerRequest request) override;
  std::optional<onboard::ReasonerReply> poll(onboard::Ticket ticket) override;
  void cancel(onboard::Ticket ticket) override;
  const onboard::ReasonerStats& stats() const override { return inner_->stats(); }
  std::string name() const override { return "faulty(" + inner_->name() + ")"; }
  const VlmFaultStats& fault_stats() const { return fstats_; }

 private:
  struct Entry {
    onboard::PromptType type = onboard::PromptType::Termination;
    onboard::Ticket inner = 0;  // 0: failing without the model
    bool malformed = false;
    double fail_at_s = 0;
    std::string error;
  };
  double draw(uint64_t call, uint64_t salt) const;
  std::unique_ptr<onboard::Reasoner> inner_;
  const hal::Clock& clock_;
  VlmFaultConfig cfg_;
  onboard::Ticket next_ = 1;
  std::map<onboard::Ticket, Entry> entries_;
  VlmFaultStats fstats_;
};

}  // namespace dvlc::tools
