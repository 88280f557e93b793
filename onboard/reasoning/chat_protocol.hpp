#pragma once
// The OpenAI-compatible chat-completions wire format, both sides, as pure
// functions: the client builds a request body from a ReasonerRequest and
// reads a completion; the local server (vlm_server) reads the same body back
// into a ReasonerRequest and writes a completion.
//
// Request: {model, messages: [{role: system, content: <prompt text>},
//   {role: user, content: [{type: text, text: <user JSON>},
//   {type: image_url, image_url: {url: "data:image/png;base64,..."}}, ...]}],
//   (or "data:image/jpeg;base64,..." with ImageFormat::Jpeg: several times
//   smaller for photo-like camera frames; request size is what hosted
//   services cap)
//   temperature, max_tokens, response_format}. response_format is the nested
// form {type: json_schema, json_schema: {name, schema, strict: true}} (vLLM
// and llama.cpp both read json_schema.schema), or {type: json_object}.
// When any image cannot be encoded the request is sent text-only (the
// numbering of photos would be wrong with one missing).
#include <optional>
#include <string>
#include <vector>

#include "onboard/reasoning/contracts.hpp"

namespace dvlc::onboard {

enum class ResponseFormat { JsonSchema, JsonObject, None };
enum class ImageFormat { Png, Jpeg };

// "png" | "jpeg" (also "jpg"); nullopt for anything else.
std::optional<ImageFormat> image_format_from_name(const std::string& name);
const char* image_format_name(ImageFormat f);

struct ChatBodyOptions {
  std::string model;
  ResponseFormat format = ResponseFormat::JsonSchema;
  double temperature = 0.0;
  int max_tokens = 1024;
  ImageFormat image_format = ImageFormat::Png;
  int jpeg_quality = 90;
};

struct ChatBody {
  Json body;
  int images_sent = 0;
  bool text_only_fallback = false;  // the request had images that could not be encoded
};

ChatBody build_chat_body(const ReasonerRequest& request, const std::string& system_prompt, const ChatBodyOptions& opt);
// The user JSON as it is sent (compact; invalid UTF-8 replaced).
std::string user_text(const Json& user);
// "data:image/png;base64,..." or "" when the image is empty or cannot be encoded.
std::string png_data_url(const hal::Image& img);
// "data:image/jpeg;base64,..." or "" likewise.
std::string jpeg_data_url(const hal::Image& img, int quality = 90);
std::string image_data_url(const hal::Image& img, ImageFormat format, int jpeg_quality = 90);
// A PNG or JPEG data URL (image/png, image/jpeg, image/jpg) decoded to RGB.
std::optional<hal::Image> image_from_data_url(const std::string& url);

struct ChatCompletion {
  bool ok = false;
  std::string content;  // choices[0].message.content
  int prompt_tokens = 0, completion_tokens = 0;
  std::string error;
};
ChatCompletion parse_chat_completion(const std::string& body);
Json make_chat_completion(const std::string& id, const std::string& model, const std::string& content,
                          int prompt_tokens, int completion_tokens, int64_t created = 0);

// The server's view of a request body.
struct ChatRequest {
  std::string model, system;
  std::string user_text;          // the concatenated text parts of the user message
  Json user;                      // user_text parsed (null when it is not JSON)
  std::vector<hal::Image> images;
  int undecodable_images = 0;
  int jpeg_images = 0;            // of `images`, those sent as JPEG
  ResponseFormat format = ResponseFormat::None;
  Json schema;                    // json_schema.schema when given
  std::string error;              // non-empty: the body is not a usable chat request
};
ChatRequest parse_chat_request(const std::string& body);

// The API key from a file: refused (nullopt, `error` set) when the file is
// missing, empty, or readable or writable by group or others (mode & 077).
// The key itself never appears in an error message.
std::optional<std::string> read_api_key(const std::string& path, std::string* error);

}  // namespace dvlc::onboard
