#include "onboard/reasoning/transcript.hpp"

#include <map>

#include "onboard/reasoning/chat_protocol.hpp"
#include "onboard/reasoning/prompt_library.hpp"

namespace dvlc::onboard {

std::string image_sha256(const hal::Image& img) {
  std::string bytes = std::to_string(img.width) + "x" + std::to_string(img.height) + "\n";
  bytes.append(reinterpret_cast<const char*>(img.rgb.data()), img.rgb.size());
  return sha256_hex(bytes);
}

std::string request_key(const ReasonerRequest& r) {
  std::string s = "robot " + std::to_string(r.robot_id) + "\n" + std::string(prompt_type_name(r.type)) + "\n" +
                  (r.manipulator_variant ? "manipulator" : "-") + "\ncamera " + std::to_string(r.camera) + "\n" +
                  user_text(r.user) + "\n";
  for (const auto& img : r.images) s += image_sha256(img) + "\n";
  return sha256_hex(s);
}

Json to_json(const TranscriptEntry& e) {
  Json j;
  j["seq"] = e.seq;
  j["robot"] = e.robot;
  j["prompt_type"] = std::string(prompt_type_name(e.type));
  j["manipulator_variant"] = e.manipulator_variant;
  j["camera"] = e.camera;
  j["prompt_hash"] = e.prompt_hash.empty() ? Json(nullptr) : Json(e.prompt_hash);
  j["request_key"] = e.key;
  j["occurrence"] = e.occurrence;
  j["t_submit_s"] = e.t_submit_s;
  j["user"] = e.user;
  j["image_sha256"] = e.image_hashes;
  j["status"] = e.status;
  j["reply"] = e.reply;
  j["error"] = e.error;
  j["latency_s"] = hal::to_seconds(e.latency);
  j["latency_ns"] = static_cast<int64_t>(e.latency.count());
  j["prompt_tokens"] = e.prompt_tokens;
  j["completion_tokens"] = e.completion_tokens;
  j["retries"] = e.retries;
  return j;
}

std::optional<TranscriptEntry> transcript_entry_from_json(const Json& j, std::string* error) {
  auto fail = [&](const std::string& m) -> std::optional<TranscriptEntry> {
    if (error) *error = m;
    return std::nullopt;
  };
  if (!j.is_object()) return fail("a line is not a JSON object");
  TranscriptEntry e;
  auto need = [&](const char* k, auto pred) { return j.contains(k) && pred(j[k]); };
  if (!need("robot", [](const Json& v) { return v.is_number_integer(); })) return fail("missing integer 'robot'");
  if (!need("prompt_type", [](const Json& v) { return v.is_string(); })) return fail("missing string 'prompt_type'");
  if (!need("request_key", [](const Json& v) { return v.is_string(); })) return fail("missing string 'request_key'");
  if (!need("status", [](const Json& v) { return v.is_string(); })) return fail("missing string 'status'");
  const auto t = prompt_type_from_name(j["prompt_type"].get<std::string>());
  if (!t) return fail("unknown prompt_type '" + j["prompt_type"].get<std::string>() + "'");
  e.type = *t;
  e.robot = j["robot"].get<int>();
  e.key = j["request_key"].get<std::string>();
  e.status = j["status"].get<std::string>();
  if (e.status != "ok" && e.status != "error" && e.status != "cancelled" && e.status != "unanswered")
    return fail("bad status '" + e.status + "' (ok, error, cancelled or unanswered)");
  e.seq = j.value("seq", uint64_t{0});
  e.manipulator_variant = j.value("manipulator_variant", false);
  e.camera = j.value("camera", -1);
  if (j.contains("prompt_hash") && j["prompt_hash"].is_string()) e.prompt_hash = j["prompt_hash"].get<std::string>();
  e.occurrence = j.value("occurrence", uint64_t{0});
  e.t_submit_s = j.value("t_submit_s", 0.0);
  e.user = j.value("user", Json());
  if (j.contains("image_sha256") && j["image_sha256"].is_array())
    for (const auto& h : j["image_sha256"])
      if (h.is_string()) e.image_hashes.push_back(h.get<std::string>());
  e.reply = j.value("reply", Json());
  e.error = j.value("error", std::string{});
  if (j.contains("latency_ns") && j["latency_ns"].is_number_integer())
    e.latency = hal::Duration(j["latency_ns"].get<int64_t>());
  else
    e.latency = hal::from_seconds(j.value("latency_s", 0.0));
  e.prompt_tokens = j.value("prompt_tokens", 0);
  e.completion_tokens = j.value("completion_tokens", 0);
  e.retries = j.value("retries", 0);
  return e;
}

namespace {
std::mutex g_writers_mutex;
std::map<std::string, std::weak_ptr<TranscriptWriter>> g_writers;
}  // namespace

std::shared_ptr<TranscriptWriter> TranscriptWriter::open(const std::string& path, std::string* error) {
  std::lock_guard lk(g_writers_mutex);
  if (auto it = g_writers.find(path); it != g_writers.end())
    if (auto w = it->second.lock()) return w;
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    if (error) *error = "cannot write the transcript " + path;
    return nullptr;
  }
  std::shared_ptr<TranscriptWriter> w(new TranscriptWriter(path, f));
  g_writers[path] = w;
  return w;
}

TranscriptWriter::~TranscriptWriter() {
  if (file_) std::fclose(file_);
}

void TranscriptWriter::write(TranscriptEntry e) {
  std::lock_guard lk(mu_);
  e.seq = seq_++;
  const std::string line = to_json(e).dump(-1, ' ', false, Json::error_handler_t::replace) + "\n";
  std::fwrite(line.data(), 1, line.size(), file_);
  std::fflush(file_);
}

uint64_t TranscriptWriter::lines() const {
  std::lock_guard lk(mu_);
  return seq_;
}

}  // namespace dvlc::onboard
