#include "onboard/reasoning/http_reasoner.hpp"

#include <curl/curl.h>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "onboard/reasoning/chat_protocol.hpp"
#include "onboard/reasoning/reply_validator.hpp"

namespace dvlc::onboard {

namespace {

using SteadyClock = std::chrono::steady_clock;  // this file is an I/O edge

std::mutex g_servers_mutex;
std::set<std::string> g_refuses_schema;

void global_curl_init() {
  static std::once_flag once;
  std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

std::string trim_slash(std::string s) {
  while (!s.empty() && s.back() == '/') s.pop_back();
  return s;
}

struct HttpResult {
  CURLcode code = CURLE_OK;
  long status = 0;
  std::string body;
  std::string curl_error;
};

size_t write_cb(char* ptr, size_t size, size_t n, void* user) {
  static_cast<std::string*>(user)->append(ptr, size * n);
  return size * n;
}

int progress_cb(void* user, curl_off_t, curl_off_t, curl_off_t, curl_off_t) {
  return static_cast<std::atomic<bool>*>(user)->load() ? 1 : 0;  // non-zero aborts the transfer
}

bool retryable(const HttpResult& r) {
  if (r.code != CURLE_OK) return r.code != CURLE_ABORTED_BY_CALLBACK && r.code != CURLE_URL_MALFORMAT &&
                                 r.code != CURLE_UNSUPPORTED_PROTOCOL;
  return r.status == 429 || r.status >= 500;
}

std::string prefix(const std::string& s, size_t n) { return s.size() <= n ? s : s.substr(0, n) + "..."; }

}  // namespace

struct HttpReasoner::Impl {
  struct Job {
    Ticket ticket = 0;
    ReasonerRequest request;
    hal::Time submit_sim{0};
    SteadyClock::time_point submit_wall;
    bool done = false, cancelled = false;
    ReasonerReply reply;
  };

  HttpReasoner& owner;
  std::string api_key, url;
  mutable std::mutex mu;
  std::condition_variable work_cv, done_cv;
  std::deque<std::shared_ptr<Job>> queue;
  std::map<Ticket, std::shared_ptr<Job>> jobs;
  std::vector<std::thread> workers;
  std::atomic<bool> stop{false};
  HttpStats hstats;

  Impl(HttpReasoner& o, std::string key) : owner(o), api_key(std::move(key)) {
    url = trim_slash(owner.config_.base_url) + "/chat/completions";
  }

