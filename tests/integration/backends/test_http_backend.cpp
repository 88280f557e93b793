// The HTTP client against a real vlm_server on an ephemeral loopback port.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "hal/manual_clock.hpp"
#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/http_reasoner.hpp"
#include "onboard/reasoning/recording_reasoner.hpp"
#include "onboard/reasoning/replay_reasoner.hpp"
#include "onboard/reasoning/reply_validator.hpp"
#include "onboard/reasoning/validating_reasoner.hpp"
#include "onboard/reasoning/vlm_server.hpp"
#include "tests/unit/backends/backend_test_helpers.hpp"

using namespace dvlc::onboard;
using namespace std::chrono_literals;
namespace bt = dvlc::onboard::backend_test;
using dvlc::hal::ManualClock;

namespace {

PromptLibrary prompts() {
  std::string err;
  auto lib = PromptLibrary::load("prompts", &err);
  if (!lib) throw std::runtime_error(err);
  return *lib;
}

std::unique_ptr<VlmServer> serve(VlmServerConfig c = {}) {
  c.prompts_dir = "prompts";
  std::string err;
  auto s = VlmServer::start(std::move(c), &err);
  if (!s) throw std::runtime_error(err);
  return s;
}

HttpReasonerConfig client_config(const VlmServer& s) {
  HttpReasonerConfig c;
  c.base_url = s.base_url();
  c.model = "dvlc-builtin";
  c.total_timeout = 10s;
  c.backoff_initial = 5ms;
  c.backoff_max = 20ms;
  return c;
}

std::unique_ptr<HttpReasoner> client(HttpReasonerConfig c, const dvlc::hal::Clock& clock) {
  std::string err;
  auto r = HttpReasoner::create(std::move(c), prompts(), clock, &err);
  if (!r) throw std::runtime_error(err);
  return r;
}

// Polls until the reply is there (wall time bound), advancing the sim clock.
ReasonerReply wait(Reasoner& r, Ticket t, ManualClock& clock, std::chrono::milliseconds limit = 20s) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (auto rep = r.poll(t)) return *rep;
    std::this_thread::sleep_for(2ms);
    clock.advance(50ms);
  }
  ADD_FAILURE() << "no reply within the limit";
  return {};
}

class HttpBackend : public ::testing::Test {
 protected:
  void SetUp() override { HttpReasoner::forget_servers(); }
  ManualClock clock_;
};

}  // namespace

TEST_F(HttpBackend, RoundTripEveryPromptType) {
  auto server = serve();
  auto http = client(client_config(*server), clock_);
  BuiltinReasoner local;
  std::set<PromptType> seen;
  for (const auto& q : bt::sample_requests()) {
    const ReasonerReply r = wait(*http, http->submit(q), clock_);
    ASSERT_TRUE(r.ok) << prompt_type_name(q.type) << ": " << r.error;
    EXPECT_EQ(validate_reply(q, r.reply, {}), "") << prompt_type_name(q.type) << ": " << r.reply.dump();
    EXPECT_EQ(r.reply, local.answer(q).reply) << prompt_type_name(q.type);
    EXPECT_GT(r.prompt_tokens, 0);
    EXPECT_GT(r.completion_tokens, 0);
    EXPECT_GT(r.latency.count(), 0);
    EXPECT_EQ(r.retries, 0);
    seen.insert(q.type);
  }
  EXPECT_EQ(seen.size(), 10u);
  const auto st = server->stats();
  EXPECT_EQ(st.answered, 11u);
  EXPECT_EQ(st.by_prompt_type.size(), 10u);
  EXPECT_EQ(st.schema_refusals, 0u);
  EXPECT_EQ(http->stats().calls, 11u);
  EXPECT_GT(http->stats().prompt_tokens, 11u * 10);
  // The verification request carried both photos, the exploration one the mini-map.
  EXPECT_GT(http->stats().prompt_tokens, 2u * 640 * 480 / 784);
}

TEST_F(HttpBackend, RetriesInjected500s) {
  VlmServerConfig sc;
  sc.faults.http500 = 0.5;
  sc.faults.seed = 3;
  auto server = serve(sc);
  auto cfg = client_config(*server);
  cfg.max_retries = 10;
  auto http = client(cfg, clock_);
  int retries = 0;
  for (const auto& q : bt::sample_requests()) {
    const ReasonerReply r = wait(*http, http->submit(q), clock_);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(validate_reply(q, r.reply, {}), "");
    retries += r.retries;
  }
  EXPECT_GT(retries, 0);
  EXPECT_EQ(static_cast<uint64_t>(retries), server->stats().faults_http500);
  EXPECT_EQ(http->http_stats().retries, server->stats().faults_http500);
}

