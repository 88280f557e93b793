#pragma once
// `dvlc vlm-serve`: a local OpenAI-compatible HTTP server (cpp-httplib) that
// answers chat completions with the built-in reasoner. It reads the same
// requests HttpReasoner sends: the prompt type from the system message (the
// exact text of its prompt library, else the "prompt_type:" marker line), the
// user JSON from the text part, the images from PNG or JPEG data URLs.
//
// Endpoints: POST /v1/chat/completions, GET /v1/models, GET /health.
//
// Faults, deterministic for a seed: each answer draws from a hash of (seed,
// the request body, how often that exact body was seen), so the same run of
// requests gets the same faults whatever the thread interleaving, and a
// retried request (same body) gets a fresh draw. Kinds: HTTP 500, malformed
// content (no JSON object), out-of-range content (ids outside the offered
// set, boxes outside the image, robots outside the team, mistyped fields),
// and a fixed delay before every answer. Test modes: answer 400 to
// json_schema requests (a server without structured output), answer boxes in
// another convention (norm1000 / pixels_resized), require a bearer key.
#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "onboard/reasoning/bbox_format.hpp"
#include "onboard/reasoning/prompt_library.hpp"

namespace httplib {
class Server;
}

namespace dvlc::onboard {

struct VlmFaults {
  double malformed = 0, out_of_range = 0, http500 = 0;  // probabilities per answer
  std::chrono::milliseconds delay{0};
  uint64_t seed = 1;
};

struct VlmServerConfig {
  std::string host = "127.0.0.1";
  int port = 0;                   // 0: an ephemeral port (see port())
  std::string prompts_dir;        // "" = the usual search (prompt_library.hpp)
  std::string model = "dvlc-builtin";
  VlmFaults faults;
  bool reject_json_schema = false;
  BboxFormat bbox_format = BboxFormat::Pixels;
  ResizePolicy resize;
  std::string api_key;            // non-empty: require "Authorization: Bearer <key>"
  uint64_t builtin_seed = 1;
};

struct VlmServerStats {
  uint64_t requests = 0, answered = 0, bad_requests = 0, unauthorized = 0, schema_refusals = 0;
  uint64_t faults_http500 = 0, faults_malformed = 0, faults_out_of_range = 0;
  uint64_t images = 0, jpeg_images = 0, undecodable_images = 0;  // images of the readable requests
  std::map<std::string, uint64_t> by_prompt_type;
};

struct VlmHttpAnswer {
  int status = 200;
  std::string body;  // JSON
};

class VlmServer {
 public:
  // Loads the prompts (a missing folder only disables hash matching) and
  // binds; nullptr with `error` set when the port cannot be bound.
  static std::unique_ptr<VlmServer> start(VlmServerConfig config, std::string* error);
  ~VlmServer();
  VlmServer(const VlmServer&) = delete;
  VlmServer& operator=(const VlmServer&) = delete;

  int port() const { return port_; }
  std::string base_url() const;  // http://host:port/v1
  void stop();
  VlmServerStats stats() const;
  const std::string& prompts_note() const { return prompts_note_; }

  // The answer to one chat-completions body (what the HTTP handler sends;
  // callable without a socket in tests). authorization: the header's value.
  VlmHttpAnswer handle_chat(const std::string& body, const std::string& authorization = "");
  std::string models_json() const;

 private:
  explicit VlmServer(VlmServerConfig config);
  double draw(const std::string& body, uint64_t salt, uint64_t attempt) const;

  VlmServerConfig config_;
  std::optional<PromptLibrary> prompts_;
  std::string prompts_note_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  int port_ = 0;
  mutable std::mutex mu_;
  VlmServerStats stats_;
  std::map<uint64_t, uint64_t> seen_;  // body hash -> times seen
  uint64_t next_id_ = 1;
};

// The out-of-range variant of a valid reply (the fault injector's; exposed for tests).
Json corrupt_reply(const ReasonerRequest& request, Json valid_reply);

}  // namespace dvlc::onboard