  HttpResult post(CURL* h, const std::string& body) {
    HttpResult r;
    const auto& c = owner.config_;
    curl_easy_reset(h);
    curl_slist* headers = nullptr;
    headers = curl_slist_append(headers, "Content-Type: application/json");
    headers = curl_slist_append(headers, "Expect:");
    std::string auth;
    if (!api_key.empty()) {
      auth = "Authorization: Bearer " + api_key;
      headers = curl_slist_append(headers, auth.c_str());
    }
    char err[CURL_ERROR_SIZE] = {0};
    curl_easy_setopt(h, CURLOPT_URL, url.c_str());
    curl_easy_setopt(h, CURLOPT_HTTPHEADER, headers);
    curl_easy_setopt(h, CURLOPT_POST, 1L);
    curl_easy_setopt(h, CURLOPT_POSTFIELDS, body.data());
    curl_easy_setopt(h, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
    curl_easy_setopt(h, CURLOPT_CONNECTTIMEOUT_MS, static_cast<long>(c.connect_timeout.count()));
    curl_easy_setopt(h, CURLOPT_TIMEOUT_MS, static_cast<long>(c.total_timeout.count()));
    curl_easy_setopt(h, CURLOPT_NOSIGNAL, 1L);
    curl_easy_setopt(h, CURLOPT_WRITEFUNCTION, write_cb);
    curl_easy_setopt(h, CURLOPT_WRITEDATA, &r.body);
    curl_easy_setopt(h, CURLOPT_NOPROGRESS, 0L);
    curl_easy_setopt(h, CURLOPT_XFERINFOFUNCTION, progress_cb);
    curl_easy_setopt(h, CURLOPT_XFERINFODATA, &stop);
    curl_easy_setopt(h, CURLOPT_ERRORBUFFER, err);
    r.code = curl_easy_perform(h);
    curl_easy_getinfo(h, CURLINFO_RESPONSE_CODE, &r.status);
    if (r.code != CURLE_OK) r.curl_error = err[0] ? err : curl_easy_strerror(r.code);
    curl_slist_free_all(headers);
    return r;
  }

  // Sleeps for the backoff unless the reasoner is being destroyed.
  bool backoff(int k) {
    const auto& c = owner.config_;
    auto d = c.backoff_initial * (1LL << std::min(k, 20));
    if (d > c.backoff_max) d = c.backoff_max;
    std::unique_lock lk(mu);
    return !work_cv.wait_for(lk, d, [&] { return stop.load(); });
  }

  void count(uint64_t HttpStats::*field) {
    std::lock_guard lk(mu);
    ++(hstats.*field);
  }

  ReasonerReply call(CURL* h, const ReasonerRequest& q) {
    const auto& c = owner.config_;
    ReasonerReply out;
    out.type = q.type;
    const Prompt& prompt = owner.prompts_.get(q.type, q.manipulator_variant);
    ChatBodyOptions opt;
    opt.model = c.model;
    opt.temperature = c.temperature;
    opt.max_tokens = c.max_tokens;
    opt.image_format = c.image_format;
    opt.jpeg_quality = c.jpeg_quality;
    bool tried_object = false;
    int retries = 0;
    for (;;) {
      opt.format = !c.structured_output ? ResponseFormat::None
                   : (tried_object || server_refuses_json_schema(c.base_url)) ? ResponseFormat::JsonObject
                                                                               : ResponseFormat::JsonSchema;
      const ChatBody body = build_chat_body(q, prompt.text, opt);
      if (body.text_only_fallback) count(&HttpStats::text_only);
      count(&HttpStats::requests);
      const HttpResult r = post(h, body.body.dump(-1, ' ', false, Json::error_handler_t::replace));
      if (stop) {
        out.error = "cancelled: the reasoner is shutting down";
        break;
      }
      if (r.code == CURLE_OK && r.status == 200) {
        const ChatCompletion cc = parse_chat_completion(r.body);
        if (!cc.ok) {
          out.error = "unreadable completion from " + url + ": " + cc.error;
          break;
        }
        if (tried_object) {
          std::lock_guard lk(g_servers_mutex);
          g_refuses_schema.insert(c.base_url);
        }
        out.prompt_tokens = cc.prompt_tokens;
        out.completion_tokens = cc.completion_tokens;
        auto obj = extract_json_object(cc.content);
        if (obj.ok()) {
          const int w = q.images.empty() ? 0 : q.images.front().width;
          const int hh = q.images.empty() ? 0 : q.images.front().height;
          out.reply = convert_reply_boxes(q.type, std::move(*obj.value), w, hh, c.bbox_format, c.resize);
        } else {
          out.reply = cc.content;  // the validator counts it as invalid and retries once
        }
        out.ok = true;
        break;
      }
      if (r.code == CURLE_OK) count(&HttpStats::http_errors);
      else count(&HttpStats::transport_errors);
      if (r.code == CURLE_OK && r.status == 400 && opt.format == ResponseFormat::JsonSchema && !tried_object) {
        tried_object = true;  // resend at once with json_object
        count(&HttpStats::json_object_fallbacks);
        continue;
      }
      const std::string why = r.code != CURLE_OK ? "connection: " + r.curl_error
                                                 : "HTTP " + std::to_string(r.status) + ": " + prefix(r.body, 200);
      if (retryable(r) && retries < c.max_retries) {
        if (!backoff(retries)) {
          out.error = "cancelled: the reasoner is shutting down";
          break;
        }
        ++retries;
        count(&HttpStats::retries);
        continue;
      }
      out.error = url + " failed after " + std::to_string(retries) + " retries (" + why + ")";
      break;
    }
    out.retries = retries;
    return out;
  }

  void worker() {
    CURL* h = curl_easy_init();
    for (;;) {
      std::shared_ptr<Job> job;
      {
        std::unique_lock lk(mu);
        work_cv.wait(lk, [&] { return stop || !queue.empty(); });
        if (stop) break;
        job = queue.front();
        queue.pop_front();
        if (job->cancelled) continue;
      }
      ReasonerReply r = h ? call(h, job->request) : ReasonerReply{};
      if (!h) r.error = "curl_easy_init failed";
      const auto end = SteadyClock::now();
      {
        std::lock_guard lk(mu);
        r.latency = std::chrono::duration_cast<hal::Duration>(end - job->submit_wall);
        r.ticket = job->ticket;
        r.type = job->request.type;
        job->reply = std::move(r);
        job->done = true;
      }
      done_cv.notify_all();
    }
    if (h) curl_easy_cleanup(h);
  }
};

bool HttpReasoner::server_refuses_json_schema(const std::string& base_url) {
  std::lock_guard lk(g_servers_mutex);
  return g_refuses_schema.count(base_url) > 0;
}

void HttpReasoner::forget_servers() {
  std::lock_guard lk(g_servers_mutex);
  g_refuses_schema.clear();
}

std::unique_ptr<HttpReasoner> HttpReasoner::create(HttpReasonerConfig config, PromptLibrary prompts,
                                                   const hal::Clock& clock, std::string* error) {
  auto fail = [&](const std::string& m) -> std::unique_ptr<HttpReasoner> {
    if (error) *error = m;
    return nullptr;
  };
  config.base_url = trim_slash(config.base_url);
  if (config.base_url.rfind("http://", 0) != 0 && config.base_url.rfind("https://", 0) != 0)
    return fail("VLM base URL '" + config.base_url + "' must start with http:// or https:// (e.g. http://127.0.0.1:8000/v1)");
  if (config.model.empty()) return fail("no VLM model name given (--vlm-model)");
  if (config.max_concurrency < 1) config.max_concurrency = 1;
  if (config.max_retries < 0) config.max_retries = 0;
  std::string key;
  if (!config.api_key_file.empty()) {
    std::string err;
    auto k = read_api_key(config.api_key_file, &err);
    if (!k) return fail(err);
    key = std::move(*k);
  }
  global_curl_init();
  return std::unique_ptr<HttpReasoner>(new HttpReasoner(std::move(config), std::move(prompts), clock, std::move(key)));
}

HttpReasoner::HttpReasoner(HttpReasonerConfig config, PromptLibrary prompts, const hal::Clock& clock, std::string key)
    : config_(std::move(config)), prompts_(std::move(prompts)), clock_(clock) {
  impl_ = std::make_unique<Impl>(*this, std::move(key));
  for (int i = 0; i < config_.max_concurrency; ++i) impl_->workers.emplace_back([this] { impl_->worker(); });
}

HttpReasoner::~HttpReasoner() {
  {
    std::lock_guard lk(impl_->mu);
    impl_->stop = true;
  }
  impl_->work_cv.notify_all();
  for (auto& t : impl_->workers) t.join();
}

Ticket HttpReasoner::submit(ReasonerRequest request) {
  auto job = std::make_shared<Impl::Job>();
  job->submit_sim = clock_.now();
  job->submit_wall = SteadyClock::now();
  job->request = std::move(request);
  Ticket t;
  {
    std::lock_guard lk(impl_->mu);
    t = static_cast<Ticket>(stats_.calls + 1);
    job->ticket = t;
    impl_->jobs.emplace(t, job);
    impl_->queue.push_back(job);
  }
  ++stats_.calls;
  impl_->work_cv.notify_one();
  return t;
}

std::optional<ReasonerReply> HttpReasoner::poll(Ticket ticket) {
  std::unique_lock lk(impl_->mu);
  auto it = impl_->jobs.find(ticket);
  if (it == impl_->jobs.end()) return std::nullopt;
  auto job = it->second;
  if (config_.virtual_clock && config_.modelled_latency_s > 0) {
    const hal::Duration modelled = hal::from_seconds(config_.modelled_latency_s);
    if (clock_.now() - job->submit_sim < modelled) return std::nullopt;
    impl_->done_cv.wait(lk, [&] { return job->done || impl_->stop.load(); });
    if (!job->done) return std::nullopt;
    job->reply.latency = modelled;
  } else if (config_.virtual_clock) {
    const hal::Duration sim_elapsed = clock_.now() - job->submit_sim;
    if (!job->done) {
      const auto wall_elapsed = std::chrono::duration_cast<hal::Duration>(SteadyClock::now() - job->submit_wall);
      if (sim_elapsed < wall_elapsed) return std::nullopt;  // the latency is not reached yet either way
      impl_->done_cv.wait(lk, [&] { return job->done || impl_->stop.load(); });
      if (!job->done) return std::nullopt;
    }
    if (sim_elapsed < job->reply.latency) return std::nullopt;
  } else if (!job->done) {
    return std::nullopt;
  }
  ReasonerReply r = std::move(job->reply);
  impl_->jobs.erase(it);
  lk.unlock();
  stats_.latency_total_s += hal::to_seconds(r.latency);
  stats_.prompt_tokens += static_cast<uint64_t>(std::max(0, r.prompt_tokens));
  stats_.completion_tokens += static_cast<uint64_t>(std::max(0, r.completion_tokens));
  stats_.retries += static_cast<uint64_t>(std::max(0, r.retries));
  if (!r.ok) ++stats_.failures;
  return r;
}

void HttpReasoner::cancel(Ticket ticket) {
  std::lock_guard lk(impl_->mu);
  auto it = impl_->jobs.find(ticket);
  if (it == impl_->jobs.end()) return;
  it->second->cancelled = true;
  impl_->jobs.erase(it);
}

HttpStats HttpReasoner::http_stats() const {
  std::lock_guard lk(impl_->mu);
  return impl_->hstats;
}

std::string HttpReasoner::status() const {
  const HttpStats h = http_stats();
  return name() + " at " + config_.base_url + ": calls " + std::to_string(stats_.calls) + ", failures " +
         std::to_string(stats_.failures) + ", requests " + std::to_string(h.requests) + ", retries " +
         std::to_string(h.retries) + ", http errors " + std::to_string(h.http_errors) + ", transport errors " +
         std::to_string(h.transport_errors) + ", json_object fallbacks " + std::to_string(h.json_object_fallbacks) +
         (server_refuses_json_schema(config_.base_url) ? " (server refuses json_schema)" : "");
}

}  // namespace dvlc::onboard
