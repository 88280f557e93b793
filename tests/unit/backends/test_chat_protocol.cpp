#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "onboard/reasoning/chat_protocol.hpp"
#include "onboard/reasoning/json_schemas.hpp"
#include "onboard/reasoning/prompt_library.hpp"
#include "tests/unit/backends/backend_test_helpers.hpp"

using namespace dvlc::onboard;
namespace bt = dvlc::onboard::backend_test;

namespace {
ReasonerRequest verification_request() { return bt::sample_requests()[7]; }
}  // namespace

TEST(ChatProtocol, BodyHasSystemPromptUserJsonAndImagesAsDataUrls) {
  const ReasonerRequest q = verification_request();
  ASSERT_EQ(q.type, PromptType::Verification);
  ASSERT_EQ(q.images.size(), 2u);
  ChatBodyOptions o;
  o.model = "Qwen/Qwen2.5-VL-7B-Instruct";
  const ChatBody b = build_chat_body(q, "SYSTEM TEXT", o);
  const Json& j = b.body;
  EXPECT_EQ(j["model"], "Qwen/Qwen2.5-VL-7B-Instruct");
  ASSERT_EQ(j["messages"].size(), 2u);
  EXPECT_EQ(j["messages"][0]["role"], "system");
  EXPECT_EQ(j["messages"][0]["content"], "SYSTEM TEXT");
  EXPECT_EQ(j["messages"][1]["role"], "user");
  const Json& parts = j["messages"][1]["content"];
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[0]["type"], "text");
  EXPECT_EQ(Json::parse(parts[0]["text"].get<std::string>()), q.user);
  for (int i = 1; i <= 2; ++i) {
    EXPECT_EQ(parts[i]["type"], "image_url");
    EXPECT_EQ(parts[i]["image_url"]["url"].get<std::string>().rfind("data:image/png;base64,", 0), 0u);
  }
  EXPECT_EQ(b.images_sent, 2);
  EXPECT_FALSE(b.text_only_fallback);
}

TEST(ChatProtocol, ResponseFormatIsTheNestedJsonSchemaForm) {
  const auto reqs = bt::sample_requests();
  ChatBodyOptions o;
  o.model = "m";
  for (const auto& q : reqs) {
    const Json rf = build_chat_body(q, "s", o).body["response_format"];
    EXPECT_EQ(rf["type"], "json_schema");
    ASSERT_TRUE(rf.contains("json_schema"));
    EXPECT_FALSE(rf.contains("schema")) << "the flat form is ignored by llama.cpp";
    EXPECT_EQ(rf["json_schema"]["name"], response_schema_name(q.type));
    EXPECT_EQ(rf["json_schema"]["strict"], true);
    EXPECT_EQ(rf["json_schema"]["schema"]["type"], "object");
  }
  o.format = ResponseFormat::JsonObject;
  EXPECT_EQ(build_chat_body(reqs[0], "s", o).body["response_format"], (Json{{"type", "json_object"}}));
  o.format = ResponseFormat::None;
  EXPECT_FALSE(build_chat_body(reqs[0], "s", o).body.contains("response_format"));
}

TEST(ChatProtocol, TextOnlyWhenAnImageCannotBeEncoded) {
  ReasonerRequest q = verification_request();
  q.images[1].rgb.resize(10);  // a corrupt frame: size does not match
  ChatBodyOptions o;
  o.model = "m";
  const ChatBody b = build_chat_body(q, "s", o);
  EXPECT_TRUE(b.text_only_fallback);
  EXPECT_EQ(b.images_sent, 0);
  const Json& parts = b.body["messages"][1]["content"];
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0]["type"], "text");
}

TEST(ChatProtocol, ServerReadsBackWhatTheClientSends) {
  const ReasonerRequest q = verification_request();
  ChatBodyOptions o;
  o.model = "m";
  const ChatBody b = build_chat_body(q, "prompt_type: PROMPT_TYPE_LOCAL_PLAN_PREDICTION_AA\nbody", o);
  const ChatRequest r = parse_chat_request(b.body.dump());
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.model, "m");
  EXPECT_EQ(r.user, q.user);
  ASSERT_EQ(r.images.size(), 2u);
  EXPECT_EQ(r.images[1].rgb, q.images[1].rgb);
  EXPECT_EQ(r.images[1].width, 640);
  EXPECT_EQ(r.format, ResponseFormat::JsonSchema);
  EXPECT_EQ(r.schema, response_schema(q));
  EXPECT_EQ(parse_chat_request("not json").error.empty(), false);
  EXPECT_EQ(parse_chat_request("{\"messages\": 3}").error.empty(), false);
}

