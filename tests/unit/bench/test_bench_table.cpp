#include <gtest/gtest.h>

#include "tools/bench/bench_table.hpp"

using namespace dvlc::tools;
using nlohmann::json;

namespace {
json trial(const std::string& policy, bool ok, double ct, int steps, const char* stage = nullptr) {
  json t = {{"group", "home"}, {"scenario", "home"}, {"policy", policy}, {"success", ok},
            {"completion_time_s", ok ? json(ct) : json()}, {"total_steps", steps},
            {"steps", {{"0", steps / 2}, {"1", steps - steps / 2}}}, {"lower_bound_s", 50.0},
            {"failure_stage", stage ? json(stage) : json()}, {"bytes_sent", {{"0", 2000}, {"1", 4000}}},
            {"vlm_calls", {{"0", 10}, {"1", 20}}}, {"reasoning_time_s", {{"0", 20.0}, {"1", 40.0}}},
            {"decision_cycle_ms", {{"p50", 1.0}, {"p99", 3.0}}}, {"wall_time_s", 1.5}};
  return t;
}
}  // namespace

TEST(BenchTable, AggregatesAndReductions) {
  const std::vector<json> trials = {trial("greedy", true, 200, 20), trial("greedy", false, 0, 30, "missed_target"),
                                    trial("dvlc", true, 100, 10), trial("dvlc", true, 150, 12)};
  const json t = aggregate_table(trials);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0]["policy"], "greedy");
  EXPECT_DOUBLE_EQ(t[0]["sr_pct"].get<double>(), 50.0);
  EXPECT_EQ(t[0]["failures"]["missed_target"], 1);
  EXPECT_DOUBLE_EQ(t[1]["sr_pct"].get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(t[1]["ct_mean_s"].get<double>(), 125.0);
  EXPECT_NEAR(t[1]["ct_std_s"].get<double>(), 35.4, 0.05);
  EXPECT_NEAR(t[1]["dct_pct"].get<double>(), 37.5, 0.05);      // (200 - 125) / 200
  EXPECT_NEAR(t[1]["dsteps_pct"].get<double>(), 45.0, 0.05);   // (20 - 11) / 20
  EXPECT_NEAR(t[1]["ct_over_lb"].get<double>(), 2.5, 0.005);   // (2 + 3) / 2
  EXPECT_NEAR(t[1]["kbytes_sent_per_robot"].get<double>(), 3.0, 1e-9);
  EXPECT_NEAR(t[1]["vlm_calls_per_robot"].get<double>(), 15.0, 1e-9);
  EXPECT_TRUE(t[0]["dct_pct"].is_null());
  const std::string text = format_table_text(t);
  EXPECT_NE(text.find("125.0+-35.4"), std::string::npos) << text;
  EXPECT_NE(format_table_csv(t).find("SR%"), std::string::npos);
  EXPECT_NE(format_table_markdown(t, aggregate_timing(trials)).find("| home |"), std::string::npos);
}
