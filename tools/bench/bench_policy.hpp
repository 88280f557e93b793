#pragma once
// The policies a bench compares, by name: the paper's two (greedy, dvlc) and
// the ablation rows (dvlc with one switch of onboard::Ablations turned on).
//   greedy          geometric greedy baseline (same stack, highest expected coverage)
//   dvlc            the method
//   dvlc-nocap      dvlc without capability awareness
//   dvlc-textonly   dvlc without images (decisions from text only)
#include <optional>
#include <string>
#include <vector>

#include "onboard/agent/agent_config.hpp"

namespace dvlc::tools {

struct BenchPolicy {
  std::string name;
  onboard::Policy policy = onboard::Policy::Dvlc;
  onboard::Ablations ablations;
};

// nullopt for a name that is not one of bench_policy_names().
std::optional<BenchPolicy> parse_bench_policy(const std::string& name);
const std::vector<std::string>& bench_policy_names();
// The ablation rows `--ablations` adds (those not already listed).
std::vector<std::string> with_ablations(std::vector<std::string> policies);

}  // namespace dvlc::tools
