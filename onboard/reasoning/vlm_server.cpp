#include "onboard/reasoning/vlm_server.hpp"

#include <httplib.h>

#include <algorithm>
#include <cmath>

#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/chat_protocol.hpp"
#include "onboard/reasoning/reply_validator.hpp"
#include "onboard/reasoning/request_reader.hpp"

namespace dvlc::onboard {

namespace {

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::string error_body(const std::string& message, const std::string& type) {
  return Json{{"error", {{"message", message}, {"type", type}, {"code", nullptr}}}}.dump();
}

// Boxes of the built-in reasoner (pixels of our image) in the convention the
// server is told to answer in: the inverse of convert_reply_boxes.
Json to_model_convention(const ReasonerRequest& q, Json reply, BboxFormat f, const ResizePolicy& p) {
  if (f == BboxFormat::Pixels || (q.type != PromptType::Grounding && q.type != PromptType::BlockedDoor)) return reply;
  if (q.images.empty() || !reply.contains("bounding_box") || !reply["bounding_box"].is_array()) return reply;
  const int w = q.images.front().width, h = q.images.front().height;
  const PixelSize rs = resized_input_size(w, h, p);
  Json out = Json::array();
  for (size_t i = 0; i < reply["bounding_box"].size(); ++i) {
    const double v = reply["bounding_box"][i].get<double>();
    const bool x = i % 2 == 0;
    double m = v;
    if (f == BboxFormat::Norm1000) m = v * 1000.0 / (x ? w : h);
    else m = v * (x ? rs.width : rs.height) / (x ? w : h);
    out.push_back(static_cast<int64_t>(std::llround(m)));
  }
  reply["bounding_box"] = std::move(out);
  return reply;
}

std::string malformed_text(const std::string& valid, uint64_t h) {
  switch (h % 3) {
    case 0: return valid.substr(0, valid.size() / 2);                          // cut off mid-object
    case 1: return "I think the answer is the second option, but I am not sure.";  // prose, no JSON
    default: {  // broken syntax: the colons dropped
      std::string t = valid;
      t.erase(std::remove(t.begin(), t.end(), ':'), t.end());
      return t;
    }
  }
}

}  // namespace

Json corrupt_reply(const ReasonerRequest& q, Json r) {
  const std::string long_text(kMaxStatementChars + 50, 'x');
  switch (q.type) {
    case PromptType::RoomClassification:
      if (r.contains("results") && r["results"].is_array() && !r["results"].empty())
        r["results"][0]["id"] = "no-such-area";
      else
        r["results"] = Json::array({Json{{"id", "no-such-area"}, {"description", "x"}, {"areaType", "Unknown"}}});
      break;
    case PromptType::PlaceSelection: r = Json{{"action", 1}, {"id", 9999}}; break;
    case PromptType::LeaderDecomposition: r["task_assign"] = long_text; break;
    case PromptType::FollowerReview: r["task_done"] = "yes"; break;
    case PromptType::ExplorationSelection: {
      int mx = 0;
      for (int id : read_exploration(q).candidate_ids) mx = std::max(mx, id);
      r["explore_area_id"] = mx + 100;
      break;
    }
    case PromptType::Grounding: {
      const int w = q.images.empty() ? 640 : q.images.front().width;
      const int h = q.images.empty() ? 480 : q.images.front().height;
      r["bounding_box"] = Json::array({w + 10, h + 10, w + 60, h + 60});
      break;
    }
    case PromptType::Verification:
      r = Json{{"found", true}, {"in_which_photo", Json::array({static_cast<int>(q.images.size()) + 3})}, {"object", "x"}};
      break;
    case PromptType::BlockedDoor:
      r = Json{{"need_operate", true}, {"operation_robot_id", 99}, {"bounding_box", {1, 1, 2, 2}}, {"message", "x"}};
      break;
    case PromptType::TaskSummary: r["statement"] = long_text; break;
    case PromptType::Termination: r["task_over"] = "maybe"; break;
  }
  return r;
}

VlmServer::VlmServer(VlmServerConfig config) : config_(std::move(config)) {}

std::unique_ptr<VlmServer> VlmServer::start(VlmServerConfig config, std::string* error) {
  std::unique_ptr<VlmServer> s(new VlmServer(std::move(config)));
  std::string perr;
  s->prompts_ = PromptLibrary::load(s->config_.prompts_dir, &perr);
  s->prompts_note_ = s->prompts_ ? "prompts from " + s->prompts_->dir()
                                 : "no prompt library (" + perr + "): prompt types from marker lines only";
  s->server_ = std::make_unique<httplib::Server>();
  VlmServer* self = s.get();
  s->server_->Post("/v1/chat/completions", [self](const httplib::Request& req, httplib::Response& res) {
    const VlmHttpAnswer a = self->handle_chat(req.body, req.get_header_value("Authorization"));
    res.status = a.status;
    res.set_content(a.body, "application/json");
  });
  s->server_->Get("/v1/models", [self](const httplib::Request&, httplib::Response& res) {
    res.set_content(self->models_json(), "application/json");
  });
  s->server_->Get("/health", [](const httplib::Request&, httplib::Response& res) { res.set_content("ok", "text/plain"); });
  if (s->config_.port == 0) {
    s->port_ = s->server_->bind_to_any_port(s->config_.host);
    if (s->port_ <= 0) {
      if (error) *error = "cannot bind an ephemeral port on " + s->config_.host;
      return nullptr;
    }
  } else {
    if (!s->server_->bind_to_port(s->config_.host, s->config_.port)) {
      if (error) *error = "cannot bind " + s->config_.host + ":" + std::to_string(s->config_.port) + " (in use?)";
      return nullptr;
    }
    s->port_ = s->config_.port;
  }
  s->thread_ = std::thread([self] { self->server_->listen_after_bind(); });
  // stop() is a no-op until the accept loop runs: wait for it (bounded).
  for (int i = 0; i < 5000 && !s->server_->is_running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return s;
}

VlmServer::~VlmServer() { stop(); }

void VlmServer::stop() {
  if (server_) server_->stop();
  if (thread_.joinable()) thread_.join();
}

std::string VlmServer::base_url() const { return "http://" + config_.host + ":" + std::to_string(port_) + "/v1"; }

VlmServerStats VlmServer::stats() const {
  std::lock_guard lk(mu_);
  return stats_;
}

std::string VlmServer::models_json() const {
  return Json{{"object", "list"},
              {"data", Json::array({Json{{"id", config_.model}, {"object", "model"}, {"owned_by", "dvlc"}}})}}
      .dump();
}

double VlmServer::draw(const std::string& body, uint64_t salt, uint64_t attempt) const {
  const uint64_t h = splitmix64(splitmix64(config_.faults.seed ^ (salt * 0x9e3779b97f4a7c15ULL)) ^ fnv1a(body) ^
                                splitmix64(attempt + 0x51ed27));
  return static_cast<double>(h >> 11) / static_cast<double>(1ULL << 53);
}

VlmHttpAnswer VlmServer::handle_chat(const std::string& body, const std::string& authorization) {
  uint64_t attempt = 0, id = 0;
  {
    std::lock_guard lk(mu_);
    ++stats_.requests;
    attempt = seen_[fnv1a(body)]++;
    id = next_id_++;
  }
  auto count = [&](uint64_t VlmServerStats::*f) {
    std::lock_guard lk(mu_);
    ++(stats_.*f);
  };
  if (config_.faults.delay.count() > 0) std::this_thread::sleep_for(config_.faults.delay);
  if (!config_.api_key.empty() && authorization != "Bearer " + config_.api_key) {
    count(&VlmServerStats::unauthorized);
    return {401, error_body("missing or wrong API key", "authentication_error")};
  }
  const ChatRequest cr = parse_chat_request(body);
  if (!cr.error.empty()) {
    count(&VlmServerStats::bad_requests);
    return {400, error_body(cr.error, "invalid_request_error")};
  }
  {
    std::lock_guard lk(mu_);
    stats_.images += cr.images.size();
    stats_.jpeg_images += static_cast<uint64_t>(cr.jpeg_images);
    stats_.undecodable_images += static_cast<uint64_t>(cr.undecodable_images);
  }
  if (config_.reject_json_schema && cr.format == ResponseFormat::JsonSchema) {
    count(&VlmServerStats::schema_refusals);
    return {400, error_body("response_format type 'json_schema' is not supported by this server", "invalid_request_error")};
  }
  std::optional<PromptIdentity> ident =
      prompts_ ? prompts_->identify(cr.system) : prompt_identity_from_marker(cr.system);
  if (!ident) {
    count(&VlmServerStats::bad_requests);
    return {400, error_body("cannot tell the prompt type from the system message (no known prompt text and no "
                            "'prompt_type:' marker line)",
                            "invalid_request_error")};
  }
  if (!cr.user.is_object()) {
    count(&VlmServerStats::bad_requests);
    return {400, error_body("the user message text is not a JSON object", "invalid_request_error")};
  }
  if (draw(body, 1, attempt) < config_.faults.http500) {
    count(&VlmServerStats::faults_http500);
    return {500, error_body("injected fault: internal server error", "server_error")};
  }
  ReasonerRequest q;
  q.type = ident->type;
  q.manipulator_variant = ident->manipulator_variant;
  q.user = cr.user;
  q.images = cr.images;
  if (cr.user.contains("my_id") && cr.user["my_id"].is_number_integer()) q.robot_id = cr.user["my_id"].get<int>();
  BuiltinReasoner builtin(config_.builtin_seed);
  Json reply = builtin.answer(q).reply;
  std::string content;
  if (draw(body, 2, attempt) < config_.faults.malformed) {
    count(&VlmServerStats::faults_malformed);
    content = malformed_text(reply.dump(), static_cast<uint64_t>(draw(body, 4, attempt) * 1e9));
  } else {
    if (draw(body, 3, attempt) < config_.faults.out_of_range) {
      count(&VlmServerStats::faults_out_of_range);
      reply = corrupt_reply(q, std::move(reply));
    }
    reply = to_model_convention(q, std::move(reply), config_.bbox_format, config_.resize);
    content = reply.dump(-1, ' ', false, Json::error_handler_t::replace);
  }
  int image_tokens = 0;
  for (const auto& img : cr.images) image_tokens += std::max(1, img.width * img.height / 784);
  const int prompt_tokens = static_cast<int>((cr.system.size() + cr.user_text.size()) / 4) + image_tokens;
  const int completion_tokens = static_cast<int>(content.size() / 4) + 1;
  {
    std::lock_guard lk(mu_);
    ++stats_.answered;
    ++stats_.by_prompt_type[std::string(prompt_type_name(q.type))];
  }
  return {200, make_chat_completion("chatcmpl-dvlc-" + std::to_string(id), cr.model.empty() ? config_.model : cr.model,
                                    content, prompt_tokens, completion_tokens)
                   .dump(-1, ' ', false, Json::error_handler_t::replace)};
}

}  // namespace dvlc::onboard
