#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hal/manual_clock.hpp"
#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/latency_reasoner.hpp"
#include "onboard/reasoning/recording_reasoner.hpp"
#include "onboard/reasoning/replay_reasoner.hpp"
#include "onboard/reasoning/validating_reasoner.hpp"
#include "tests/unit/backends/backend_test_helpers.hpp"

using namespace dvlc::onboard;
using namespace std::chrono_literals;
namespace bt = dvlc::onboard::backend_test;
using dvlc::hal::ManualClock;

namespace {

std::vector<ReasonerReply> run_all(Reasoner& r, ManualClock& clock, const std::vector<ReasonerRequest>& reqs,
                                   std::vector<dvlc::hal::Time>* ready_at = nullptr) {
  std::vector<Ticket> t;
  for (const auto& q : reqs) t.push_back(r.submit(q));
  std::vector<std::optional<ReasonerReply>> out(t.size());
  std::vector<dvlc::hal::Time> at(t.size());
  for (int step = 0; step < 1000; ++step) {
    bool all = true;
    for (size_t i = 0; i < t.size(); ++i) {
      if (!out[i]) {
        out[i] = r.poll(t[i]);
        if (out[i]) at[i] = clock.now();
      }
      all = all && out[i];
    }
    if (all) break;
    clock.advance(100ms);
  }
  std::vector<ReasonerReply> v;
  for (auto& o : out) {
    EXPECT_TRUE(o);
    v.push_back(o ? *o : ReasonerReply{});
  }
  if (ready_at) *ready_at = at;
  return v;
}

}  // namespace

TEST(RequestKey, CanonicalAndSensitiveToEveryPart) {
  auto reqs = bt::sample_requests();
  ReasonerRequest a = reqs[7];
  EXPECT_EQ(request_key(a), request_key(reqs[7]));
  ReasonerRequest b = a;
  b.robot_id = 2;
  EXPECT_NE(request_key(a), request_key(b));
  b = a;
  b.images[1].rgb[5] ^= 1;
  EXPECT_NE(request_key(a), request_key(b));
  b = a;
  b.camera = 3;
  EXPECT_NE(request_key(a), request_key(b));
  b = a;
  b.user["overall_task"] = "something else";
  EXPECT_NE(request_key(a), request_key(b));
  // Key order of the user JSON does not matter (canonical dump).
  b = a;
  b.user = Json::parse(R"({"overall_task": ")" + a.user["overall_task"].get<std::string>() +
                       R"(", "key_action_history": [], "my_id": 1})");
  EXPECT_EQ(request_key(a), request_key(b));
}

TEST(RecordReplay, ReplayGivesIdenticalRepliesAtTheSameSimTimes) {
  const auto dir = bt::temp_dir("record");
  const std::string path = (dir / "t.jsonl").string();
  const auto reqs = bt::sample_requests();
  std::string err;
  auto loaded = PromptLibrary::load("prompts", &err);
  ASSERT_TRUE(loaded) << err;
  auto lib = std::make_shared<const PromptLibrary>(*loaded);
  std::vector<ReasonerReply> recorded;
  std::vector<dvlc::hal::Time> rec_at;
  {
    ManualClock clock;
    auto writer = TranscriptWriter::open(path, &err);
    ASSERT_TRUE(writer) << err;
    RecordingReasoner rec(std::make_unique<LatencyReasoner>(std::make_unique<BuiltinReasoner>(), clock), writer,
                          lib, clock);
    recorded = run_all(rec, clock, reqs, &rec_at);
    // A cancelled call is recorded too.
    const Ticket t = rec.submit(reqs[0]);
    rec.cancel(t);
    EXPECT_EQ(rec.recorded(), reqs.size() + 1);
  }
  std::ifstream in(path);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    const Json j = Json::parse(line);
    for (const char* k : {"prompt_type", "prompt_hash", "robot", "request_key", "user", "image_sha256", "reply",
                          "status", "latency_s", "prompt_tokens", "completion_tokens"})
      EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["prompt_hash"].get<std::string>().size(), 64u);
    ++n;
  }
  EXPECT_EQ(n, static_cast<int>(reqs.size()) + 1);

  auto tr = ReplayTranscript::load(path, &err);
  ASSERT_TRUE(tr) << err;
  ManualClock clock;
  ReplayReasoner rep(tr, clock);
  std::vector<dvlc::hal::Time> rep_at;
  const auto replayed = run_all(rep, clock, reqs, &rep_at);
  ASSERT_EQ(replayed.size(), recorded.size());
  for (size_t i = 0; i < recorded.size(); ++i) {
    EXPECT_EQ(replayed[i].reply, recorded[i].reply) << prompt_type_name(reqs[i].type);
    EXPECT_EQ(replayed[i].ok, recorded[i].ok);
    EXPECT_EQ(replayed[i].latency, recorded[i].latency);
    EXPECT_EQ(replayed[i].prompt_tokens, recorded[i].prompt_tokens);
    EXPECT_EQ(rep_at[i], rec_at[i]);
  }
  // The cancelled call: consumed in order, never answered.
  const Ticket t = rep.submit(reqs[0]);
  clock.advance(100s);
  EXPECT_FALSE(rep.poll(t));
  rep.cancel(t);
  std::filesystem::remove_all(dir);
}