TEST(ChatProtocol, JpegBodyIsReadBackByTheServerSide) {
  const ReasonerRequest q = verification_request();
  ChatBodyOptions o;
  o.model = "m";
  o.image_format = ImageFormat::Jpeg;
  const ChatBody b = build_chat_body(q, "prompt_type: PROMPT_TYPE_VERIFICATION\nbody", o);
  ASSERT_EQ(b.images_sent, 2);
  const Json& parts = b.body["messages"][1]["content"];
  for (int i = 1; i <= 2; ++i)
    EXPECT_EQ(parts[i]["image_url"]["url"].get<std::string>().rfind("data:image/jpeg;base64,", 0), 0u);
  // A photo-like frame (gradients and sensor noise) is several times smaller as JPEG.
  dvlc::hal::Image photo = bt::blank(320, 240);
  uint32_t noise = 12345;
  for (size_t k = 0; k < photo.rgb.size(); ++k) {
    noise = noise * 1664525u + 1013904223u;
    photo.rgb[k] = static_cast<uint8_t>((k / 3 % 320) * 200 / 320 + (noise >> 28));
  }
  EXPECT_LT(jpeg_data_url(photo).size() * 2, png_data_url(photo).size());

  const ChatRequest r = parse_chat_request(b.body.dump());
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.undecodable_images, 0);
  ASSERT_EQ(r.images.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(r.images[i].width, q.images[i].width);
    ASSERT_EQ(r.images[i].height, q.images[i].height);
    ASSERT_EQ(r.images[i].rgb.size(), q.images[i].rgb.size());
    // Lossy, but close: the mean absolute difference of the channels.
    double diff = 0;
    for (size_t k = 0; k < q.images[i].rgb.size(); ++k) diff += std::abs(int(r.images[i].rgb[k]) - int(q.images[i].rgb[k]));
    EXPECT_LT(diff / q.images[i].rgb.size(), 3.0) << "image " << i;
  }
}

TEST(ChatProtocol, JpegDataUrlsDecodeToRgbInTheRightChannelOrder) {
  dvlc::hal::Image red = bt::blank(64, 48, {220, 30, 30});
  const std::string url = jpeg_data_url(red, 95);
  ASSERT_EQ(url.rfind("data:image/jpeg;base64,", 0), 0u);
  auto back = image_from_data_url(url);
  ASSERT_TRUE(back);
  const uint8_t* p = back->at(32, 24);
  EXPECT_NEAR(p[0], 220, 6);
  EXPECT_NEAR(p[1], 30, 6);
  EXPECT_NEAR(p[2], 30, 6);
  // image/jpg is read too; a PNG body under a JPEG type, or garbage, is not.
  EXPECT_TRUE(image_from_data_url("data:image/jpg;base64," + url.substr(std::string("data:image/jpeg;base64,").size())));
  const std::string png = png_data_url(red);
  EXPECT_FALSE(image_from_data_url("data:image/jpeg;base64," + png.substr(std::string("data:image/png;base64,").size())));
  EXPECT_FALSE(image_from_data_url("data:image/jpeg;base64,AAAA"));
  EXPECT_FALSE(image_from_data_url("data:image/gif;base64,R0lGOD"));
  EXPECT_TRUE(jpeg_data_url(dvlc::hal::Image{}).empty());
  EXPECT_EQ(image_format_from_name("jpeg"), ImageFormat::Jpeg);
  EXPECT_EQ(image_format_from_name("png"), ImageFormat::Png);
  EXPECT_FALSE(image_format_from_name("webp"));
  EXPECT_STREQ(image_format_name(ImageFormat::Jpeg), "jpeg");
}

TEST(ChatProtocol, CompletionParsing) {
  const Json c = make_chat_completion("id1", "m", "{\"task_over\": true, \"task_over_reason\": \"done\"}", 120, 9);
  const ChatCompletion p = parse_chat_completion(c.dump());
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.content, "{\"task_over\": true, \"task_over_reason\": \"done\"}");
  EXPECT_EQ(p.prompt_tokens, 120);
  EXPECT_EQ(p.completion_tokens, 9);
  EXPECT_FALSE(parse_chat_completion("{}").ok);
  EXPECT_FALSE(parse_chat_completion("garbage").ok);
  EXPECT_FALSE(parse_chat_completion("{\"choices\": [{\"message\": {\"content\": null}}]}").ok);
  const auto e = parse_chat_completion("{\"error\": {\"message\": \"model not found\"}}");
  EXPECT_FALSE(e.ok);
  EXPECT_NE(e.error.find("model not found"), std::string::npos);
}

TEST(ApiKeyFile, RefusedWhenReadableByOthersAndNeverEchoed) {
  const auto dir = bt::temp_dir("apikey");
  const std::string path = (dir / "key").string();
  { std::ofstream(path) << "sk-secret-value-123\n"; }
  ::chmod(path.c_str(), 0644);
  std::string err;
  EXPECT_FALSE(read_api_key(path, &err));
  EXPECT_NE(err.find("0644"), std::string::npos) << err;
  EXPECT_NE(err.find("chmod 600"), std::string::npos) << err;
  EXPECT_EQ(err.find("sk-secret"), std::string::npos);
  ::chmod(path.c_str(), 0640);
  EXPECT_FALSE(read_api_key(path, &err));
  ::chmod(path.c_str(), 0600);
  auto k = read_api_key(path, &err);
  ASSERT_TRUE(k) << err;
  EXPECT_EQ(*k, "sk-secret-value-123");
  EXPECT_FALSE(read_api_key((dir / "absent").string(), &err));
  { std::ofstream(path, std::ios::trunc) << "\n"; }
  EXPECT_FALSE(read_api_key(path, &err));
  EXPECT_NE(err.find("empty"), std::string::npos);
  std::filesystem::remove_all(dir);
}
