#include <gtest/gtest.h>

#include <deque>

#include "hal/manual_clock.hpp"
#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/latency_reasoner.hpp"
#include "onboard/reasoning/reply_validator.hpp"
#include "onboard/reasoning/validating_reasoner.hpp"
#include "test_helpers.hpp"

using namespace dvlc::onboard;
using dvlc::hal::from_seconds;
using dvlc::hal::ManualClock;

namespace {

// Answers from a script; records every request it was given.
class Scripted final : public ImmediateAnswerer {
 public:
  struct Step {
    bool ok = true;
    Json reply;
  };
  explicit Scripted(std::deque<Step> steps, std::vector<ReasonerRequest>* seen) : steps_(std::move(steps)), seen_(seen) {}
  ReasonerReply answer(const ReasonerRequest& q) override {
    if (seen_) seen_->push_back(q);
    ReasonerReply r;
    r.type = q.type;
    Step s = steps_.empty() ? Step{false, {}} : steps_.front();
    if (!steps_.empty()) steps_.pop_front();
    r.ok = s.ok;
    r.reply = s.reply;
    if (!s.ok) r.error = "scripted failure";
    return r;
  }
  std::string name() const override { return "scripted"; }

 private:
  std::deque<Step> steps_;
  std::vector<ReasonerRequest>* seen_;
};

ReasonerRequest exploration_request() {
  ExplorationRequest e;
  e.candidate_ids = {3, 4};
  return make_request(0, e);
}

LatencyModel fixed(double s) {
  LatencyModel m;
  m.mean_s = s;
  m.jitter = 0;
  return m;
}

}  // namespace

TEST(LatencyReasoner, ReleasesAtTheRightVirtualTime) {
  ManualClock clock;
  LatencyReasoner r(std::make_unique<BuiltinReasoner>(), clock, fixed(2.0));
  const Ticket t = r.submit(exploration_request());
  EXPECT_FALSE(r.poll(t).has_value());
  clock.advance(from_seconds(1.999));
  EXPECT_FALSE(r.poll(t).has_value());
  clock.advance(from_seconds(0.001));
  auto reply = r.poll(t);
  ASSERT_TRUE(reply.has_value());
  EXPECT_TRUE(reply->ok);
  EXPECT_EQ(reply->ticket, t);
  EXPECT_EQ(reply->reply["explore_area_id"], 3);
  EXPECT_NEAR(dvlc::hal::to_seconds(reply->latency), 2.0, 1e-9);
  EXPECT_FALSE(r.poll(t).has_value()) << "exactly once";
  EXPECT_EQ(r.stats().calls, 1u);
  EXPECT_NEAR(r.stats().latency_total_s, 2.0, 1e-9);
}

TEST(LatencyReasoner, AnswersWhenDueAndNeverWhenCancelled) {
  ManualClock clock;
  std::vector<ReasonerRequest> seen;
  LatencyReasoner r(std::make_unique<Scripted>(std::deque<Scripted::Step>{{true, Json{{"explore_area_id", 3}}},
                                                                          {true, Json{{"explore_area_id", 4}}}},
                                               &seen),
                    clock, fixed(1.0));
  const Ticket a = r.submit(exploration_request());
  const Ticket b = r.submit(exploration_request());
  EXPECT_TRUE(seen.empty()) << "submit costs no reasoning";
  r.cancel(a);
  clock.advance(from_seconds(1.0));
  EXPECT_FALSE(r.poll(a).has_value());
  auto reply = r.poll(b);
  ASSERT_TRUE(reply.has_value());
  ASSERT_EQ(seen.size(), 1u) << "the cancelled request was never answered";
  EXPECT_EQ(reply->reply["explore_area_id"], 3);
  EXPECT_EQ(reply->ticket, b);
  EXPECT_EQ(reply->type, PromptType::ExplorationSelection);
  EXPECT_NEAR(dvlc::hal::to_seconds(reply->latency), 1.0, 1e-9);
  EXPECT_EQ(r.stats().calls, 2u);
}

TEST(LatencyReasoner, PerTypeMeanJitterAndCancel) {
  ManualClock clock;
  LatencyModel m;
  m.mean_s = 2.0;
  m.mean_by_type_s[PromptType::Termination] = 0.5;
  m.seed = 7;
  LatencyReasoner a(std::make_unique<BuiltinReasoner>(), clock, m);
  LatencyReasoner b(std::make_unique<BuiltinReasoner>(), clock, m);
  for (int i = 0; i < 20; ++i) {
    const double la = dvlc::hal::to_seconds(a.peek_latency(PromptType::ExplorationSelection));
    EXPECT_EQ(la, dvlc::hal::to_seconds(b.peek_latency(PromptType::ExplorationSelection))) << "same seed, same latency";
    EXPECT_GE(la, 1.4 - 1e-9);
    EXPECT_LE(la, 2.6 + 1e-9);
    const double lt = dvlc::hal::to_seconds(a.peek_latency(PromptType::Termination));
    EXPECT_GE(lt, 0.35 - 1e-9);
    EXPECT_LE(lt, 0.65 + 1e-9);
    a.submit(exploration_request());
    b.submit(exploration_request());
  }
  LatencyModel other = m;
  other.seed = 8;
  LatencyReasoner c(std::make_unique<BuiltinReasoner>(), clock, other);
  EXPECT_NE(a.peek_latency(PromptType::Grounding), c.peek_latency(PromptType::Grounding));
  const Ticket t = a.submit(exploration_request());
  a.cancel(t);
  clock.advance(from_seconds(10));
  EXPECT_FALSE(a.poll(t).has_value());
}

