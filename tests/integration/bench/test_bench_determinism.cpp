// A tiny bench twice (one small hand-made scenario, 2 seeds, both policies,
// 2 workers): the same table both times, and a record per trial with its
// lower bound.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tools/bench/bench_runner.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
const char* kScenario = R"(name: tiny
size: [10.0, 6.0]
walls:
  - [[0,0],[10,0],[10,6],[0,6],[0,0]]
  - [[6,0],[6,2.5]]
  - [[6,3.5],[6,6]]
rooms:
  - {name: hall, type: Living Room, polygon: [[0,0],[6,0],[6,6],[0,6]]}
  - {name: den, type: Bedroom, polygon: [[6,0],[10,0],[10,6],[6,6]]}
objects:
  - {name: clock, class: clock, position: [8.5, 4.5], size: [0.4, 0.1], height: 1.8}
robots:
  - {id: 0, start: [1.5, 1.5, 0.0]}
  - {id: 1, start: [2.5, 1.5, 0.0]}
  - {id: 2, start: [2.0, 2.5, 0.0]}
mission:
  instruction: "Find the clock."
  success:
    objects: [clock]
  budget_s: 60
)";

json run(const fs::path& scenario, const fs::path& out) {
  dvlc::tools::BenchOptions o;
  o.scenarios = scenario.string();
  o.seeds = "1-2";
  o.policies = "greedy,dvlc";
  o.out_dir = out.string();
  o.jobs = 2;
  o.trial_timeout_s = 240;
  o.base.budget_s = 60;
  o.base.pictures = false;
  o.progress = false;
  EXPECT_EQ(dvlc::tools::run_bench(o), 0);
  std::ifstream in(out / "results.json");
  return json::parse(in);
}
}  // namespace

TEST(BenchDeterminism, SameCommandSameTable) {
  const fs::path dir = fs::temp_directory_path() / "dvlc_bench_determinism";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "tiny.yaml") << kScenario;
  const json a = run(dir / "tiny.yaml", dir / "a");
  const json b = run(dir / "tiny.yaml", dir / "b");
  ASSERT_EQ(a["trials"].size(), 4u);
  for (const auto& t : a["trials"]) {
    EXPECT_TRUE(t.contains("lower_bound_s"));
    EXPECT_TRUE(t["lower_bound_s"].is_number()) << t.dump();
  }
  EXPECT_EQ(a["table"], b["table"]) << a["table"].dump(1) << "\n" << b["table"].dump(1);
  EXPECT_TRUE(fs::exists(dir / "a" / "results.csv"));
  EXPECT_TRUE(fs::exists(dir / "a" / "results.md"));
  EXPECT_TRUE(fs::exists(dir / "a" / "plot_completion_time.svg"));
  EXPECT_TRUE(fs::exists(dir / "a" / "plot_completion_time.png"));
  fs::remove_all(dir);
}
