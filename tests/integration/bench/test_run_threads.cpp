// `dvlc run` ticks the robots on several threads (RunOptions::threads); the
// report must not depend on how many: the home mission with 1, 2 and 3
// threads gives the same report, apart from what is measured on the
// machine (wall time, speed, decision-cycle compute time) and the name of
// the in-memory CAN bus.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tools/runner/mission_runner.hpp"

using nlohmann::json;

namespace {

json run(int threads) {
  dvlc::tools::RunOptions o;
  o.scenario = "home";
  o.seed = 1;
  o.pictures = false;
  o.progress = false;
  o.threads = threads;
  json r = dvlc::tools::run_mission(o);
  for (const char* measured : {"wall_time_s", "speedup", "decision_cycle_ms"}) r.erase(measured);
  // The in-memory CAN bus's name counts the runs of the process.
  for (auto& [id, can] : r["can"].items()) can.erase("bus");
  return r;
}

}  // namespace

TEST(RunThreads, SameReportOnOneTwoAndThreeThreads) {
  const json one = run(1);
  ASSERT_TRUE(one.value("success", false)) << one.dump(1).substr(0, 3000);
  ASSERT_FALSE(one["timeline"].empty());
  for (int threads : {2, 3}) {
    const json many = run(threads);
    EXPECT_EQ(one["completion_time_s"], many["completion_time_s"]) << threads << " threads";
    EXPECT_EQ(one["steps"], many["steps"]) << threads << " threads";
    EXPECT_EQ(one["timeline"], many["timeline"]) << threads << " threads";
    EXPECT_EQ(one, many) << threads << " threads: the reports differ";
  }
}
