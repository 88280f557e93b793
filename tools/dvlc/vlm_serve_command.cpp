// dvlc vlm-serve: a local OpenAI-compatible server answering with the
// built-in reasoner (onboard/reasoning/vlm_server.hpp), with fault injection.
#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "onboard/reasoning/chat_protocol.hpp"
#include "onboard/reasoning/vlm_server.hpp"
#include "tools/dvlc/commands.hpp"

namespace dvlc::tools {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }

struct ServeArgs {
  onboard::VlmServerConfig cfg;
  int port = 8000;
  int delay_ms = 0;
  std::string bbox_format = "pixels", api_key_file;
  bool quiet = false;
};

int serve(const ServeArgs& a) {
  onboard::VlmServerConfig cfg = a.cfg;
  cfg.port = a.port;
  cfg.faults.delay = std::chrono::milliseconds(a.delay_ms);
  cfg.bbox_format = *onboard::bbox_format_from_name(a.bbox_format);
  if (!a.api_key_file.empty()) {
    std::string err;
    auto key = onboard::read_api_key(a.api_key_file, &err);
    if (!key) {
      std::cerr << "dvlc vlm-serve: " << err << "\n";
      return 2;
    }
    cfg.api_key = *key;
  }
  std::string err;
  auto server = onboard::VlmServer::start(cfg, &err);
  if (!server) {
    std::cerr << "dvlc vlm-serve: " << err << "\n";
    return 2;
  }
  fmt::print("dvlc vlm-serve: listening on {} (model '{}', {}; faults: malformed {}, out-of-range {}, http500 {}, "
             "delay {} ms, seed {}{}{})\n",
             server->base_url(), cfg.model, server->prompts_note(), cfg.faults.malformed, cfg.faults.out_of_range,
             cfg.faults.http500, a.delay_ms, cfg.faults.seed, cfg.reject_json_schema ? "; refusing json_schema" : "",
             cfg.api_key.empty() ? "" : "; API key required");
  std::fflush(stdout);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  uint64_t last = 0;
  while (!g_stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const auto st = server->stats();
    if (!a.quiet && st.requests / 100 != last / 100) {
      fmt::print("dvlc vlm-serve: {} requests, {} answered\n", st.requests, st.answered);
      std::fflush(stdout);
    }
    last = st.requests;
  }
  server->stop();
  const auto st = server->stats();
  fmt::print("dvlc vlm-serve: stopped after {} requests: {} answered, {} bad, {} unauthorized, {} json_schema refused; "
             "{} images read ({} JPEG), {} undecodable; injected {} HTTP 500, {} malformed, {} out of range\n",
             st.requests, st.answered, st.bad_requests, st.unauthorized, st.schema_refusals, st.images,
             st.jpeg_images, st.undecodable_images, st.faults_http500, st.faults_malformed, st.faults_out_of_range);
  for (const auto& [type, n] : st.by_prompt_type) fmt::print("  {:<45} {}\n", type, n);
  return 0;
}

}  // namespace

void add_vlm_serve_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<ServeArgs>();
  auto* c = app.add_subcommand("vlm-serve", "a local OpenAI-compatible VLM server answering with the built-in reasoner");
  c->add_option("--port", a->port, "TCP port (0: an ephemeral one, printed on start)")->capture_default_str();
  c->add_option("--host", a->cfg.host, "address to bind")->capture_default_str();
  c->add_option("--prompts", a->cfg.prompts_dir, "prompts folder (default: $DVLC_PROMPTS, ./prompts, installed)");
  c->add_option("--model", a->cfg.model, "model name it answers as")->capture_default_str();
  c->add_option("--fault-malformed", a->cfg.faults.malformed, "probability of a reply with no valid JSON")
      ->check(CLI::Range(0.0, 1.0));
  c->add_option("--fault-out-of-range", a->cfg.faults.out_of_range,
                "probability of a reply with ids, boxes or robots outside the offered set")
      ->check(CLI::Range(0.0, 1.0));
  c->add_option("--fault-http500", a->cfg.faults.http500, "probability of an HTTP 500 answer")
      ->check(CLI::Range(0.0, 1.0));
  c->add_option("--fault-delay-ms", a->delay_ms, "delay before every answer (ms)")->check(CLI::NonNegativeNumber);
  c->add_option("--seed", a->cfg.faults.seed, "seed of the fault draws")->capture_default_str();
  c->add_flag("--reject-json-schema", a->cfg.reject_json_schema,
              "answer 400 to response_format json_schema (a server without structured output)");
  c->add_option("--bbox-format", a->bbox_format, "box convention of the answers: pixels | pixels_resized | norm1000")
      ->check(CLI::IsMember({"pixels", "pixels_resized", "norm1000"}));
  c->add_option("--api-key-file", a->api_key_file, "require this bearer key (file mode 0600)");
  c->add_flag("--quiet", a->quiet, "no progress lines");
  c->callback([a, &exit_code] { exit_code = serve(*a); });
}

}  // namespace dvlc::tools
