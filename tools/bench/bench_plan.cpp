#include "tools/bench/bench_plan.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <set>
#include <stdexcept>

#include "sim_hal/world/scenario_loader.hpp"
#include "sim_hal/world/scenario_writer.hpp"
#include "sim_hal/world/world_generator.hpp"

namespace dvlc::tools {

namespace fs = std::filesystem;

namespace {
uint64_t parse_u64(const std::string& s, const std::string& whole) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument(fmt::format("'{}' is not a seed list like 1-10 or 1,3,5", whole));
  return std::stoull(s);
}
}  // namespace

std::vector<std::string> split_tokens(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (c == ',' || c == '|') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

std::vector<uint64_t> parse_seed_list(const std::string& text) {
  std::vector<uint64_t> out;
  for (const auto& tok : split_tokens(text)) {
    const auto dash = tok.find('-');
    if (dash == std::string::npos) {
      out.push_back(parse_u64(tok, text));
      continue;
    }
    const uint64_t a = parse_u64(tok.substr(0, dash), text), b = parse_u64(tok.substr(dash + 1), text);
    if (b < a || b - a > 100000) throw std::invalid_argument(fmt::format("bad seed range '{}'", tok));
    for (uint64_t s = a; s <= b; ++s) out.push_back(s);
  }
  if (out.empty()) throw std::invalid_argument("empty seed list");
  return out;
}

GeneratedBuildings parse_generated(const std::string& token) {
  const auto second = token.find(':', 4);
  GeneratedBuildings g;
  g.kind = token.substr(4, second == std::string::npos ? std::string::npos : second - 4);
  if (!sim::parse_world_kind(g.kind))
    throw std::runtime_error(fmt::format("{}: unknown building kind '{}' (home, hospital, ruins)", token, g.kind));
  g.numbers = parse_seed_list(second == std::string::npos ? "1" : token.substr(second + 1));
  return g;
}

void write_generated(const std::string& kind, uint64_t number, const std::string& path) {
  const auto k = sim::parse_world_kind(kind);
  if (!k) throw std::runtime_error(fmt::format("unknown building kind '{}' (home, hospital, ruins)", kind));
  std::string why;
  if (!sim::write_scenario_file(sim::generate_scenario(*k, number), path, &why))
    throw std::runtime_error(fmt::format("{}: {}", path, why));
}

std::vector<BenchScenario> expand_scenarios(const std::vector<std::string>& tokens, const std::string& out_dir) {
  std::vector<BenchScenario> out;
  std::set<std::string> labels;
  auto add = [&](BenchScenario b) {
    std::string l = b.label;
    for (int n = 2; labels.count(l); ++n) l = fmt::format("{}_{}", b.label, n);
    b.label = l;
    labels.insert(l);
    out.push_back(std::move(b));
  };
  for (const auto& tok : tokens) {
    if (tok.rfind("gen:", 0) == 0) {
      const GeneratedBuildings gen = parse_generated(tok);
      const fs::path dir = fs::path(out_dir) / "scenarios";
      fs::create_directories(dir);
      for (uint64_t seed : gen.numbers) {
        const std::string label = fmt::format("{}_{}", gen.kind, seed);
        const std::string path = (dir / (label + ".yaml")).string();
        write_generated(gen.kind, seed, path);
        add({label, path, "gen:" + gen.kind});
      }
      continue;
    }
    const auto path = sim::resolve_scenario(tok);
    if (!path) throw std::runtime_error(fmt::format("scenario '{}' is neither a file nor a name in config/scenarios", tok));
    const auto lr = sim::load_scenario_file(*path);
    if (!lr.ok()) throw std::runtime_error(lr.error_text());
    std::string label = lr.scenario.name.empty() ? fs::path(*path).stem().string() : lr.scenario.name;
    for (auto& c : label)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
    add({label, *path, label});
  }
  return out;
}

std::vector<TrialSpec> plan_trials(const std::vector<BenchScenario>& scenarios, const std::vector<uint64_t>& seeds,
                                   const std::vector<std::string>& policies, const std::string& out_dir) {
  std::vector<TrialSpec> out;
  for (const auto& sc : scenarios)
    for (const auto& p : policies)
      for (uint64_t seed : seeds)
        out.push_back({sc, seed, p, (fs::path(out_dir) / "trials" / fmt::format("{}_{}_s{}", sc.label, p, seed)).string()});
  return out;
}

}  // namespace dvlc::tools
