#pragma once
// A Reasoner wrapper that writes one transcript line (transcript.hpp) per
// call of the reasoner it wraps: when the reply is handed out, when the
// call is cancelled, or, for a call still waiting for its reply when the
// recorder is destroyed (the mission ended first), as "unanswered" (so that a
// replay consumes the same calls and leaves the same ones unanswered). Placed under the ValidatingReasoner, it records what the model
// actually said, malformed replies included; replaying such a transcript
// through the same validator reproduces the retries and fallbacks too.
#include <map>
#include <memory>
#include <string>

#include "hal/clock.hpp"
#include "onboard/reasoning/prompt_library.hpp"
#include "onboard/reasoning/reasoner.hpp"
#include "onboard/reasoning/transcript.hpp"

namespace dvlc::onboard {

class RecordingReasoner final : public Reasoner {
 public:
  // prompts may be null (no prompt hash recorded).
  RecordingReasoner(std::unique_ptr<Reasoner> inner, std::shared_ptr<TranscriptWriter> writer,
                    std::shared_ptr<const PromptLibrary> prompts, const hal::Clock& clock);
  ~RecordingReasoner() override;  // writes the calls still open as "unanswered"
  RecordingReasoner(const RecordingReasoner&) = delete;
  RecordingReasoner& operator=(const RecordingReasoner&) = delete;
  Ticket submit(ReasonerRequest request) override;
  std::optional<ReasonerReply> poll(Ticket ticket) override;
  void cancel(Ticket ticket) override;
  const ReasonerStats& stats() const override { return inner_->stats(); }
  std::string name() const override { return inner_->name(); }

  const Reasoner& inner() const { return *inner_; }
  uint64_t recorded() const { return recorded_; }

 private:
  std::unique_ptr<Reasoner> inner_;
  std::shared_ptr<TranscriptWriter> writer_;
  std::shared_ptr<const PromptLibrary> prompts_;
  const hal::Clock& clock_;
  std::map<Ticket, TranscriptEntry> open_;
  std::map<std::string, uint64_t> occurrences_;
  uint64_t recorded_ = 0;
};

}  // namespace dvlc::onboard
