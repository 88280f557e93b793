#include "tools/runner/reasoner_factory.hpp"

#include <functional>
#include <map>
#include <mutex>
#include <stdexcept>

#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/http_reasoner.hpp"
#include "onboard/reasoning/latency_reasoner.hpp"
#include "onboard/reasoning/prompt_library.hpp"
#include "onboard/reasoning/recording_reasoner.hpp"
#include "onboard/reasoning/replay_reasoner.hpp"
#include "onboard/reasoning/validating_reasoner.hpp"
#include "tools/runner/ahead_answerer.hpp"

namespace dvlc::tools {

// The stacks, per robot (the agent sees the outermost):
//   builtin: [Recording] -> Latency(Ahead(Builtin))             modelled latency, answered ahead
//   http:    Validating(Builtin fallback) -> [Recording] -> Http
//   replay:  Validating(Builtin fallback) -> [Recording] -> Replay
// Recording sits under the validator, so a transcript holds what the model
// said (malformed replies included) and a replay reproduces the validator's
// retries and fallbacks as well as the replies.
//
// Sim time with --reasoner http: the in-process sim clock is virtual, so a
// reply becomes available on it at submit time + the measured wall latency of
// the HTTP call (HttpReasonerConfig::virtual_clock); the transcript records
// that latency and a replay hands the reply out at the same sim time. dvlcd
// on hardware (RunOptions::vlm_virtual_clock false) hands replies out as they
// arrive.
namespace {

uint64_t builtin_seed(const RunOptions& opt, int robot) { return opt.seed * 31 + static_cast<uint64_t>(robot); }

// One prompt library and one transcript per process and path: shared by the robots.
template <class T>
std::shared_ptr<T> cached(std::map<std::string, std::weak_ptr<T>>& cache, const std::string& key,
                          const std::function<std::shared_ptr<T>()>& make) {
  static std::mutex mu;
  std::lock_guard lk(mu);
  if (auto it = cache.find(key); it != cache.end())
    if (auto p = it->second.lock()) return p;
  auto p = make();
  cache[key] = p;
  return p;
}

std::shared_ptr<const onboard::PromptLibrary> prompts(const std::string& dir, bool required) {
  static std::map<std::string, std::weak_ptr<const onboard::PromptLibrary>> cache;
  return cached<const onboard::PromptLibrary>(cache, dir, [&]() -> std::shared_ptr<const onboard::PromptLibrary> {
    std::string err;
    auto lib = onboard::PromptLibrary::load(dir, &err);
    if (!lib) {
      if (required) throw std::runtime_error(err);
      return nullptr;
    }
    return std::make_shared<const onboard::PromptLibrary>(std::move(*lib));
  });
}

std::shared_ptr<const onboard::ReplayTranscript> transcript(const std::string& path) {
  static std::map<std::string, std::weak_ptr<const onboard::ReplayTranscript>> cache;
  return cached<const onboard::ReplayTranscript>(cache, path, [&] {
    std::string err;
    auto t = onboard::ReplayTranscript::load(path, &err);
    if (!t) throw std::runtime_error(err);
    return std::shared_ptr<const onboard::ReplayTranscript>(std::move(t));
  });
}

std::unique_ptr<onboard::Reasoner> recorded(const RunOptions& opt, std::unique_ptr<onboard::Reasoner> r,
                                            const hal::Clock& clock) {
  if (opt.record_file.empty()) return r;
  std::string err;
  auto writer = onboard::TranscriptWriter::open(opt.record_file, &err);
  if (!writer) throw std::runtime_error(err);
  return std::make_unique<onboard::RecordingReasoner>(std::move(r), std::move(writer), prompts(opt.prompts_dir, false),
                                                      clock);
}

std::unique_ptr<onboard::Reasoner> validated(const RunOptions& opt, int robot, std::unique_ptr<onboard::Reasoner> r) {
  return std::make_unique<onboard::ValidatingReasoner>(std::move(r),
                                                       std::make_unique<onboard::BuiltinReasoner>(builtin_seed(opt, robot)));
}

}  // namespace

onboard::HttpReasonerConfig http_reasoner_config(const RunOptions& opt) {
  onboard::HttpReasonerConfig cfg;
  cfg.base_url = opt.vlm_url;
  cfg.model = opt.vlm_model.empty() ? "dvlc-builtin" : opt.vlm_model;
  cfg.api_key_file = opt.vlm_key_file;
  cfg.connect_timeout = std::chrono::milliseconds(opt.vlm_connect_timeout_ms);
  cfg.total_timeout = std::chrono::milliseconds(opt.vlm_total_timeout_ms);
  cfg.max_retries = opt.vlm_max_retries;
  cfg.max_concurrency = opt.vlm_max_concurrency;
  cfg.structured_output = opt.vlm_structured_output;
  cfg.temperature = opt.vlm_temperature;
  cfg.max_tokens = opt.vlm_max_tokens;
  cfg.virtual_clock = opt.vlm_virtual_clock;
  cfg.modelled_latency_s = opt.http_latency_s;
  auto f = onboard::bbox_format_from_name(opt.bbox_format);
  if (!f) throw std::runtime_error("--bbox-format must be pixels, pixels_resized or norm1000, not '" + opt.bbox_format + "'");
  cfg.bbox_format = *f;
  auto im = onboard::image_format_from_name(opt.image_format);
  if (!im) throw std::runtime_error("--vlm-image-format must be png or jpeg, not '" + opt.image_format + "'");
  cfg.image_format = *im;
  return cfg;
}

RunOptions reasoner_options(const onboard::RobotConfig& c) {
  const auto& s = c.reasoner;
  RunOptions o;
  o.reasoner = onboard::reasoner_backend_name(s.backend);
  o.vlm_url = s.base_url;
  o.vlm_model = s.model;
  o.vlm_key_file = s.api_key_file;
  o.replay_file = s.replay_file;
  o.bbox_format = std::string(onboard::bbox_format_name(s.bbox_format));
  o.image_format = onboard::image_format_name(s.image_format);
  o.prompts_dir = c.prompts_dir;
  o.vlm_connect_timeout_ms = s.connect_timeout_ms;
  o.vlm_total_timeout_ms = s.total_timeout_ms;
  o.vlm_max_retries = s.max_retries;
  o.vlm_max_concurrency = s.max_concurrency;
  o.vlm_structured_output = s.structured_output;
  o.vlm_temperature = s.temperature;
  o.vlm_max_tokens = s.max_tokens;
  o.vlm_virtual_clock = c.hal == onboard::HalBackend::Sim;  // the world's clock; on hardware, replies as they arrive
  o.reasoning_latency_s = s.latency_s;
  o.seed = static_cast<uint64_t>(c.id) + 1;
  return o;
}

std::unique_ptr<onboard::Reasoner> make_reasoner(const RunOptions& opt, int robot, const hal::Clock& clock) {
  if (opt.reasoner == "builtin") {
    onboard::LatencyModel lm;
    lm.mean_s = opt.reasoning_latency_s;
    lm.seed = opt.seed * 1000003ULL + static_cast<uint64_t>(robot);
    return recorded(opt,
                    std::make_unique<onboard::LatencyReasoner>(
                        std::make_unique<AheadAnswerer>(
                            std::make_unique<onboard::BuiltinReasoner>(builtin_seed(opt, robot))),
                        clock, lm),
                    clock);
  }
  if (opt.reasoner == "http") {
    if (opt.vlm_url.empty()) throw std::runtime_error("--reasoner http needs --vlm-url (e.g. http://127.0.0.1:8000/v1)");
    std::string err;
    auto http = onboard::HttpReasoner::create(http_reasoner_config(opt), *prompts(opt.prompts_dir, true), clock, &err);
    if (!http) throw std::runtime_error(err);
    return validated(opt, robot, recorded(opt, std::move(http), clock));
  }
  if (opt.reasoner == "replay") {
    if (opt.replay_file.empty()) throw std::runtime_error("--reasoner replay needs --replay FILE (a recorded transcript)");
    return validated(opt, robot,
                     recorded(opt, std::make_unique<onboard::ReplayReasoner>(transcript(opt.replay_file), clock), clock));
  }
  throw std::runtime_error("unknown reasoner '" + opt.reasoner + "' (builtin | http | replay)");
}

}  // namespace dvlc::tools
