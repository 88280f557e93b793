// The fault matrix's pieces (issue 9): the NAME[:ARG] parser, the table, the
// model fault wrapper, the sensor wrappers and the sticky door latch.
#include <gtest/gtest.h>

#include <cmath>

#include "hal/manual_clock.hpp"
#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/latency_reasoner.hpp"
#include "sim_hal/world/door_model.hpp"
#include "tools/faults/fault_matrix.hpp"
#include "tools/runner/black_camera.hpp"
#include "tools/runner/dropout_lidar.hpp"
#include "tools/runner/fault_plan.hpp"
#include "tools/runner/vlm_fault_reasoner.hpp"

using namespace dvlc;
using namespace dvlc::tools;
using nlohmann::json;

TEST(FaultPlan, ParsesEveryForm) {
  std::string err;
  auto f = parse_fault("loss:0.3", &err);
  ASSERT_TRUE(f) << err;
  EXPECT_EQ(f->kind, FaultKind::Loss);
  EXPECT_DOUBLE_EQ(f->probability, 0.3);
  f = parse_fault("drop:0.25", &err);
  ASSERT_TRUE(f) << err;
  EXPECT_EQ(f->kind, FaultKind::Drop);
  EXPECT_EQ(f->name(), "drop");
  EXPECT_DOUBLE_EQ(f->probability, 0.25);
  EXPECT_FALSE(parse_fault("drop", &err)) << "drop needs a probability";

  f = parse_fault("restart:2@55+12", &err);
  ASSERT_TRUE(f) << err;
  EXPECT_EQ(f->kind, FaultKind::Restart);
  EXPECT_EQ(f->robot, 2);
  EXPECT_DOUBLE_EQ(f->strike_s(), 55);
  EXPECT_DOUBLE_EQ(f->seconds, 12);

  f = parse_fault("lidar_dropout:5@30/2", &err);
  ASSERT_TRUE(f) << err;
  EXPECT_EQ(f->robot, 2);
  EXPECT_DOUBLE_EQ(f->seconds, 5);
  EXPECT_DOUBLE_EQ(f->strike_s(), 30);

  f = parse_fault("can_bus_off@70", &err);
  ASSERT_TRUE(f) << err;
  EXPECT_EQ(f->kind, FaultKind::CanBusOff);
  EXPECT_DOUBLE_EQ(f->strike_s(), 70);

  f = parse_fault("door_retry", &err);
  ASSERT_TRUE(f) << err;
  EXPECT_EQ(f->count, 2);
  f = parse_fault("kill:1", &err);
  ASSERT_TRUE(f) << err;
  EXPECT_GT(f->strike_s(), 0);
  for (const auto& spec : default_fault_matrix()) EXPECT_TRUE(parse_fault(spec, &err)) << spec << ": " << err;
}

TEST(FaultPlan, RejectsBadForms) {
  std::string err;
  EXPECT_FALSE(parse_fault("lose:0.3", &err));
  EXPECT_NE(err.find("unknown fault name 'lose'"), std::string::npos) << err;
  EXPECT_FALSE(parse_fault("loss:1.5", &err));
  EXPECT_NE(err.find("probability"), std::string::npos) << err;
  EXPECT_FALSE(parse_fault("loss", &err));
  EXPECT_FALSE(parse_fault("vlm_outage:abc", &err));
  EXPECT_FALSE(parse_fault("kill:1+5", &err));  // downtime only for restart
  EXPECT_FALSE(parse_fault("can_bus_off:3", &err));
  EXPECT_FALSE(parse_fault("door_retry:0", &err));
}