TEST_F(HttpBackend, GivesUpAfterMaxRetries) {
  VlmServerConfig sc;
  sc.faults.http500 = 1.0;
  auto server = serve(sc);
  auto cfg = client_config(*server);
  cfg.max_retries = 2;
  auto http = client(cfg, clock_);
  const ReasonerReply r = wait(*http, http->submit(bt::sample_requests()[10]), clock_);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.retries, 2);
  EXPECT_NE(r.error.find("HTTP 500"), std::string::npos) << r.error;
  EXPECT_EQ(server->stats().requests, 3u);
  EXPECT_EQ(http->stats().failures, 1u);
}

TEST_F(HttpBackend, FallsBackToJsonObjectWhenJsonSchemaIsRefused) {
  VlmServerConfig sc;
  sc.reject_json_schema = true;
  auto server = serve(sc);
  auto http = client(client_config(*server), clock_);
  const auto reqs = bt::sample_requests();
  for (const auto& q : reqs) {
    const ReasonerReply r = wait(*http, http->submit(q), clock_);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(validate_reply(q, r.reply, {}), "");
  }
  // Refused once; remembered for the server from then on.
  EXPECT_EQ(server->stats().schema_refusals, 1u);
  EXPECT_EQ(http->http_stats().json_object_fallbacks, 1u);
  EXPECT_TRUE(HttpReasoner::server_refuses_json_schema(server->base_url()));
  // Another robot's reasoner talking to the same server starts with json_object.
  auto other = client(client_config(*server), clock_);
  EXPECT_TRUE(wait(*other, other->submit(reqs[0]), clock_).ok);
  EXPECT_EQ(server->stats().schema_refusals, 1u);
}

TEST_F(HttpBackend, TotalTimeoutIsRetriedThenReported) {
  VlmServerConfig sc;
  sc.faults.delay = 800ms;
  auto server = serve(sc);
  auto cfg = client_config(*server);
  cfg.total_timeout = 150ms;
  cfg.max_retries = 1;
  auto http = client(cfg, clock_);
  const auto t0 = std::chrono::steady_clock::now();
  const ReasonerReply r = wait(*http, http->submit(bt::sample_requests()[10]), clock_);
  const auto took = std::chrono::steady_clock::now() - t0;
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.retries, 1);
  EXPECT_NE(r.error.find("connection"), std::string::npos) << r.error;
  EXPECT_LT(took, 700ms);  // two attempts of 150 ms, not the server's 800 ms
  EXPECT_EQ(http->http_stats().transport_errors, 2u);
}

TEST_F(HttpBackend, ConnectionRefusedIsATransportFailure) {
  int port = 0;
  {
    auto server = serve();
    port = server->port();
  }  // closed again
  HttpReasonerConfig cfg;
  cfg.base_url = "http://127.0.0.1:" + std::to_string(port) + "/v1";
  cfg.model = "m";
  cfg.max_retries = 2;
  cfg.backoff_initial = 1ms;
  auto http = client(cfg, clock_);
  const ReasonerReply r = wait(*http, http->submit(bt::sample_requests()[10]), clock_);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.retries, 2);
}

