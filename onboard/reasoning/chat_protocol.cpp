#include "onboard/reasoning/chat_protocol.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "onboard/reasoning/image_codec.hpp"
#include "onboard/reasoning/json_schemas.hpp"

namespace dvlc::onboard {

namespace {
constexpr std::string_view kPngPrefix = "data:image/png;base64,";
constexpr std::string_view kJpegPrefix = "data:image/jpeg;base64,";
constexpr std::string_view kJpgPrefix = "data:image/jpg;base64,";  // not standard, but seen in the wild

bool well_formed(const hal::Image& img) {
  return !img.empty() && img.rgb.size() == static_cast<size_t>(img.width) * img.height * 3;
}
}  // namespace

std::optional<ImageFormat> image_format_from_name(const std::string& name) {
  if (name == "png") return ImageFormat::Png;
  if (name == "jpeg" || name == "jpg") return ImageFormat::Jpeg;
  return std::nullopt;
}

const char* image_format_name(ImageFormat f) { return f == ImageFormat::Jpeg ? "jpeg" : "png"; }

std::string user_text(const Json& user) { return user.dump(-1, ' ', false, Json::error_handler_t::replace); }

std::string png_data_url(const hal::Image& img) {
  if (!well_formed(img)) return {};
  const auto png = encode_png(img);
  if (png.empty()) return {};
  return std::string(kPngPrefix) + base64_encode(png);
}

std::string jpeg_data_url(const hal::Image& img, int quality) {
  if (!well_formed(img)) return {};
  const auto jpeg = encode_jpeg(img, quality);
  if (jpeg.empty()) return {};
  return std::string(kJpegPrefix) + base64_encode(jpeg);
}

std::string image_data_url(const hal::Image& img, ImageFormat format, int jpeg_quality) {
  return format == ImageFormat::Jpeg ? jpeg_data_url(img, jpeg_quality) : png_data_url(img);
}

std::optional<hal::Image> image_from_data_url(const std::string& url) {
  const bool png = url.rfind(kPngPrefix, 0) == 0;
  const size_t skip = png                                 ? kPngPrefix.size()
                      : url.rfind(kJpegPrefix, 0) == 0 ? kJpegPrefix.size()
                      : url.rfind(kJpgPrefix, 0) == 0  ? kJpgPrefix.size()
                                                       : 0;
  if (skip == 0) return std::nullopt;
  auto bytes = base64_decode(url.substr(skip));
  if (!bytes) return std::nullopt;
  return png ? decode_png(*bytes) : decode_jpeg(*bytes);
}

ChatBody build_chat_body(const ReasonerRequest& q, const std::string& system_prompt, const ChatBodyOptions& opt) {
  ChatBody out;
  std::vector<std::string> urls;
  for (const auto& img : q.images) {
    std::string u = image_data_url(img, opt.image_format, opt.jpeg_quality);
    if (u.empty()) {
      out.text_only_fallback = true;
      urls.clear();
      break;
    }
    urls.push_back(std::move(u));
  }
  Json content = Json::array();
  content.push_back({{"type", "text"}, {"text", user_text(q.user)}});
  for (auto& u : urls) content.push_back({{"type", "image_url"}, {"image_url", {{"url", std::move(u)}}}});
  out.images_sent = static_cast<int>(urls.size());

  Json& b = out.body;
  b["model"] = opt.model;
  b["messages"] = Json::array({Json{{"role", "system"}, {"content", system_prompt}},
                               Json{{"role", "user"}, {"content", std::move(content)}}});
  b["temperature"] = opt.temperature;
  b["max_tokens"] = opt.max_tokens;
  b["stream"] = false;
  if (opt.format == ResponseFormat::JsonSchema) {
    b["response_format"] = {
        {"type", "json_schema"},
        {"json_schema", {{"name", response_schema_name(q.type)}, {"schema", response_schema(q)}, {"strict", true}}}};
  } else if (opt.format == ResponseFormat::JsonObject) {
    b["response_format"] = {{"type", "json_object"}};
  }
  return out;
}

ChatCompletion parse_chat_completion(const std::string& body) {
  ChatCompletion c;
  const Json j = Json::parse(body, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    c.error = "the completion is not a JSON object";
    return c;
  }
  if (auto e = j.find("error"); e != j.end() && !e->is_null()) {
    c.error = "server error: " + (e->is_object() && e->contains("message") && (*e)["message"].is_string()
                                      ? (*e)["message"].get<std::string>()
                                      : e->dump());
    return c;
  }
  auto ch = j.find("choices");
  if (ch == j.end() || !ch->is_array() || ch->empty() || !(*ch)[0].is_object()) {
    c.error = "the completion has no choices";
    return c;
  }
  const Json& msg = (*ch)[0].contains("message") ? (*ch)[0]["message"] : Json();
  if (!msg.is_object() || !msg.contains("content") || !msg["content"].is_string()) {
    c.error = "choices[0].message.content is missing or not a string";
    return c;
  }
  c.content = msg["content"].get<std::string>();
  if (auto u = j.find("usage"); u != j.end() && u->is_object()) {
    if (u->contains("prompt_tokens") && (*u)["prompt_tokens"].is_number_integer())
      c.prompt_tokens = (*u)["prompt_tokens"].get<int>();
    if (u->contains("completion_tokens") && (*u)["completion_tokens"].is_number_integer())
      c.completion_tokens = (*u)["completion_tokens"].get<int>();
  }
  c.ok = true;
  return c;
}

Json make_chat_completion(const std::string& id, const std::string& model, const std::string& content,
                          int prompt_tokens, int completion_tokens, int64_t created) {
  return Json{{"id", id},
              {"object", "chat.completion"},
              {"created", created},
              {"model", model},
              {"choices", Json::array({Json{{"index", 0},
                                            {"message", {{"role", "assistant"}, {"content", content}}},
                                            {"finish_reason", "stop"}}})},
              {"usage",
               {{"prompt_tokens", prompt_tokens},
                {"completion_tokens", completion_tokens},
                {"total_tokens", prompt_tokens + completion_tokens}}}};
}

ChatRequest parse_chat_request(const std::string& body) {
  ChatRequest r;
  const Json j = Json::parse(body, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    r.error = "request body is not a JSON object";
    return r;
  }
  if (j.contains("model") && j["model"].is_string()) r.model = j["model"].get<std::string>();
  auto msgs = j.find("messages");
  if (msgs == j.end() || !msgs->is_array() || msgs->empty()) {
    r.error = "'messages' must be a non-empty array";
    return r;
  }
  for (const auto& m : *msgs) {
    if (!m.is_object() || !m.contains("role") || !m["role"].is_string()) continue;
    const std::string role = m["role"].get<std::string>();
    const Json& content = m.contains("content") ? m["content"] : Json();
    if (role == "system") {
      if (content.is_string()) r.system += content.get<std::string>();
      else if (content.is_array())
        for (const auto& p : content)
          if (p.is_object() && p.value("type", "") == "text" && p.contains("text") && p["text"].is_string())
            r.system += p["text"].get<std::string>();
    } else if (role == "user") {
      if (content.is_string()) {
        r.user_text += content.get<std::string>();
        continue;
      }
      if (!content.is_array()) continue;
      for (const auto& p : content) {
        if (!p.is_object()) continue;
        const std::string type = p.value("type", "");
        if (type == "text" && p.contains("text") && p["text"].is_string()) {
          r.user_text += p["text"].get<std::string>();
        } else if (type == "image_url" && p.contains("image_url")) {
          const Json& iu = p["image_url"];
          const std::string url = iu.is_object() && iu.contains("url") && iu["url"].is_string()
                                      ? iu["url"].get<std::string>()
                                      : (iu.is_string() ? iu.get<std::string>() : std::string{});
          if (auto img = image_from_data_url(url)) {
            r.images.push_back(std::move(*img));
            if (url.rfind(kPngPrefix, 0) != 0) ++r.jpeg_images;
          } else {
            ++r.undecodable_images;
          }
        }
      }
    }
  }
  r.user = Json::parse(r.user_text, nullptr, false);
  if (r.user.is_discarded()) r.user = Json();
  if (auto rf = j.find("response_format"); rf != j.end() && rf->is_object()) {
    const std::string type = rf->value("type", "");
    if (type == "json_schema") {
      r.format = ResponseFormat::JsonSchema;
      if (rf->contains("json_schema") && (*rf)["json_schema"].is_object() && (*rf)["json_schema"].contains("schema"))
        r.schema = (*rf)["json_schema"]["schema"];
    } else if (type == "json_object") {
      r.format = ResponseFormat::JsonObject;
    }
  }
  return r;
}

std::optional<std::string> read_api_key(const std::string& path, std::string* error) {
  auto fail = [&](const std::string& m) -> std::optional<std::string> {
    if (error) *error = m;
    return std::nullopt;
  };
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return fail("API key file " + path + " does not exist or cannot be read");
  if (!S_ISREG(st.st_mode)) return fail("API key file " + path + " is not a regular file");
  if (st.st_mode & 077) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    return fail("API key file " + path + " has mode " + mode +
                ": it must not be accessible by group or others (chmod 600 " + path + ")");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail("API key file " + path + " cannot be opened");
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string key = ss.str();
  while (!key.empty() && (key.back() == '\n' || key.back() == '\r' || key.back() == ' ' || key.back() == '\t'))
    key.pop_back();
  const auto b = key.find_first_not_of(" \t\r\n");
  key = b == std::string::npos ? std::string{} : key.substr(b);
  if (key.empty()) return fail("API key file " + path + " is empty");
  if (key.find_first_of("\r\n") != std::string::npos) return fail("API key file " + path + " holds more than one line");
  return key;
}

}  // namespace dvlc::onboard
