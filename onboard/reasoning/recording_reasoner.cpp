#include "onboard/reasoning/recording_reasoner.hpp"

namespace dvlc::onboard {

RecordingReasoner::RecordingReasoner(std::unique_ptr<Reasoner> inner, std::shared_ptr<TranscriptWriter> writer,
                                     std::shared_ptr<const PromptLibrary> prompts, const hal::Clock& clock)
    : inner_(std::move(inner)), writer_(std::move(writer)), prompts_(std::move(prompts)), clock_(clock) {}

RecordingReasoner::~RecordingReasoner() {
  // In ticket order, which is submit order.
  for (auto& [t, e] : open_) {
    e.status = "unanswered";
    e.latency = clock_.now() - hal::from_seconds(e.t_submit_s);
    if (writer_) writer_->write(std::move(e));
    ++recorded_;
  }
  open_.clear();
}

Ticket RecordingReasoner::submit(ReasonerRequest request) {
  TranscriptEntry e;
  e.robot = request.robot_id;
  e.type = request.type;
  e.manipulator_variant = request.manipulator_variant;
  e.camera = request.camera;
  if (prompts_) e.prompt_hash = prompts_->get(request.type, request.manipulator_variant).sha256;
  e.key = request_key(request);
  e.occurrence = occurrences_[e.key]++;
  e.t_submit_s = hal::to_seconds(clock_.now());
  e.user = request.user;
  for (const auto& img : request.images) e.image_hashes.push_back(image_sha256(img));
  const Ticket t = inner_->submit(std::move(request));
  open_[t] = std::move(e);
  return t;
}

std::optional<ReasonerReply> RecordingReasoner::poll(Ticket ticket) {
  auto r = inner_->poll(ticket);
  if (!r) return r;
  auto it = open_.find(ticket);
  if (it != open_.end()) {
    TranscriptEntry& e = it->second;
    e.status = r->ok ? "ok" : "error";
    e.reply = r->reply;
    e.error = r->error;
    e.latency = r->latency;
    e.prompt_tokens = r->prompt_tokens;
    e.completion_tokens = r->completion_tokens;
    e.retries = r->retries;
    if (writer_) writer_->write(std::move(e));
    ++recorded_;
    open_.erase(it);
  }
  return r;
}

void RecordingReasoner::cancel(Ticket ticket) {
  inner_->cancel(ticket);
  auto it = open_.find(ticket);
  if (it == open_.end()) return;
  it->second.status = "cancelled";
  it->second.latency = clock_.now() - hal::from_seconds(it->second.t_submit_s);
  if (writer_) writer_->write(std::move(it->second));
  ++recorded_;
  open_.erase(it);
}

}  // namespace dvlc::onboard
