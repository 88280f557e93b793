#pragma once
// The transcript of reasoner calls: one JSON line per call, written by
// RecordingReasoner and read by ReplayReasoner.
//
// A line: {"seq", "robot", "prompt_type" (wire name), "manipulator_variant",
// "camera", "prompt_hash" (SHA-256 of the system prompt, null when no
// prompt library was loaded), "request_key", "occurrence" (how many earlier
// calls had the same key), "t_submit_s" (injected clock), "user" (the user
// JSON), "image_sha256" (one per image), "status" ("ok" | "error" |
// "cancelled" | "unanswered": still waiting when the run ended), "reply" (the JSON object, or the raw text a model gave),
// "error", "latency_s", "latency_ns", "prompt_tokens", "completion_tokens",
// "retries"}.
//
// request key = SHA-256 of (robot, prompt type name, follower variant,
// camera, the canonical user JSON (sorted keys, compact), and the SHA-256 of
// each image's raw pixels with its size). Canonical: the same request gives
// the same key on every machine.
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "onboard/reasoning/reasoner.hpp"

namespace dvlc::onboard {

std::string image_sha256(const hal::Image& img);
std::string request_key(const ReasonerRequest& r);

struct TranscriptEntry {
  uint64_t seq = 0;
  int robot = 0;
  PromptType type = PromptType::Termination;
  bool manipulator_variant = false;
  int camera = -1;
  std::string prompt_hash;  // "" = none
  std::string key;
  uint64_t occurrence = 0;
  double t_submit_s = 0;
  Json user;
  std::vector<std::string> image_hashes;
  std::string status = "ok";  // ok | error | cancelled | unanswered
  Json reply;
  std::string error;
  hal::Duration latency{0};
  int prompt_tokens = 0, completion_tokens = 0, retries = 0;
};

Json to_json(const TranscriptEntry& e);
// Reads a line; nullopt with `error` set when a field is missing or mistyped.
std::optional<TranscriptEntry> transcript_entry_from_json(const Json& j, std::string* error);

// One JSONL file shared by every robot's recorder (opened once per path in
// a process, truncated when first opened, flushed after every line).
class TranscriptWriter {
 public:
  static std::shared_ptr<TranscriptWriter> open(const std::string& path, std::string* error);
  ~TranscriptWriter();
  void write(TranscriptEntry e);  // assigns seq
  const std::string& path() const { return path_; }
  uint64_t lines() const;

 private:
  TranscriptWriter(std::string path, std::FILE* f) : path_(std::move(path)), file_(f) {}
  std::string path_;
  std::FILE* file_;
  mutable std::mutex mu_;
  uint64_t seq_ = 0;
};

}  // namespace dvlc::onboard
