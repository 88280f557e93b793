#include "tools/bench/bench_runner.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "onboard/daemon/team_config.hpp"
#include "sim_hal/world/scenario_loader.hpp"
#include "tools/bench/bench_plots.hpp"
#include "tools/bench/bench_policy.hpp"
#include "tools/bench/bench_table.hpp"
#include "tools/bench/lower_bound.hpp"

namespace dvlc::tools {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

void draw_progress(const PoolProgress& p) {
  static double last = -1;
  if (p.done != p.total && p.elapsed_s - last < 0.5 && last >= 0) return;
  last = p.elapsed_s;
  constexpr int kWidth = 30;
  const int filled = p.total ? static_cast<int>(kWidth * p.done / p.total) : kWidth;
  std::string eta = "?";
  if (p.done > 0 && p.done < p.total) {
    const double left = p.elapsed_s / static_cast<double>(p.done) * static_cast<double>(p.total - p.done);
    eta = fmt::format("{:.0f} s", left);
  } else if (p.done == p.total) {
    eta = "0 s";
  }
  std::fprintf(stderr, "\r[%s%s] %zu/%zu trials, %zu successes, %.0f s elapsed, ~%s left   ",
               std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(), p.done, p.total,
               p.successes, p.elapsed_s, eta.c_str());
  if (p.done == p.total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

bool write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
  return static_cast<bool>(out);
}

}  // namespace

int run_bench(const BenchOptions& opt) {
  try {
    if (opt.out_dir.empty()) throw std::runtime_error("--out is required");
    fs::create_directories(opt.out_dir);
    const auto seeds = parse_seed_list(opt.seeds);
    auto policies = split_tokens(opt.policies);
    if (opt.ablations) policies = with_ablations(std::move(policies));
    for (const auto& p : policies)
      if (!parse_bench_policy(p))
        throw std::runtime_error(fmt::format("unknown policy '{}' ({})", p, fmt::join(bench_policy_names(), ", ")));
    const auto scenarios = expand_scenarios(split_tokens(opt.scenarios), opt.out_dir);
    const auto trials = plan_trials(scenarios, seeds, policies, opt.out_dir);

    const std::string team_file = opt.base.team_file.empty() ? onboard::default_team_file() : opt.base.team_file;
    const auto team = onboard::load_team_config(team_file);
    if (!team.ok()) throw std::runtime_error("team file is invalid: " + team.errors.front());

    // The known-map lower bound, once per scenario.
    std::map<std::string, LowerBound> bounds;
    for (const auto& sc : scenarios) {
      const auto lr = sim::load_scenario_file(sc.path);
      if (!lr.ok()) throw std::runtime_error(lr.error_text());
      bounds[sc.label] = known_map_lower_bound(lr.scenario, team.team);
    }

    PoolOptions po;
    po.jobs = opt.jobs > 0 ? opt.jobs : std::max(1, static_cast<int>(::sysconf(_SC_NPROCESSORS_ONLN)));
    po.trial_timeout_s = opt.trial_timeout_s;
    po.base = opt.base;
    std::fprintf(stderr, "dvlc bench: %zu scenarios x %zu seeds x %zu policies = %zu trials on %d workers\n",
                 scenarios.size(), seeds.size(), policies.size(), trials.size(), po.jobs);
    auto records = run_trials(trials, po, opt.progress ? draw_progress : std::function<void(const PoolProgress&)>{});

    json all = json::array();
    for (size_t i = 0; i < records.size(); ++i) {
      json& r = records[i];
      const auto& lb = bounds[trials[i].scenario.label];
      r["scenario_label"] = trials[i].scenario.label;
      r["group"] = trials[i].scenario.group;
      r["policy"] = trials[i].policy;  // the bench's name (ablation rows are dvlc runs)
      r["lower_bound_s"] = lb.time_s ? json(*lb.time_s) : json();
      r.erase("timeline");
      all.push_back(r);
    }
    const json table = aggregate_table(records);
    const json timing = aggregate_timing(records);
    json results = {{"command", {{"scenarios", opt.scenarios}, {"seeds", opt.seeds}, {"policies", opt.policies}}},
                    {"trials", all}, {"table", table}, {"timing", timing}};
    const fs::path dir(opt.out_dir);
    bool ok = write_file(dir / "results.json", results.dump(2) + "\n");
    ok = write_file(dir / "results.csv", format_table_csv(table)) && ok;
    ok = write_file(dir / "results.md", format_table_markdown(table, timing)) && ok;
    ok = write_bench_plots(table, opt.out_dir) && ok;
    std::cout << format_table_text(table) << "\nTiming (wall clock, not part of the comparison):\n"
              << format_timing_text(timing)
              << fmt::format("\nwrote {0}/results.json, {0}/results.csv, {0}/results.md, {0}/plot_*.{{svg,png}}; trials in {0}/trials/\n", opt.out_dir);
    if (!ok) {
      std::cerr << "dvlc bench: could not write the results in " << opt.out_dir << "\n";
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "dvlc bench: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace dvlc::tools