// A call still waiting for its reply when the run ends (the recorder is
// destroyed) is written as "unanswered": a replay of the same run leaves it
// unanswered instead of stopping with a missing-request error (the cause of
// replays that broke off at the end of a run with modelled HTTP latency).
TEST(RecordReplay, CallInFlightAtTheEndIsRecordedAsUnanswered) {
  const auto dir = bt::temp_dir("inflight");
  const std::string path = (dir / "t.jsonl").string();
  const auto reqs = bt::sample_requests();
  std::string err;
  {
    ManualClock clock;
    auto writer = TranscriptWriter::open(path, &err);
    ASSERT_TRUE(writer) << err;
    LatencyModel lm;
    lm.mean_s = 2.0;
    RecordingReasoner rec(std::make_unique<LatencyReasoner>(std::make_unique<BuiltinReasoner>(), clock, lm), writer,
                          nullptr, clock);
    const Ticket a = rec.submit(reqs[0]);
    clock.advance(5s);
    ASSERT_TRUE(rec.poll(a));
    const Ticket b = rec.submit(reqs[1]);
    clock.advance(500ms);
    EXPECT_FALSE(rec.poll(b));  // the run ends now, before b's reply
    EXPECT_EQ(rec.recorded(), 1u);
  }
  std::ifstream in(path);
  std::vector<Json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(Json::parse(line));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["status"], "ok");
  EXPECT_EQ(lines[1]["status"], "unanswered");
  EXPECT_EQ(lines[1]["request_key"], request_key(reqs[1]));
  EXPECT_EQ(lines[1]["latency_ns"].get<int64_t>(), std::chrono::nanoseconds(500ms).count());

  auto tr = ReplayTranscript::load(path, &err);
  ASSERT_TRUE(tr) << err;
  ManualClock clock;
  ReplayReasoner rep(tr, clock);
  const Ticket a = rep.submit(reqs[0]);
  clock.advance(5s);
  ASSERT_TRUE(rep.poll(a));
  const Ticket b = rep.submit(reqs[1]);
  for (int i = 0; i < 100; ++i) {
    EXPECT_NO_THROW(EXPECT_FALSE(rep.poll(b)));
    clock.advance(1s);
  }
  // A third request was never made in the recording: still a clear error.
  const Ticket c = rep.submit(reqs[2]);
  EXPECT_THROW(rep.poll(c), ReplayMissError);
  std::filesystem::remove_all(dir);
}

TEST(RecordReplay, RepeatedRequestsReplayInOrder) {
  const auto dir = bt::temp_dir("repeat");
  const std::string path = (dir / "t.jsonl").string();
  const ReasonerRequest q = bt::sample_requests()[10];
  {
    ManualClock clock;
    std::ofstream out(path);
    TranscriptEntry e;
    e.robot = q.robot_id;
    e.type = q.type;
    e.key = request_key(q);
    for (int i = 0; i < 2; ++i) {
      e.occurrence = i;
      e.reply = Json{{"task_over", i == 1}, {"task_over_reason", "r" + std::to_string(i)}};
      e.latency = std::chrono::milliseconds(1500 + i);
      out << to_json(e).dump() << "\n";
    }
  }
  std::string err;
  auto tr = ReplayTranscript::load(path, &err);
  ASSERT_TRUE(tr) << err;
  ManualClock clock;
  ReplayReasoner rep(tr, clock);
  EXPECT_EQ(rep.answer_now(q).reply["task_over_reason"], "r0");
  const auto r1 = rep.answer_now(q);
  EXPECT_EQ(r1.reply["task_over_reason"], "r1");
  EXPECT_EQ(r1.latency, 1501ms);
  EXPECT_THROW(rep.answer_now(q), ReplayMissError);  // a third one was never recorded
  std::filesystem::remove_all(dir);
}

TEST(RecordReplay, MissingRequestIsAClearError) {
  const auto dir = bt::temp_dir("miss");
  const std::string path = (dir / "t.jsonl").string();
  { std::ofstream(path) << ""; }
  std::string err;
  auto tr = ReplayTranscript::load(path, &err);
  ASSERT_TRUE(tr) << err;
  ManualClock clock;
  ReplayReasoner rep(tr, clock);
  const ReasonerRequest q = bt::sample_requests(2)[10];
  // Wrapped like the runner wraps it: the error must not be swallowed by the fallback.
  ValidatingReasoner v(std::make_unique<ReplayReasoner>(tr, clock), std::make_unique<BuiltinReasoner>());
  const Ticket t = v.submit(q);
  try {
    v.poll(t);
    FAIL() << "expected ReplayMissError";
  } catch (const ReplayMissError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("PROMPT_TYPE_TASK_OVER_PREDICTION"), std::string::npos) << m;
    EXPECT_NE(m.find("robot 2"), std::string::npos) << m;
    EXPECT_NE(m.find("\"my_current_observation\""), std::string::npos) << m;
    EXPECT_NE(m.find(path), std::string::npos) << m;
  }
  // A request cancelled at once does not stop the run.
  const Ticket t2 = rep.submit(q);
  rep.cancel(t2);
  std::filesystem::remove_all(dir);
}

TEST(RecordReplay, BadTranscriptLinesAreReportedWithTheirLineNumber) {
  const auto dir = bt::temp_dir("badline");
  const std::string path = (dir / "t.jsonl").string();
  { std::ofstream(path) << "{\"robot\": 1, \"prompt_type\": \"PROMPT_TYPE_TASK_OVER_PREDICTION\", \"request_key\": \"k\", \"status\": \"ok\"}\n{oops\n"; }
  std::string err;
  EXPECT_FALSE(ReplayTranscript::load(path, &err));
  EXPECT_NE(err.find(":2:"), std::string::npos) << err;
  EXPECT_FALSE(ReplayTranscript::load((dir / "absent.jsonl").string(), &err));
  std::filesystem::remove_all(dir);
}