TEST(ValidatingReasoner, RetriesOnceWithTheErrorThenAccepts) {
  ManualClock clock;
  std::vector<ReasonerRequest> seen;
  auto primary = std::make_unique<LatencyReasoner>(
      std::make_unique<Scripted>(std::deque<Scripted::Step>{{true, Json{{"explore_area_id", 9}}},
                                                            {true, Json{{"explore_area_id", 4}}}},
                                 &seen),
      clock, fixed(1.0));
  ValidatingReasoner v(std::move(primary), std::make_unique<BuiltinReasoner>());
  const Ticket t = v.submit(exploration_request());
  clock.advance(from_seconds(1.0));
  EXPECT_FALSE(v.poll(t).has_value()) << "the bad reply was resubmitted";
  clock.advance(from_seconds(1.0));
  auto r = v.poll(t);
  // (The latency reasoner answers a request when it is due, so the retry is
  // seen by the answerer at this second poll.)
  ASSERT_EQ(seen.size(), 2u);
  ASSERT_TRUE(seen[1].user.contains("previous_reply_error"));
  EXPECT_NE(seen[1].user["previous_reply_error"].get<std::string>().find("candidate_ids"), std::string::npos);
  EXPECT_FALSE(seen[0].user.contains("previous_reply_error"));
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->reply["explore_area_id"], 4);
  EXPECT_EQ(r->retries, 1);
  EXPECT_NEAR(dvlc::hal::to_seconds(r->latency), 2.0, 1e-9);
  EXPECT_EQ(v.stats().invalid_replies, 1u);
  EXPECT_EQ(v.stats().fallbacks, 0u);
}

TEST(ValidatingReasoner, FallsBackAfterTwoBadRepliesAndCountsIt) {
  ManualClock clock;
  auto primary = std::make_unique<LatencyReasoner>(
      std::make_unique<Scripted>(std::deque<Scripted::Step>{{true, Json{{"explore_area_id", "3"}}},
                                                            {true, Json::parse(R"({"explore_area_id": 77})")}},
                                 nullptr),
      clock, fixed(0.5));
  ValidatingReasoner v(std::move(primary), std::make_unique<BuiltinReasoner>());
  const auto q = exploration_request();
  const Ticket t = v.submit(q);
  std::optional<ReasonerReply> r;
  for (int i = 0; i < 10 && !r; ++i) {
    clock.advance(from_seconds(0.5));
    r = v.poll(t);
  }
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->ok);
  EXPECT_EQ(validate_reply(q, r->reply, {}), "");
  EXPECT_EQ(r->reply["explore_area_id"], 3) << "the built-in answer";
  EXPECT_EQ(v.stats().invalid_replies, 2u);
  EXPECT_EQ(v.stats().fallbacks, 1u);
  EXPECT_NE(v.status().find("fallbacks 1"), std::string::npos);
}

TEST(ValidatingReasoner, FailedCallFallsBackAndTextRepliesAreParsed) {
  ManualClock clock;
  auto primary = std::make_unique<LatencyReasoner>(
      std::make_unique<Scripted>(std::deque<Scripted::Step>{{false, {}}, {true, Json("```json\n{\"explore_area_id\": 4}\n```")}},
                                 nullptr),
      clock, fixed(0.0));
  ValidatingReasoner v(std::move(primary), std::make_unique<BuiltinReasoner>());
  const Ticket a = v.submit(exploration_request());
  auto ra = v.poll(a);
  ASSERT_TRUE(ra.has_value());
  EXPECT_EQ(ra->reply["explore_area_id"], 3);
  EXPECT_EQ(v.stats().failures, 1u);
  EXPECT_EQ(v.stats().fallbacks, 1u);
  const Ticket b = v.submit(exploration_request());
  auto rb = v.poll(b);
  ASSERT_TRUE(rb.has_value());
  EXPECT_EQ(rb->reply["explore_area_id"], 4) << "fenced text reduced to its object";
  EXPECT_EQ(v.stats().invalid_replies, 0u);
  EXPECT_EQ(v.stats().calls, 2u);
  const Ticket c = v.submit(exploration_request());
  v.cancel(c);
  EXPECT_FALSE(v.poll(c).has_value());
}

TEST(BuiltinReasoner, EveryAnswerValidatesForEveryPromptType) {
  BuiltinReasoner b;
  auto img = test::blank(64, 48);
  const auto team = test::home_team();
  std::vector<ReasonerRequest> qs{
      make_request(0, RoomClassificationRequest{{{"0", 3, 3, {"bed,1,1"}}}}),
      make_request(0, PlaceSelectionRequest{"Find the clock", {{0, "a bedroom"}}, {{1, "clock"}}}),
      make_leader_request({0, "Find the clock", team, {}}),
      make_follower_request({1, "Find the clock", team, {"Find the clock"}}, false),
      exploration_request(),
      make_request(0, GroundingRequest{{"clock"}, 0, img}),
      make_request(0, VerificationRequest{0, "Find the clock", {}, {img, img}}),
      make_request(0, BlockedDoorRequest{0, team, 0, img}),
      make_request(0, TaskSummaryRequest{0, "Find the clock", {}, {img}}),
      make_request(0, TerminationRequest{0, "Find the clock", {}, ""}),
  };
  for (const auto& q : qs) {
    auto r = b.answer(q);
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(validate_reply(q, r.reply, {0, 1, 2}), "") << prompt_type_name(q.type) << ": " << r.reply.dump();
  }
}
