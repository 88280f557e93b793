// AheadAnswerer (tools/runner/ahead_answerer.hpp) under a LatencyReasoner:
// the replies are the inner answerer's, in every timing (answered ahead,
// asked for while being answered, asked for before the worker started,
// cancelled), and a cancelled request is never handed out.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "hal/clock.hpp"
#include "onboard/reasoning/latency_reasoner.hpp"
#include "tools/runner/ahead_answerer.hpp"

using namespace dvlc;

namespace {

// Answers with the request's "n" doubled, slowly when asked to.
class SlowDoubler final : public onboard::ImmediateAnswerer {
 public:
  explicit SlowDoubler(std::atomic<int>& calls) : calls_(calls) {}
  onboard::ReasonerReply answer(const onboard::ReasonerRequest& r) override {
    ++calls_;
    if (r.user.value("slow", false)) std::this_thread::sleep_for(std::chrono::milliseconds(30));
    onboard::ReasonerReply reply;
    reply.ok = true;
    reply.reply = onboard::Json{{"n", 2 * r.user.value("n", 0)}};
    return reply;
  }
  std::string name() const override { return "doubler"; }

 private:
  std::atomic<int>& calls_;
};

class StepClock final : public hal::Clock {
 public:
  hal::Time now() const override { return t_; }
  void advance(hal::Duration d) { t_ += d; }

 private:
  hal::Time t_{0};
};

onboard::ReasonerRequest request(int n, bool slow = false) {
  onboard::ReasonerRequest r;
  r.user = onboard::Json{{"n", n}, {"slow", slow}};
  return r;
}

}  // namespace

TEST(AheadAnswerer, RepliesAreTheInnerAnswerersInEveryTiming) {
  std::atomic<int> calls{0};
  StepClock clock;
  onboard::LatencyModel lm;
  lm.mean_s = 1.0;
  lm.jitter = 0.0;
  auto ahead = std::make_unique<tools::AheadAnswerer>(std::make_unique<SlowDoubler>(calls));
  tools::AheadAnswerer* a = ahead.get();
  onboard::LatencyReasoner r(std::move(ahead), clock, lm);
  const auto t1 = r.submit(request(1));
  const auto t2 = r.submit(request(2, true));
  const auto t3 = r.submit(request(3, true));
  const auto t4 = r.submit(request(4));
  r.cancel(t4);
  EXPECT_FALSE(r.poll(t1));  // not due yet
  clock.advance(hal::from_seconds(1.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  for (auto [t, n] : {std::pair{t3, 3}, std::pair{t1, 1}, std::pair{t2, 2}}) {
    const auto reply = r.poll(t);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->ticket, t);
    EXPECT_EQ(reply->reply.value("n", 0), 2 * n);
  }
  EXPECT_FALSE(r.poll(t4));
  const auto s = a->stats();
  EXPECT_EQ(s.ahead + s.waited + s.inline_, 3u);
  EXPECT_LE(calls.load(), 4);  // never more than once each (the cancelled one at most once)
}
