#include <gtest/gtest.h>

#include <filesystem>

#include "tools/bench/bench_plan.hpp"

using namespace dvlc::tools;

TEST(BenchPlan, SeedLists) {
  EXPECT_EQ(parse_seed_list("1-3"), (std::vector<uint64_t>{1, 2, 3}));
  EXPECT_EQ(parse_seed_list("5,1-2"), (std::vector<uint64_t>{5, 1, 2}));
  EXPECT_THROW(parse_seed_list("a-b"), std::invalid_argument);
  EXPECT_THROW(parse_seed_list("3-1"), std::invalid_argument);
  EXPECT_THROW(parse_seed_list(""), std::invalid_argument);
}

TEST(BenchPlan, TokensSplitAtCommaAndBar) {
  EXPECT_EQ(split_tokens("home,hospital|gen:ruins:1-2"), (std::vector<std::string>{"home", "hospital", "gen:ruins:1-2"}));
}

TEST(BenchPlan, GeneratedScenariosAreWrittenAndGroupedByKind) {
  const auto dir = std::filesystem::temp_directory_path() / "dvlc_bench_plan_test";
  std::filesystem::remove_all(dir);
  const auto sc = expand_scenarios({"gen:home:1-2", "home"}, dir.string());
  ASSERT_EQ(sc.size(), 3u);
  EXPECT_EQ(sc[0].label, "home_1");
  EXPECT_EQ(sc[0].group, "gen:home");
  EXPECT_TRUE(std::filesystem::exists(dir / "scenarios" / "home_1.yaml"));
  EXPECT_EQ(sc[2].group, "home");
  const auto trials = plan_trials(sc, {1, 2}, {"greedy", "dvlc"}, dir.string());
  EXPECT_EQ(trials.size(), 12u);
  EXPECT_EQ(trials[0].out_dir, (dir / "trials" / "home_1_greedy_s1").string());
  EXPECT_THROW(expand_scenarios({"no_such_scenario"}, dir.string()), std::runtime_error);
  EXPECT_THROW(expand_scenarios({"gen:castle:1"}, dir.string()), std::runtime_error);
  std::filesystem::remove_all(dir);
}
