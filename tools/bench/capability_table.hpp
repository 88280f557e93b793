#pragma once
// The paper's Table 3 (capability diagnostics): each capability task
// (config/scenarios/capability/: appearance-based grasping, relation-based
// grasping, clock reading) run with full D-VLC, without capability awareness
// and with text-only reasoning, and a table of which method succeeds at which
// task. `dvlc bench --capability --out DIR` prints it and writes
// DIR/capability.{json,md} and every trial's report under DIR/trials/.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/runner/mission_runner.hpp"

namespace dvlc::tools {

struct CapabilityMethod {
  std::string name;  // dvlc | no-capability | text-only
  onboard::Ablations ablations;
};
// Full D-VLC, without capability awareness, text-only: the rows of the table.
std::vector<CapabilityMethod> capability_methods();

// The shipped capability tasks, as files (empty when they cannot be found).
std::vector<std::string> default_capability_tasks();

struct CapabilityOptions {
  std::vector<std::string> tasks;  // scenario files or names; empty = the shipped three
  std::vector<uint64_t> seeds{1};
  std::string out_dir;
  int jobs = 2;                    // trials in parallel (worker processes)
  RunOptions base;                 // reasoner, budget, ...
};

struct CapabilityCell {
  std::string task, method;
  int trials = 0, successes = 0;
  std::vector<std::string> failure_stages;  // one per failed trial
};

// Cells from trial reports (report.json records with scenario, success,
// failure_stage and an "ablation" field naming the method).
std::vector<CapabilityCell> capability_cells(const std::vector<nlohmann::json>& reports,
                                             const std::vector<std::string>& task_order);
// Rows: methods; columns: tasks; a cell is a check mark when every trial
// succeeded, a cross when none did, "k/n" otherwise.
std::string capability_table_text(const std::vector<CapabilityCell>& cells);
std::string capability_table_markdown(const std::vector<CapabilityCell>& cells);

// Runs every task x method x seed; returns the process exit code.
int run_capability_table(const CapabilityOptions& opt);

}  // namespace dvlc::tools
