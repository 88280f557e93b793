#pragma once
// What a bench runs: seed ranges ("1-10,12"), scenario tokens (names, files,
// gen:KIND:A-B for generated buildings written to DIR/scenarios/KIND_SEED.yaml)
// and the trials scenarios x seeds x policies, in a fixed order.
#include <cstdint>
#include <string>
#include <vector>

namespace dvlc::tools {

struct BenchScenario {
  std::string label;  // unique, used in trial folder names
  std::string path;   // a scenario file
  std::string group;  // the table row: the name, or gen:KIND for generated ones
};

struct TrialSpec {
  BenchScenario scenario;
  uint64_t seed = 1;
  std::string policy;   // greedy | dvlc
  std::string out_dir;  // DIR/trials/<label>_<policy>_s<seed>
};

// "1-10", "3", "1-3,7": ascending order of writing; throws std::invalid_argument.
std::vector<uint64_t> parse_seed_list(const std::string& text);
// "gen:KIND" or "gen:KIND:SEEDS" (as parse_seed_list; 1 when none): the
// kind's name and the building numbers. Throws std::runtime_error naming an
// unknown kind.
struct GeneratedBuildings {
  std::string kind;
  std::vector<uint64_t> numbers;
};
GeneratedBuildings parse_generated(const std::string& token);
// Building `number` of the kind named (home, hospital, ruins) written to
// `path`; throws std::runtime_error.
void write_generated(const std::string& kind, uint64_t number, const std::string& path);
// Splits "a,b|c" at ',' and '|'.
std::vector<std::string> split_tokens(const std::string& text);
// Resolves names and files, generates gen:KIND:A-B into out_dir/scenarios.
// Throws std::runtime_error with a message naming the bad token.
std::vector<BenchScenario> expand_scenarios(const std::vector<std::string>& tokens, const std::string& out_dir);
std::vector<TrialSpec> plan_trials(const std::vector<BenchScenario>& scenarios, const std::vector<uint64_t>& seeds,
                                   const std::vector<std::string>& policies, const std::string& out_dir);

}  // namespace dvlc::tools
