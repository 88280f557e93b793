#include "tools/bench/bench_policy.hpp"

#include <algorithm>

namespace dvlc::tools {

const std::vector<std::string>& bench_policy_names() {
  static const std::vector<std::string> names = {"greedy", "dvlc", "dvlc-nocap", "dvlc-textonly"};
  return names;
}

std::optional<BenchPolicy> parse_bench_policy(const std::string& name) {
  BenchPolicy p;
  p.name = name;
  if (name == "greedy") {
    p.policy = onboard::Policy::Greedy;
  } else if (name == "dvlc") {
  } else if (name == "dvlc-nocap") {
    p.ablations.no_capability_awareness = true;
  } else if (name == "dvlc-textonly") {
    p.ablations.text_only = true;
  } else {
    return std::nullopt;
  }
  return p;
}

std::vector<std::string> with_ablations(std::vector<std::string> policies) {
  for (const char* a : {"dvlc-nocap", "dvlc-textonly"})
    if (std::find(policies.begin(), policies.end(), a) == policies.end()) policies.emplace_back(a);
  return policies;
}

}  // namespace dvlc::tools