TEST_F(HttpBackend, ApiKeyIsSentAndABadKeyFileIsRefused) {
  VlmServerConfig sc;
  sc.api_key = "sk-test-0123";
  auto server = serve(sc);
  const auto dir = bt::temp_dir("http_key");
  const std::string key = (dir / "key").string();
  { std::ofstream(key) << "sk-test-0123\n"; }
  ::chmod(key.c_str(), 0600);
  auto cfg = client_config(*server);
  cfg.api_key_file = key;
  auto http = client(cfg, clock_);
  EXPECT_TRUE(wait(*http, http->submit(bt::sample_requests()[10]), clock_).ok);
  // Without the key: 401, not retried.
  auto anon = client(client_config(*server), clock_);
  const ReasonerReply r = wait(*anon, anon->submit(bt::sample_requests()[10]), clock_);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.retries, 0);
  EXPECT_NE(r.error.find("HTTP 401"), std::string::npos);
  ::chmod(key.c_str(), 0644);
  std::string err;
  EXPECT_FALSE(HttpReasoner::create(cfg, prompts(), clock_, &err));
  EXPECT_NE(err.find("group or others"), std::string::npos) << err;
  EXPECT_EQ(err.find("sk-test"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_F(HttpBackend, BoxConventionsConvertedToOurPixels) {
  for (auto f : {BboxFormat::Norm1000, BboxFormat::PixelsResized}) {
    VlmServerConfig sc;
    sc.bbox_format = f;
    auto server = serve(sc);
    auto cfg = client_config(*server);
    cfg.bbox_format = f;
    auto http = client(cfg, clock_);
    const auto q = bt::sample_requests()[6];
    const ReasonerReply r = wait(*http, http->submit(q), clock_);
    ASSERT_TRUE(r.ok) << r.error;
    const Json want = BuiltinReasoner().answer(q).reply["bounding_box"];
    ASSERT_EQ(r.reply["bounding_box"].size(), 4u);
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(r.reply["bounding_box"][i].get<int>(), want[i].get<int>(), 1) << bbox_format_name(f);
    EXPECT_EQ(validate_reply(q, r.reply, {}), "");
  }
}

TEST_F(HttpBackend, VirtualClockHandsTheReplyOutAtSubmitPlusMeasuredLatency) {
  VlmServerConfig sc;
  sc.faults.delay = 200ms;
  auto server = serve(sc);
  auto cfg = client_config(*server);
  cfg.virtual_clock = true;
  auto http = client(cfg, clock_);
  const Ticket t = http->submit(bt::sample_requests()[10]);
  clock_.advance(100ms);
  EXPECT_FALSE(http->poll(t));  // waits for the call if needed, but 100 ms < latency
  clock_.advance(10s);
  auto r = http->poll(t);  // the call is over by now: handed out
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->ok) << r->error;
  EXPECT_GE(r->latency, 200ms);
  EXPECT_LT(r->latency, 5s);
}

TEST_F(HttpBackend, MalformedAndOutOfRangeRepliesAreCountedAndReplacedByTheFallback) {
  for (int mode = 0; mode < 2; ++mode) {
    VlmServerConfig sc;
    (mode == 0 ? sc.faults.malformed : sc.faults.out_of_range) = 1.0;
    auto server = serve(sc);
    ValidatingReasoner v(client(client_config(*server), clock_), std::make_unique<BuiltinReasoner>());
    const auto reqs = bt::sample_requests();
    for (const auto& q : reqs) {
      const ReasonerReply r = wait(v, v.submit(q), clock_);
      EXPECT_TRUE(r.ok);
      EXPECT_EQ(validate_reply(q, r.reply, {}), "") << prompt_type_name(q.type);
    }
    EXPECT_EQ(v.stats().fallbacks, reqs.size()) << "mode " << mode;
    EXPECT_EQ(v.stats().invalid_replies, 2 * reqs.size()) << "mode " << mode;  // the reply and its retry
  }
}

TEST_F(HttpBackend, RecordThenReplayGivesIdenticalReplies) {
  VlmServerConfig sc;
  sc.faults.malformed = 0.3;
  sc.faults.out_of_range = 0.2;
  sc.faults.seed = 11;
  auto server = serve(sc);
  const auto dir = bt::temp_dir("http_record");
  const std::string path = (dir / "transcript.jsonl").string();
  const auto lib = std::make_shared<const PromptLibrary>(prompts());
  const auto reqs = bt::sample_requests();
  std::vector<ReasonerReply> recorded;
  ReasonerStats rec_stats;
  {
    std::string err;
    auto writer = TranscriptWriter::open(path, &err);
    ASSERT_TRUE(writer) << err;
    ValidatingReasoner v(std::make_unique<RecordingReasoner>(client(client_config(*server), clock_), writer, lib, clock_),
                         std::make_unique<BuiltinReasoner>());
    for (const auto& q : reqs) recorded.push_back(wait(v, v.submit(q), clock_));
    rec_stats = v.stats();
  }
  EXPECT_GT(rec_stats.invalid_replies, 0u);
  std::string err;
  auto tr = ReplayTranscript::load(path, &err);
  ASSERT_TRUE(tr) << err;
  // One line per call of the HTTP reasoner: each request, plus one retry per invalid first reply.
  EXPECT_EQ(tr->size(), reqs.size() + rec_stats.invalid_replies - rec_stats.fallbacks);
  ManualClock clock;
  ValidatingReasoner v(std::make_unique<ReplayReasoner>(tr, clock), std::make_unique<BuiltinReasoner>());
  for (size_t i = 0; i < reqs.size(); ++i) {
    const ReasonerReply r = wait(v, v.submit(reqs[i]), clock);
    EXPECT_EQ(r.reply, recorded[i].reply) << prompt_type_name(reqs[i].type);
    EXPECT_EQ(r.latency, recorded[i].latency);
  }
  EXPECT_EQ(v.stats().invalid_replies, rec_stats.invalid_replies);
  EXPECT_EQ(v.stats().fallbacks, rec_stats.fallbacks);
  std::filesystem::remove_all(dir);
}

TEST_F(HttpBackend, JpegImagesAreSentAndDecodedByTheServer) {
  const auto reqs = bt::sample_requests();
  const ReasonerRequest& verification = reqs[7];
  ASSERT_EQ(verification.images.size(), 2u);
  for (auto f : {ImageFormat::Png, ImageFormat::Jpeg}) {
    auto server = serve();
    auto cfg = client_config(*server);
    cfg.image_format = f;
    auto http = client(cfg, clock_);
    const ReasonerReply r = wait(*http, http->submit(verification), clock_);
    ASSERT_TRUE(r.ok) << image_format_name(f) << ": " << r.error;
    EXPECT_EQ(validate_reply(verification, r.reply, {}), "") << image_format_name(f);
    EXPECT_EQ(r.reply, BuiltinReasoner().answer(verification).reply) << image_format_name(f);
    const auto st = server->stats();
    EXPECT_EQ(st.images, 2u) << image_format_name(f);
    EXPECT_EQ(st.jpeg_images, f == ImageFormat::Jpeg ? 2u : 0u) << image_format_name(f);
    EXPECT_EQ(st.undecodable_images, 0u) << image_format_name(f);
    EXPECT_EQ(http->http_stats().text_only, 0u);
    // The server counted the decoded photos' tokens.
    EXPECT_GT(r.prompt_tokens, 2 * 640 * 480 / 784) << image_format_name(f);
  }
}

TEST_F(HttpBackend, TokensAndRetriesSummedAsTheTranscriptRecordsThem) {
  VlmServerConfig sc;
  sc.faults.http500 = 0.3;
  sc.faults.malformed = 0.2;
  sc.faults.seed = 5;
  auto server = serve(sc);
  const auto dir = bt::temp_dir("http_sums");
  const std::string path = (dir / "transcript.jsonl").string();
  auto cfg = client_config(*server);
  cfg.max_retries = 8;
  ReasonerStats st;
  {
    std::string err;
    auto writer = TranscriptWriter::open(path, &err);
    ASSERT_TRUE(writer) << err;
    ValidatingReasoner v(std::make_unique<RecordingReasoner>(client(cfg, clock_), writer,
                                                             std::make_shared<const PromptLibrary>(prompts()), clock_),
                         std::make_unique<BuiltinReasoner>());
    for (int round = 0; round < 3; ++round)
      for (const auto& q : bt::sample_requests()) wait(v, v.submit(q), clock_);
    st = v.stats();
  }
  uint64_t prompt = 0, completion = 0, retries = 0, lines = 0;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line); ++lines) {
    const Json j = Json::parse(line);
    prompt += j["prompt_tokens"].get<uint64_t>();
    completion += j["completion_tokens"].get<uint64_t>();
    retries += j["retries"].get<uint64_t>();
  }
  EXPECT_GT(lines, 33u);  // the calls and the validator's resubmissions
  EXPECT_GT(st.invalid_replies, 0u);
  EXPECT_GT(retries, 0u);
  EXPECT_EQ(st.prompt_tokens, prompt);
  EXPECT_EQ(st.completion_tokens, completion);
  EXPECT_EQ(st.retries, retries);
  EXPECT_EQ(st.retries, server->stats().faults_http500);  // every 500 retried, none given up on
  std::filesystem::remove_all(dir);
}

TEST(VlmServer, CorruptRepliesAreInvalidForEveryPromptType) {
  BuiltinReasoner b;
  for (const auto& q : bt::sample_requests()) {
    const Json good = b.answer(q).reply;
    EXPECT_EQ(validate_reply(q, good, {}), "") << prompt_type_name(q.type);
    EXPECT_NE(validate_reply(q, corrupt_reply(q, good), {}), "") << prompt_type_name(q.type);
  }
}

TEST(VlmServer, RejectsRequestsItCannotRead) {
  auto server = serve();
  EXPECT_EQ(server->handle_chat("nope").status, 400);
  const Json unknown{{"model", "m"},
                     {"messages", Json::array({Json{{"role", "system"}, {"content", "Be helpful."}},
                                               Json{{"role", "user"}, {"content", "{}"}}})}};
  const auto a = server->handle_chat(unknown.dump());
  EXPECT_EQ(a.status, 400);
  EXPECT_NE(a.body.find("prompt type"), std::string::npos);
  EXPECT_NE(server->models_json().find("dvlc-builtin"), std::string::npos);
}
