// Worker processes: a trial that fails or outlives its wall-clock limit is a
// failed record with failure_stage "crash" or "timeout"; the pool goes on.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "tools/bench/trial_pool.hpp"

using namespace dvlc::tools;
namespace fs = std::filesystem;

TEST(TrialPool, CrashAndTimeoutAreRecordedNotHung) {
  const fs::path dir = fs::temp_directory_path() / "dvlc_trial_pool_test";
  fs::remove_all(dir);
  BenchScenario missing{"missing", (dir / "no_such.yaml").string(), "missing"};
  BenchScenario home{"home", "home", "home"};  // resolved by name in the child
  const std::vector<TrialSpec> trials = {{missing, 1, "dvlc", (dir / "a").string()},
                                         {home, 1, "greedy", (dir / "b").string()}};
  PoolOptions opt;
  opt.jobs = 2;
  // Long enough for the missing file's crash to be seen on a loaded machine
  // (CI's fresh clone: start-up alone took over a second), short against
  // the home mission on one thread (over 6 s of wall time).
  opt.trial_timeout_s = 3.0;
  opt.base.pictures = false;
  opt.base.threads = 1;
  size_t last_done = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const auto out = run_trials(trials, opt, [&](const PoolProgress& p) { last_done = p.done; });
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0]["failure_stage"], "crash");
  EXPECT_FALSE(out[0]["success"].get<bool>());
  EXPECT_EQ(out[1]["failure_stage"], "timeout");
  EXPECT_EQ(out[1]["policy"], "greedy");
  EXPECT_EQ(last_done, 2u);
  EXPECT_LT(took, 30.0);
  fs::remove_all(dir);
}
