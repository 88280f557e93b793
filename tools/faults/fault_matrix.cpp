#include "tools/faults/fault_matrix.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include "tools/bench/bench_plan.hpp"
#include "tools/bench/trial_pool.hpp"
#include "tools/runner/fault_plan.hpp"
#include "sim_hal/world/scenario_loader.hpp"

namespace dvlc::tools {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr size_t kLostShown = 3;  // distinct lost items named in the Markdown row

double r1(double v) { return std::round(v * 10) / 10; }

std::string folder_name(const std::string& spec) {
  std::string s;
  for (char c : spec) s += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' ? c : '_';
  return s;
}

std::string cell(const json& v, const char* unit = "") {
  if (v.is_null()) return "-";
  if (v.is_number_float()) return fmt::format("{:.1f}{}", v.get<double>(), unit);
  return v.dump() + unit;
}

}  // namespace

json fault_table(const std::vector<std::string>& faults, const std::vector<std::vector<json>>& reports) {
  // The reference: the fault-free row's mean completion time.
  std::optional<double> reference;
  for (size_t i = 0; i < faults.size(); ++i) {
    if (faults[i] != "none") continue;
    double sum = 0;
    int n = 0;
    for (const auto& r : reports[i])
      if (r.value("success", false) && r["completion_time_s"].is_number()) {
        sum += r["completion_time_s"].get<double>();
        ++n;
      }
    if (n) reference = sum / n;
  }
  json rows = json::array();
  for (size_t i = 0; i < faults.size(); ++i) {
    const auto& rs = reports[i];
    json row;
    row["fault"] = faults[i];
    std::string err;
    const auto plan = parse_fault(faults[i], &err);
    row["expected"] = plan ? expected_behaviour(*plan) : err;
    row["trials"] = rs.size();
    int ok = 0, n_time = 0, n_detect = 0;
    double time = 0, detect = 0, detect_max = 0;
    std::map<std::string, std::pair<int, int>> checks;  // name -> passed, trials
    std::set<std::string> lost;
    std::vector<std::string> notes;
    json seeds = json::array();
    for (const auto& r : rs) {
      const bool success = r.value("success", false);
      ok += success;
      if (success && r["completion_time_s"].is_number()) {
        time += r["completion_time_s"].get<double>();
        ++n_time;
      }
      const json f = r.value("fault", json::object());
      if (f.contains("detect_s") && f["detect_s"].is_number()) {
        detect += f["detect_s"].get<double>();
        detect_max = std::max(detect_max, f["detect_s"].get<double>());
        ++n_detect;
      }
      const json fchecks = f.value("checks", json::object());  // items() of a temporary would dangle
      for (const auto& [name, v] : fchecks.items()) {
        auto& c = checks[name];
        c.first += v.get<bool>();
        ++c.second;
      }
      for (const auto& l : f.value("lost", json::array())) lost.insert(l.get<std::string>());
      if (f.contains("not_injected")) notes.push_back(f["not_injected"].get<std::string>());
      if (f.contains("detected_by")) notes.push_back(f["detected_by"].get<std::string>());
      if (!r["failure_stage"].is_null() && r.contains("failure_stage"))
        notes.push_back("failure: " + r["failure_stage"].get<std::string>());
      seeds.push_back({{"seed", r.value("seed", 0)},
                       {"success", success},
                       {"completion_time_s", r.value("completion_time_s", json())},
                       {"injected", f.value("injected", json::object())},
                       {"detect_s", f.value("detect_s", json())},
                       {"vlm_fallbacks", r.value("vlm_fallbacks", json::object())}});
    }
    row["successes"] = ok;
    row["success_rate"] = rs.empty() ? 0.0 : std::round(100.0 * ok / rs.size()) / 100;
    row["completion_time_s"] = n_time ? json(r1(time / n_time)) : json();
    row["vs_reference"] = n_time && reference ? json(std::round(time / n_time / *reference * 100) / 100) : json();
    row["detect_s"] = n_detect ? json(r1(detect / n_detect)) : json();
    row["detect_max_s"] = n_detect ? json(r1(detect_max)) : json();
    json cj = json::object();
    for (const auto& [name, c] : checks) cj[name] = fmt::format("{}/{}", c.first, c.second);
    row["checks"] = cj;
    row["lost"] = lost;
    std::sort(notes.begin(), notes.end());
    notes.erase(std::unique(notes.begin(), notes.end()), notes.end());
    row["notes"] = notes;
    row["runs"] = seeds;
    rows.push_back(row);
  }
  return {{"reference_completion_time_s", reference ? json(r1(*reference)) : json()}, {"rows", rows}};
}