TEST(FaultTable, RatesTimesAgainstReferenceAndChecks) {
  auto report = [](bool ok, double t, json fault) {
    return json{{"success", ok}, {"seed", 1}, {"completion_time_s", ok ? json(t) : json()},
                {"failure_stage", ok ? json() : json("missed_target")}, {"fault", fault}};
  };
  json kill_ok = {{"detect_s", 2.0}, {"checks", {{"marked_lost_within_3s", true}}}, {"lost", json::array()}};
  json kill_bad = {{"detect_s", 4.0}, {"checks", {{"marked_lost_within_3s", false}}},
                   {"lost", {"robot 2 accepted open_door at 50 s and the door never opened"}}};
  const auto t = fault_table({"none", "kill:1"}, {{report(true, 100, json::object()), report(true, 120, json::object())},
                                                   {report(true, 132, kill_ok), report(false, 0, kill_bad)}});
  EXPECT_DOUBLE_EQ(t["reference_completion_time_s"].get<double>(), 110);
  const auto& k = t["rows"][1];
  EXPECT_EQ(k["trials"], 2);
  EXPECT_EQ(k["successes"], 1);
  EXPECT_DOUBLE_EQ(k["success_rate"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(k["completion_time_s"].get<double>(), 132);
  EXPECT_DOUBLE_EQ(k["vs_reference"].get<double>(), 1.2);
  EXPECT_DOUBLE_EQ(k["detect_s"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(k["detect_max_s"].get<double>(), 4.0);
  EXPECT_EQ(k["checks"]["marked_lost_within_3s"], "1/2");
  ASSERT_EQ(k["lost"].size(), 1u);
  const std::string md = fault_table_markdown(t);
  EXPECT_NE(md.find("| `kill:1` | 2 | 1/2 | 132.0 | 1.2x | 3.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("door never opened"), std::string::npos);
}

namespace {
onboard::ReasonerRequest termination_request() {
  onboard::ReasonerRequest r;
  r.type = onboard::PromptType::Termination;
  r.user = json{{"overall_task", "find the clock"}};
  return r;
}
std::unique_ptr<onboard::Reasoner> fast_model(const hal::Clock& clock) {
  onboard::LatencyModel lm;
  lm.mean_s = 1.0;
  lm.jitter = 0;
  return std::make_unique<onboard::LatencyReasoner>(std::make_unique<onboard::BuiltinReasoner>(1), clock, lm);
}
}  // namespace

TEST(VlmFaultReasoner, OutageFailsFastThenTheModelAnswersAgain) {
  hal::ManualClock clock;
  VlmFaultConfig c;
  c.outage_from_s = 10;
  c.outage_to_s = 20;
  c.connect_s = 0.5;
  VlmFaultReasoner r(fast_model(clock), clock, c);
  auto ask = [&](double at) {
    clock.set(hal::Time(hal::from_seconds(at)));
    const auto t = r.submit(termination_request());
    for (int i = 0; i < 100; ++i) {
      clock.advance(hal::from_seconds(0.1));
      if (auto rep = r.poll(t)) return *rep;
    }
    ADD_FAILURE() << "no reply";
    return onboard::ReasonerReply{};
  };
  EXPECT_TRUE(ask(1).ok);
  const auto during = ask(12);
  EXPECT_FALSE(during.ok);
  EXPECT_NE(during.error.find("unreachable"), std::string::npos);
  EXPECT_NEAR(r.fault_stats().first_failure_s, 12.5, 0.11);
  EXPECT_TRUE(ask(25).ok);
  EXPECT_EQ(r.fault_stats().unreachable, 1u);
  ASSERT_EQ(r.fault_stats().answered_s.size(), 2u);
  EXPECT_GE(r.fault_stats().answered_s[1], 25.0);
}

TEST(VlmFaultReasoner, MalformedAndTimeoutRatesAreDeterministic) {
  auto run = [](double malformed, double timeout, uint64_t seed) {
    hal::ManualClock clock;
    VlmFaultConfig c;
    c.malformed = malformed;
    c.timeout = timeout;
    c.timeout_s = 3;
    c.seed = seed;
    VlmFaultReasoner r(fast_model(clock), clock, c);
    int bad = 0, failed = 0;
    for (int i = 0; i < 400; ++i) {
      const auto t = r.submit(termination_request());
      std::optional<onboard::ReasonerReply> rep;
      while (!(rep = r.poll(t))) clock.advance(hal::from_seconds(0.5));
      if (!rep->ok) ++failed;
      else if (rep->reply.is_string()) ++bad;
    }
    return std::pair{bad, failed};
  };
  const auto a = run(0.2, 0.1, 5);
  EXPECT_EQ(a, run(0.2, 0.1, 5));
  EXPECT_NEAR(a.second / 400.0, 0.1, 0.05);
  EXPECT_NEAR(a.first / 360.0, 0.2, 0.06);
  EXPECT_EQ(run(0, 0, 5), (std::pair{0, 0}));
}

namespace {
struct FakeLidar final : hal::Lidar {
  std::optional<hal::LidarScan> poll() override { return hal::LidarScan{}; }
  double max_range() const override { return 30; }
  double mount_height() const override { return 0.4; }
};
struct FakeCamera final : hal::Camera {
  hal::CameraInfo i;
  const hal::CameraInfo& info() const override { return i; }
  std::optional<hal::Image> latest() override {
    hal::Image img;
    img.width = 4;
    img.height = 2;
    img.rgb.assign(24, 200);
    return img;
  }
};
}  // namespace

TEST(SensorFaults, LidarSilentOnlyInItsWindowAndCameraBlack) {
  hal::ManualClock clock;
  FakeLidar inner;
  DropoutLidar l(inner, clock, 5, 10);
  int got = 0;
  for (int i = 0; i < 150; ++i) {
    clock.set(hal::Time(hal::from_seconds(i * 0.1)));
    got += l.poll().has_value();
  }
  EXPECT_EQ(l.dropped(), 50u);
  EXPECT_EQ(got, 100);
  EXPECT_DOUBLE_EQ(l.mount_height(), 0.4);

  FakeCamera cam;
  BlackCamera b(cam);
  const auto img = b.latest();
  ASSERT_TRUE(img);
  EXPECT_EQ(img->width, 4);
  for (auto v : img->rgb) EXPECT_EQ(v, 0);
}

TEST(DoorRetry, FirstPullFailsSecondOpens) {
  sim::Door d;
  d.id = "d";
  d.a = {0, 0};
  d.b = {1, 0};
  sim::DoorParams p;
  p.pulls_to_open = 2;
  sim::DoorModel door(d, 0, p);
  auto pull = [&] {
    const auto h = door.handle_point(1);
    door.observe_end_effector(2, {h.x, h.y, h.z});  // grasp
    bool opened = false;
    for (int k = 1; k <= 30 && !opened; ++k)
      opened = door.observe_end_effector(2, {h.x + door.normal().x * 0.01 * k, h.y + door.normal().y * 0.01 * k, h.z});
    return opened;
  };
  EXPECT_FALSE(pull());
  EXPECT_EQ(door.failed_pulls(), 1);
  EXPECT_EQ(door.phase(), sim::DoorPhase::Closed);
  EXPECT_TRUE(pull());
  EXPECT_EQ(door.phase(), sim::DoorPhase::Opening);
}
