#pragma once
// Answers from a recorded transcript (transcript.hpp): a request is looked up
// by its request key and by how many earlier requests had the same key, and
// its recorded reply is handed out on the injected clock at submit time +
// the recorded latency, so a replayed mission takes the same sim time.
//
// A request the transcript does not hold is an error, never a silent
// fallback: poll() throws ReplayMissError naming the prompt type, the robot
// and the start of the user JSON (submit() does not throw, so that a call
// the agent cancels at once does not stop the run).
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "hal/clock.hpp"
#include "onboard/reasoning/reasoner.hpp"
#include "onboard/reasoning/transcript.hpp"

namespace dvlc::onboard {

class ReplayMissError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The loaded transcript, shared by every robot's ReplayReasoner.
class ReplayTranscript {
 public:
  static std::shared_ptr<ReplayTranscript> load(const std::string& path, std::string* error);
  const TranscriptEntry* find(const std::string& key, uint64_t occurrence) const;
  const std::string& path() const { return path_; }
  size_t size() const { return entries_.size(); }

 private:
  std::string path_;
  std::map<std::pair<std::string, uint64_t>, TranscriptEntry> entries_;
};

class ReplayReasoner final : public Reasoner {
 public:
  ReplayReasoner(std::shared_ptr<const ReplayTranscript> transcript, const hal::Clock& clock);
  Ticket submit(ReasonerRequest request) override;
  std::optional<ReasonerReply> poll(Ticket ticket) override;  // throws ReplayMissError
  void cancel(Ticket ticket) override;
  const ReasonerStats& stats() const override { return stats_; }
  std::string name() const override { return "replay"; }

  // The answer at once, ignoring latency (for tests and tools); throws ReplayMissError.
  ReasonerReply answer_now(const ReasonerRequest& request);

 private:
  struct Pending {
    hal::Time ready{0};
    ReasonerReply reply;
    std::string miss;    // non-empty: the request was not in the transcript
    bool never = false;  // cancelled in the recording: never answered
  };
  Pending lookup(const ReasonerRequest& request);
  std::shared_ptr<const ReplayTranscript> transcript_;
  const hal::Clock& clock_;
  std::map<std::string, uint64_t> occurrences_;
  std::map<Ticket, Pending> pending_;
  Ticket next_ = 1;
  ReasonerStats stats_;
};

// "PROMPT_TYPE_X from robot R (camera C): {user JSON prefix...}" for messages.
std::string describe_request(const ReasonerRequest& r, size_t json_prefix = 160);

}  // namespace dvlc::onboard