std::string fault_table_markdown(const json& table) {
  std::string s = "# Fault matrix\n\n";
  s += fmt::format("Reference (fault-free) completion time: {} sim s. `vs ref.` is the mean completion time of the "
                   "successful trials over it. `detect` is the mean sim time from the fault to its detection.\n\n",
                   cell(table["reference_completion_time_s"]));
  s += "| fault | trials | success | time (s) | vs ref. | detect (s) | checks | lost | notes |\n";
  s += "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : table["rows"]) {
    std::string checks;
    for (const auto& [name, v] : r["checks"].items()) checks += (checks.empty() ? "" : ", ") + name + " " + v.get<std::string>();
    std::string lost;
    size_t k = 0;
    for (const auto& l : r["lost"]) {
      if (k++ == kLostShown) {
        lost += fmt::format("; and {} more", r["lost"].size() - kLostShown);
        break;
      }
      lost += (lost.empty() ? "" : "; ") + l.get<std::string>();
    }
    std::string notes;
    for (const auto& n : r["notes"]) notes += (notes.empty() ? "" : "; ") + n.get<std::string>();
    s += fmt::format("| `{}` | {} | {}/{} | {} | {} | {} | {} | {} | {} |\n", r["fault"].get<std::string>(),
                     r["trials"].get<int>(), r["successes"].get<int>(), r["trials"].get<int>(),
                     cell(r["completion_time_s"]), cell(r["vs_reference"], "x"), cell(r["detect_s"]),
                     checks.empty() ? "-" : checks, lost.empty() ? "none" : lost, notes.empty() ? "" : notes);
  }
  s += "\n## Expected behaviour\n\n";
  for (const auto& r : table["rows"])
    s += fmt::format("- `{}`: {}\n", r["fault"].get<std::string>(), r["expected"].get<std::string>());
  return s;
}

int run_fault_matrix(const FaultMatrixOptions& opt) {
  std::vector<std::string> faults = opt.faults.empty() ? default_fault_matrix() : opt.faults;
  if (std::find(faults.begin(), faults.end(), "none") == faults.end()) faults.insert(faults.begin(), "none");
  std::vector<FaultPlan> plans;
  for (const auto& f : faults) {
    std::string err;
    auto p = parse_fault(f, &err);
    if (!p) {
      std::cerr << "dvlc faults: " << err << "\n";
      return 2;
    }
    plans.push_back(*p);
  }
  std::vector<uint64_t> seeds;
  try {
    seeds = parse_seed_list(opt.seeds);
    if (!sim::resolve_scenario(opt.scenario))  // a readable error before any fork
      throw std::runtime_error("scenario '" + opt.scenario + "' not found (a file, or a name in config/scenarios/)");
  } catch (const std::exception& e) {
    std::cerr << "dvlc faults: " << e.what() << "\n";
    return 2;
  }
  BenchScenario sc{opt.scenario, opt.scenario, opt.scenario};
  PoolOptions po;
  po.jobs = opt.jobs > 0 ? opt.jobs : std::max(1, static_cast<int>(::sysconf(_SC_NPROCESSORS_ONLN)));
  po.trial_timeout_s = opt.trial_timeout_s;
  po.base = opt.base;
  po.base.pictures = false;
  std::vector<std::vector<json>> reports;
  for (size_t i = 0; i < faults.size(); ++i) {
    std::vector<TrialSpec> trials;
    for (uint64_t seed : seeds) {
      TrialSpec t{sc, seed, "dvlc", (fs::path(opt.out_dir) / "trials" / fmt::format("{}_s{}", folder_name(faults[i]), seed)).string()};
      fs::create_directories(t.out_dir);
      trials.push_back(t);
    }
    po.base.fault = plans[i];  // "none" too: its report gets the same "lost" accounting
    if (opt.progress) std::fprintf(stderr, "[dvlc faults] %-18s %zu trials ...", faults[i].c_str(), trials.size());
    reports.push_back(run_trials(trials, po));
    if (opt.progress) {
      int ok = 0;
      for (const auto& r : reports.back()) ok += r.value("success", false);
      std::fprintf(stderr, " %d/%zu succeeded\n", ok, trials.size());
    }
  }
  json table = fault_table(faults, reports);
  table["scenario"] = opt.scenario;
  table["seeds"] = seeds;
  std::ofstream(fs::path(opt.out_dir) / "faults.json") << table.dump(2) << "\n";
  const std::string md = fault_table_markdown(table);
  std::ofstream(fs::path(opt.out_dir) / "faults.md") << md;
  std::cout << md;
  return 0;
}

}  // namespace dvlc::tools
