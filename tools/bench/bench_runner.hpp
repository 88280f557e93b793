#pragma once
// `dvlc bench` end to end: plan, lower bounds, trials in worker processes,
// the table, and DIR/results.{json,csv,md}.
#include <string>
#include <vector>

#include "tools/bench/trial_pool.hpp"

namespace dvlc::tools {

struct BenchOptions {
  std::string scenarios = "home,hospital,ruins";
  std::string seeds = "1-10";
  std::string policies = "greedy,dvlc";  // names of bench_policy.hpp
  bool ablations = false;                 // add the dvlc-nocap and dvlc-textonly rows
  std::string out_dir;
  int jobs = 0;                  // 0 = number of cores
  double trial_timeout_s = 300;  // wall clock per trial
  RunOptions base;               // budget, reasoner, pictures, ablations
  bool progress = true;
};

// Returns the process exit code; prints the table on stdout.
int run_bench(const BenchOptions& opt);

}  // namespace dvlc::tools
