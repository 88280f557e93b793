// Team-message loss and the work it releases (issue 9): a requester that
// presumed its door helper lost (the helper's state messages lost) asks
// again; the helper, still on the job, claims it again instead of ignoring
// the request as busy. Real agents in the small building on the memory bus.
#include <gtest/gtest.h>

#include "tests/integration/security/security_world.hpp"

using namespace dvlc;
using namespace dvlc::onboard;
using namespace dvlc::sectest;

namespace {

constexpr int kHelper = 2;  // the manipulator
constexpr int kRequester = 0;
constexpr uint32_t kRequest = 778;

// Accepts of kRequest by the helper, heard by a listener outside the team.
struct Listener {
  MemoryTeamLink link;
  int accepts = 0, dones = 0;
  explicit Listener(MemoryTeamBus& bus) : link(bus, 9) {}
  void pump() {
    while (auto e = link.receive()) {
      if (e->sender != kHelper) continue;
      if (const auto* a = std::get_if<AssistAcceptMsg>(&e->body))
        accepts += a->request_id == kRequest && a->requester == kRequester;
      if (const auto* d = std::get_if<AssistDoneMsg>(&e->body)) dones += d->request_id == kRequest;
    }
  }
};

}  // namespace

TEST(LossRecovery, HelperAskedAgainForItsJobClaimsItAgain) {
  SecurityWorld w;
  Listener listen(w.bus());
  w.start_mission();
  w.run_for(0.5);
  const AssistRequestMsg req{kRequest, "closed door", {5.0, 3.0}, {5.75, 3.0}, "open_door", kHelper};
  w.robot(kRequester).raw_link->publish(req);
  for (double until = w.time_s() + 10; w.time_s() < until && listen.accepts == 0;) w.tick([&] { listen.pump(); });
  ASSERT_EQ(listen.accepts, 1) << "the manipulator did not take the door job";
  w.run_for(1.0, [&] { listen.pump(); });
  ASSERT_EQ(listen.dones, 0) << "the job ended before it was asked again";
  // The requester presumed it lost and asks again, for the same job.
  w.robot(kRequester).raw_link->publish(req);
  w.run_for(1.0, [&] { listen.pump(); });
  EXPECT_EQ(listen.accepts, 2) << "the helper ignored the repeated request for the job it is doing";
  EXPECT_EQ(listen.dones, 0) << "asked again, the helper must not give the job up";
}
