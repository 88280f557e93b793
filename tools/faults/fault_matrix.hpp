#pragma once
// `dvlc faults` (issue 9): every fault of the matrix x seeds, one mission
// each in worker processes (the bench's pool), against the fault-free run;
// DIR/faults.json and DIR/faults.md, one row per fault: trials, success rate,
// completion time against the reference, time to detect, the behaviour
// checks and anything the team left undone.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/runner/mission_runner.hpp"

namespace dvlc::tools {

struct FaultMatrixOptions {
  std::string scenario = "home";
  std::string seeds = "1-3";
  std::vector<std::string> faults;  // empty: default_fault_matrix()
  std::string out_dir;
  int jobs = 0;                     // 0: number of cores
  double trial_timeout_s = 900;     // wall clock per trial
  RunOptions base;
  bool progress = true;
};

// Returns the exit code (0 when every mission ran, whatever its outcome).
int run_fault_matrix(const FaultMatrixOptions& opt);

// One row per fault from the trial reports (each with its "fault" section;
// the fault-free ones have spec "none"). Pure; tested.
nlohmann::json fault_table(const std::vector<std::string>& faults, const std::vector<std::vector<nlohmann::json>>& reports);
std::string fault_table_markdown(const nlohmann::json& table);

}  // namespace dvlc::tools
