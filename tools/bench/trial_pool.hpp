#pragma once
// Runs trials in worker processes: one fork per trial, at most `jobs` at a
// time. The child runs the mission, writes report.json in its folder and
// exits; the parent reads it. A child that dies or outlives the wall-clock
// limit (killed) gives a failed record with failure_stage "crash" or
// "timeout", so the bench never hangs on one trial.
#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/bench/bench_plan.hpp"
#include "tools/runner/mission_runner.hpp"

namespace dvlc::tools {

struct PoolOptions {
  int jobs = 1;
  double trial_timeout_s = 300;
  RunOptions base;  // scenario, seed, policy and out_dir are set per trial
};

struct PoolProgress {
  size_t done = 0, total = 0, successes = 0;
  double elapsed_s = 0;
};

// Reports in the order of `trials`.
std::vector<nlohmann::json> run_trials(const std::vector<TrialSpec>& trials, const PoolOptions& opt,
                                       const std::function<void(const PoolProgress&)>& on_progress = {});

// The record of a trial that produced no report.
nlohmann::json failed_record(const TrialSpec& t, const std::string& stage, const std::string& detail);

}  // namespace dvlc::tools
