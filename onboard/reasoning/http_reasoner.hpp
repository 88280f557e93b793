#pragma once
// A real vision-language model over HTTP: an OpenAI-compatible
// chat-completions client on libcurl (vLLM, llama.cpp's server, Ollama,
// hosted services). POST {base_url}/chat/completions, body per
// chat_protocol.hpp. This is an I/O edge: worker threads (max_concurrency of
// them, the per-robot limit) do the blocking calls; the agent submits and
// polls from its own single thread.
//
// Retries: connection errors, timeouts, HTTP 429 and 5xx are retried up to
// max_retries times with exponential backoff (backoff_initial x 2^k, capped
// at backoff_max). HTTP 400 to a json_schema request is answered by resending
// with {type: json_object}; when that works the server is remembered (per
// base_url, process-wide) as one that refuses json_schema.
//
// Replies: choices[0].message.content -> extract_json_object; boxes converted
// from the model's convention (bbox_format.hpp) to pixels of our image. A
// content that holds no JSON object is passed on as a JSON string, for the
// ValidatingReasoner to count and retry.
//
// Time: latency is measured with a steady clock at this edge (submit to
// completion). With virtual_clock (the in-process runner, where the sim
// clock runs faster than wall time) a reply is handed out on the injected
// clock at submit time + measured latency; poll() waits for the HTTP call
// when the sim time has caught up with the wall time spent, so the outcome
// depends only on the measured latencies, which a transcript records.
// Without it (a robot) a reply is handed out as soon as it arrives.
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "hal/clock.hpp"
#include "onboard/reasoning/bbox_format.hpp"
#include "onboard/reasoning/chat_protocol.hpp"
#include "onboard/reasoning/prompt_library.hpp"
#include "onboard/reasoning/reasoner.hpp"

namespace dvlc::onboard {

struct HttpReasonerConfig {
  std::string base_url;      // e.g. http://127.0.0.1:8000/v1 (a trailing / is ignored)
  std::string model;
  std::string api_key_file;  // "" = no Authorization header
  std::chrono::milliseconds connect_timeout{5000};
  std::chrono::milliseconds total_timeout{120000};
  int max_retries = 3;
  std::chrono::milliseconds backoff_initial{250};
  std::chrono::milliseconds backoff_max{8000};
  int max_concurrency = 2;   // per robot: worker threads of this reasoner
  BboxFormat bbox_format = BboxFormat::Pixels;
  ResizePolicy resize;
  bool structured_output = true;  // send response_format json_schema
  double temperature = 0.0;
  int max_tokens = 1024;
  ImageFormat image_format = ImageFormat::Png;  // of the images' data URLs
  int jpeg_quality = 90;
  bool virtual_clock = false;
  // With virtual_clock: > 0 hands every reply out after this many sim seconds
  // (a deterministic run whatever the machine's load); 0 uses the measured
  // latency.
  double modelled_latency_s = 0;
};

struct HttpStats {
  uint64_t requests = 0;       // HTTP requests sent (attempts)
  uint64_t retries = 0;
  uint64_t http_errors = 0;    // non-200 answers
  uint64_t transport_errors = 0;
  uint64_t json_object_fallbacks = 0;
  uint64_t text_only = 0;      // requests sent without their images
};

class HttpReasoner final : public Reasoner {
 public:
  // Checks the configuration (URL, model, the key file's mode) and starts the
  // workers; nullptr with `error` set when it cannot start.
  static std::unique_ptr<HttpReasoner> create(HttpReasonerConfig config, PromptLibrary prompts,
                                              const hal::Clock& clock, std::string* error);
  ~HttpReasoner() override;
  HttpReasoner(const HttpReasoner&) = delete;
  HttpReasoner& operator=(const HttpReasoner&) = delete;

  Ticket submit(ReasonerRequest request) override;
  std::optional<ReasonerReply> poll(Ticket ticket) override;
  void cancel(Ticket ticket) override;
  const ReasonerStats& stats() const override { return stats_; }
  std::string name() const override { return "http(" + config_.model + ")"; }

  HttpStats http_stats() const;
  const HttpReasonerConfig& config() const { return config_; }
  const PromptLibrary& prompts() const { return prompts_; }
  std::string status() const;

  // Whether a server (base_url) is known to refuse json_schema; tests reset it.
  static bool server_refuses_json_schema(const std::string& base_url);
  static void forget_servers();

 private:
  struct Impl;
  HttpReasoner(HttpReasonerConfig config, PromptLibrary prompts, const hal::Clock& clock, std::string api_key);

  HttpReasonerConfig config_;
  PromptLibrary prompts_;
  const hal::Clock& clock_;
  std::unique_ptr<Impl> impl_;
  ReasonerStats stats_;
};

}  // namespace dvlc::onboard
