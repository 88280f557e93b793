#include "onboard/reasoning/replay_reasoner.hpp"

#include <fstream>

#include "onboard/reasoning/chat_protocol.hpp"

namespace dvlc::onboard {

std::string describe_request(const ReasonerRequest& r, size_t json_prefix) {
  std::string u = user_text(r.user);
  if (u.size() > json_prefix) u = u.substr(0, json_prefix) + "...";
  std::string s = std::string(prompt_type_name(r.type)) + " from robot " + std::to_string(r.robot_id);
  if (r.camera >= 0) s += " (camera " + std::to_string(r.camera) + ")";
  if (r.manipulator_variant) s += " (manipulator template)";
  return s + ", " + std::to_string(r.images.size()) + " image(s), user JSON " + u;
}

std::shared_ptr<ReplayTranscript> ReplayTranscript::load(const std::string& path, std::string* error) {
  auto fail = [&](const std::string& m) -> std::shared_ptr<ReplayTranscript> {
    if (error) *error = m;
    return nullptr;
  };
  std::ifstream in(path);
  if (!in) return fail("cannot read the replay transcript " + path);
  auto t = std::make_shared<ReplayTranscript>();
  t->path_ = path;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const Json j = Json::parse(line, nullptr, false);
    if (j.is_discarded()) return fail(path + ":" + std::to_string(n) + ": not valid JSON");
    std::string err;
    auto e = transcript_entry_from_json(j, &err);
    if (!e) return fail(path + ":" + std::to_string(n) + ": " + err);
    auto k = std::make_pair(e->key, e->occurrence);
    if (t->entries_.count(k))
      return fail(path + ":" + std::to_string(n) + ": request key " + e->key.substr(0, 12) + " occurrence " +
                  std::to_string(e->occurrence) + " appears twice");
    t->entries_.emplace(std::move(k), std::move(*e));
  }
  return t;
}

const TranscriptEntry* ReplayTranscript::find(const std::string& key, uint64_t occurrence) const {
  auto it = entries_.find({key, occurrence});
  return it == entries_.end() ? nullptr : &it->second;
}

ReplayReasoner::ReplayReasoner(std::shared_ptr<const ReplayTranscript> transcript, const hal::Clock& clock)
    : transcript_(std::move(transcript)), clock_(clock) {}

ReplayReasoner::Pending ReplayReasoner::lookup(const ReasonerRequest& q) {
  Pending p;
  const std::string key = request_key(q);
  const uint64_t occ = occurrences_[key]++;
  const TranscriptEntry* e = transcript_ ? transcript_->find(key, occ) : nullptr;
  p.reply.type = q.type;
  if (!e) {
    p.miss = "replay: " + (transcript_ ? transcript_->path() : std::string("(no transcript)")) +
             " holds no reply for " + describe_request(q) + " (request key " + key.substr(0, 12) + ", occurrence " +
             std::to_string(occ) + "): the run diverged from the recorded one, or the transcript is from another "
             "scenario, seed, team or build";
    return p;
  }
  // A call cancelled in the recording, or still waiting for its reply when
  // the recorded run ended, was never answered there: it stays unanswered
  // here too (the agent cancels it, or the run ends, at the same moment).
  p.never = e->status == "cancelled" || e->status == "unanswered";
  p.reply.ok = e->status == "ok";
  p.reply.reply = e->reply;
  p.reply.error = e->error;
  p.reply.latency = e->latency;
  p.reply.prompt_tokens = e->prompt_tokens;
  p.reply.completion_tokens = e->completion_tokens;
  p.reply.retries = e->retries;
  p.ready = clock_.now() + e->latency;
  return p;
}

Ticket ReplayReasoner::submit(ReasonerRequest request) {
  const Ticket t = next_++;
  Pending p = lookup(request);
  p.reply.ticket = t;
  pending_.emplace(t, std::move(p));
  ++stats_.calls;
  return t;
}

std::optional<ReasonerReply> ReplayReasoner::poll(Ticket ticket) {
  auto it = pending_.find(ticket);
  if (it == pending_.end()) return std::nullopt;
  if (!it->second.miss.empty()) throw ReplayMissError(it->second.miss);
  if (it->second.never || clock_.now() < it->second.ready) return std::nullopt;
  ReasonerReply r = std::move(it->second.reply);
  pending_.erase(it);
  stats_.latency_total_s += hal::to_seconds(r.latency);
  stats_.prompt_tokens += static_cast<uint64_t>(std::max(0, r.prompt_tokens));
  stats_.completion_tokens += static_cast<uint64_t>(std::max(0, r.completion_tokens));
  stats_.retries += static_cast<uint64_t>(std::max(0, r.retries));
  if (!r.ok) ++stats_.failures;
  return r;
}

void ReplayReasoner::cancel(Ticket ticket) { pending_.erase(ticket); }

ReasonerReply ReplayReasoner::answer_now(const ReasonerRequest& request) {
  Pending p = lookup(request);
  if (!p.miss.empty()) throw ReplayMissError(p.miss);
  if (p.never) throw ReplayMissError("replay: the recorded call " + describe_request(request) + " was cancelled");
  return p.reply;
}

}  // namespace dvlc::onboard
