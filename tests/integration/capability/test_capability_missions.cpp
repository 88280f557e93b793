// The paper's capability tasks (Table 3) as missions: full D-VLC solves all
// three from camera pixels; without capability awareness nobody able is asked
// to pick; text-only reasoning (detections as text) cannot read a clock.
#include <gtest/gtest.h>

#include <string>

#include "tools/bench/capability_table.hpp"
#include "tools/runner/mission_runner.hpp"

using namespace dvlc;

namespace {

tools::Report run(const std::string& task, onboard::Ablations ablations = {}) {
  tools::RunOptions o;
  o.scenario = "config/scenarios/capability/" + task + ".yaml";
  o.seed = 1;
  o.ablations = ablations;
  o.pictures = false;
  o.progress = false;
  return tools::run_mission(o);
}

}  // namespace

class CapabilityTask : public ::testing::TestWithParam<const char*> {};

TEST_P(CapabilityTask, FullDvlcSucceeds) {
  const auto r = run(GetParam());
  EXPECT_TRUE(r["success"].get<bool>()) << GetParam() << ": missing " << r["missing"].dump() << ", failure "
                                        << r["failure_stage"].dump();
  EXPECT_LT(r["completion_time_s"].is_number() ? r["completion_time_s"].get<double>() : 1e9, r["budget_s"].get<double>());
}

INSTANTIATE_TEST_SUITE_P(Tasks, CapabilityTask, ::testing::Values("appearance_grasp", "relation_grasp", "clock_reading"));

namespace {
int pick_requests(const tools::Report& r) {
  int n = 0;
  for (const auto& e : r["timeline"]) n += e["event"] == "assist_request" && e["detail"] == "pick_up";
  return n;
}
}  // namespace

// Without capability awareness a drone that grounds the object never asks
// the manipulator; the grasp happens only if the manipulator grounds it
// itself (so success is not asserted either way: it depends on who sees it).
TEST(CapabilityAblation, WithoutCapabilityAwarenessNobodyIsAskedToPick) {
  onboard::Ablations a;
  a.no_capability_awareness = true;
  EXPECT_EQ(pick_requests(run("relation_grasp", a)), 0);
  EXPECT_GT(pick_requests(run("relation_grasp")), 0);
}

TEST(CapabilityAblation, TextOnlyCannotReadTheClock) {
  onboard::Ablations a;
  a.text_only = true;
  const auto r = run("clock_reading", a);
  EXPECT_FALSE(r["success"].get<bool>());
}

TEST(CapabilityTable, CellsAndMarks) {
  std::vector<nlohmann::json> reports = {
      {{"scenario", "clock_reading"}, {"ablation", "dvlc"}, {"success", true}, {"failure_stage", nullptr}},
      {{"scenario", "clock_reading"}, {"ablation", "text-only"}, {"success", false}, {"failure_stage", "missed_target"}},
  };
  const auto cells = tools::capability_cells(reports, {"clock_reading"});
  const std::string md = tools::capability_table_markdown(cells);
  EXPECT_NE(md.find("| dvlc | ✓ |"), std::string::npos) << md;
  EXPECT_NE(md.find("| text-only | × (missed_target) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| no-capability | - |"), std::string::npos) << md;
}
