// A door job from a requester's rough fix: a drone's estimate of a closed
// door may be either end of it, or a little off its plane. The helper must
// open the door from any of those, and must never report a door opened that
// is still closed (teammates then plan through it and the part of the
// building behind it is never seen: the multiprocess home mission in CI lost
// its garage that way). Real agents in the small building on the memory bus.
#include <gtest/gtest.h>

#include <cmath>

#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/latency_reasoner.hpp"
#include "tests/integration/security/security_world.hpp"

using namespace dvlc;
using namespace dvlc::onboard;
using namespace dvlc::sectest;

namespace {

constexpr int kHelper = 2;  // the manipulator
constexpr int kRequester = 0;
constexpr uint32_t kRequest = 4242;
constexpr double kJobLimitS = 150;

struct Done {
  bool heard = false;
  bool success = false;
  bool has_doorway = false;
  hal::Vec2 doorway_a, doorway_b;
};

struct Fix {
  const char* name;
  hal::Vec2 position;  // the requester's estimate of the door (truly (5, 2.5)-(5, 3.5))
};

class DoorJob : public ::testing::TestWithParam<Fix> {};

// The built-in reasoner, except that its blocked-door check never sees a
// closed door (a model that looked at the wall beside the door).
class BlindDoorCheck final : public ImmediateAnswerer {
 public:
  explicit BlindDoorCheck(uint64_t seed) : inner_(seed) {}
  ReasonerReply answer(const ReasonerRequest& r) override {
    ReasonerReply out = inner_.answer(r);
    if (r.type == PromptType::BlockedDoor) {
      out.reply = Json{{"need_operate", false}, {"operation_robot_id", nullptr},
                       {"bounding_box", Json::array({0, 0, 0, 0})}, {"message", "No door in view."}};
      ++blind_checks;
    }
    return out;
  }
  std::string name() const override { return "blind-door-check"; }
  static inline int blind_checks = 0;

 private:
  BuiltinReasoner inner_;
};

struct JobResult {
  Done done;
  bool door_open = false;
  int blocked_in_helper = -1, blocked_in_teammate = -1;  // doorway cells still occupied
};

// Occupied cells of the doorway's middle (the wall x 4.9..5.1, y 2.75..3.25):
// where a robot passes once the door is open.
int blocked_doorway_cells(const GridMap& g) {
  int n = 0;
  for (double y = 2.75; y <= 3.25 + 1e-9; y += g.resolution())
    for (double x = 4.9; x <= 5.1 + 1e-9; x += g.resolution()) n += g.at_world(x, y) == Cell::Occupied;
  return n;
}

JobResult run_job(SecurityWorld& w, hal::Vec2 p) {
  MemoryTeamLink listener(w.bus(), 9);
  JobResult out;
  auto pump = [&] {
    while (auto e = listener.receive()) {
      if (e->sender != kHelper) continue;
      if (const auto* d = std::get_if<AssistDoneMsg>(&e->body); d && d->request_id == kRequest) {
        out.done.heard = true;
        out.done.success = d->success;
        out.done.has_doorway = d->has_doorway;
        out.done.doorway_a = d->doorway_a;
        out.done.doorway_b = d->doorway_b;
      }
    }
  };
  w.start_mission();
  w.run_for(0.5);
  const AssistRequestMsg req{kRequest, "closed door", p, {p.x + 0.75, p.y}, "open_door", kHelper};
  w.robot(kRequester).raw_link->publish(req);
  for (double until = w.time_s() + kJobLimitS; w.time_s() < until && !out.done.heard;) w.tick(pump);
  const auto* door = w.world().find_door("west_door");
  out.door_open = door && !door->blocks_passage();
  w.run_for(0.5);  // the done message reaches the teammates
  out.blocked_in_helper = blocked_doorway_cells(w.robot(kHelper).agent->map());
  out.blocked_in_teammate = blocked_doorway_cells(w.robot(1).agent->map());
  return out;
}

}  // namespace

// The first pull fails (a sticky latch) and the check's image sees no door:
// the sweep still sees the leaf across the doorway, so the job tries again
// instead of reporting a closed door opened.
TEST(DoorJobCheck, ClosedDoorTheImageMissedIsNotReportedOpened) {
  SecurityWorldOptions opt;
  opt.world.door.pulls_to_open = 2;
  opt.reasoner = [](int id, const hal::Clock& clock) -> std::unique_ptr<Reasoner> {
    std::unique_ptr<ImmediateAnswerer> a;
    if (id == kHelper)
      a = std::make_unique<BlindDoorCheck>(id + 1);
    else
      a = std::make_unique<BuiltinReasoner>(id + 1);
    return std::make_unique<LatencyReasoner>(std::move(a), clock, LatencyModel{0.5, {}, 0.0, 1});
  };
  BlindDoorCheck::blind_checks = 0;
  SecurityWorld w(opt);
  const auto r = run_job(w, {5.0, 3.0});
  ASSERT_TRUE(r.done.heard) << "no end of the job in " << kJobLimitS << " s";
  EXPECT_GE(BlindDoorCheck::blind_checks, 1) << "the job never checked the door";
  EXPECT_EQ(r.done.success, r.door_open)
      << (r.done.success ? "reported opened, but the door is still closed" : "reported failed, but the door is open");
  EXPECT_TRUE(r.door_open) << "the second pull should have opened the sticky door";
}

TEST_P(DoorJob, OpensTheDoorAndReportsOnlyWhatHappened) {
  SecurityWorld w;
  const auto r = run_job(w, GetParam().position);
  ASSERT_TRUE(r.done.heard) << "no end of the job in " << kJobLimitS << " s";
  // The report must say what the world did.
  EXPECT_EQ(r.done.success, r.door_open)
      << (r.done.success ? "reported opened, but the door is still closed" : "reported failed, but the door is open");
  EXPECT_TRUE(r.done.success) << "the door was not opened from the fix " << GetParam().name;
  if (!r.done.success) return;
  // The done message carries the opening the helper's LiDAR saw: on the
  // door's line, inside its jambs, wide enough to pass.
  ASSERT_TRUE(r.done.has_doorway);
  for (const hal::Vec2 e : {r.done.doorway_a, r.done.doorway_b}) {
    EXPECT_NEAR(e.x, 5.0, 0.2);
    EXPECT_GE(e.y, 2.5 - 0.15);
    EXPECT_LE(e.y, 3.5 + 0.15);
  }
  EXPECT_GE(std::hypot(r.done.doorway_b.x - r.done.doorway_a.x, r.done.doorway_b.y - r.done.doorway_a.y), 0.6);
  // And the doorway is open in the maps: the helper's, and a teammate's
  // that saw the leaf closed earlier (the leaf's high cells are never swept
  // again by a LiDAR standing close by).
  EXPECT_EQ(r.blocked_in_helper, 0) << "the opened doorway is still blocked in the helper's map";
  EXPECT_EQ(r.blocked_in_teammate, 0) << "the opened doorway is still blocked in a teammate's map";
}

INSTANTIATE_TEST_SUITE_P(RoughFixes, DoorJob,
                         ::testing::Values(Fix{"Centre", {5.0, 3.0}}, Fix{"SouthEnd", {5.0, 2.5}},
                                           Fix{"NorthEnd", {5.0, 3.5}}, Fix{"PastSouthEnd", {5.05, 2.4}},
                                           Fix{"OffThePlane", {5.3, 3.2}}),
                         [](const auto& info) { return std::string(info.param.name); });
