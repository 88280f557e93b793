#include "tools/bench/bench_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace dvlc::tools {

using json = nlohmann::json;

namespace {

double round_to(double v, double unit) { return std::round(v / unit) * unit; }
json maybe(double v, bool ok, double unit = 0.1) { return ok ? json(round_to(v, unit)) : json(); }

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}
double stddev(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}
double per_robot(const json& counters) {
  if (!counters.is_object() || counters.empty()) return 0;
  double s = 0;
  for (const auto& [k, v] : counters.items()) s += v.get<double>();
  return s / static_cast<double>(counters.size());
}

using Key = std::pair<std::string, std::string>;

std::vector<std::pair<Key, std::vector<const json*>>> grouped(const std::vector<json>& trials) {
  std::vector<std::pair<Key, std::vector<const json*>>> out;
  std::vector<std::string> groups, policies;
  for (const auto& t : trials) {
    const std::string g = t.value("group", t.value("scenario", "?")), p = t.value("policy", "?");
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
    if (std::find(policies.begin(), policies.end(), p) == policies.end()) policies.push_back(p);
  }
  for (const auto& g : groups)
    for (const auto& p : policies) {
      std::vector<const json*> v;
      for (const auto& t : trials)
        if (t.value("group", t.value("scenario", "?")) == g && t.value("policy", "?") == p) v.push_back(&t);
      if (!v.empty()) out.push_back({{g, p}, v});
    }
  return out;
}

std::string cell(const json& v, int decimals = 1) {
  if (v.is_null()) return "-";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return fmt::format("{:.{}f}", v.get<double>(), decimals);
  return v.is_string() ? v.get<std::string>() : v.dump();
}

std::string failures_text(const json& f) {
  std::string s;
  for (const auto& [k, v] : f.items()) s += fmt::format("{}{}:{}", s.empty() ? "" : " ", k, v.get<int>());
  return s.empty() ? "-" : s;
}

struct Column {
  const char* title;
  std::string (*get)(const json&);
  int width;
};

std::string ct_text(const json& r) {
  return r["ct_mean_s"].is_null() ? "-" : fmt::format("{:.1f}+-{:.1f}", r["ct_mean_s"].get<double>(), r["ct_std_s"].get<double>());
}
std::string sn_text(const json& r, const char* id) { return r["sn"].contains(id) ? cell(r["sn"][id]) : "-"; }

const std::vector<Column>& columns() {
  static const std::vector<Column> c = {
      {"group", [](const json& r) { return r["group"].get<std::string>(); }, 16},
      {"policy", [](const json& r) { return r["policy"].get<std::string>(); }, 7},
      {"n", [](const json& r) { return cell(r["trials"]); }, 4},
      {"SR%", [](const json& r) { return cell(r["sr_pct"]); }, 6},
      {"CT s", ct_text, 14},
      {"SN0", [](const json& r) { return sn_text(r, "0"); }, 5},
      {"SN1", [](const json& r) { return sn_text(r, "1"); }, 5},
      {"SN2", [](const json& r) { return sn_text(r, "2"); }, 5},
      {"steps", [](const json& r) { return cell(r["steps_mean"]); }, 6},
      {"dCT%", [](const json& r) { return cell(r["dct_pct"]); }, 6},
      {"dSteps%", [](const json& r) { return cell(r["dsteps_pct"]); }, 8},
      {"LB s", [](const json& r) { return cell(r["lower_bound_mean_s"]); }, 6},
      {"CT/LB", [](const json& r) { return cell(r["ct_over_lb"], 2); }, 6},
      {"kB/rob", [](const json& r) { return cell(r["kbytes_sent_per_robot"]); }, 7},
      {"VLM/rob", [](const json& r) { return cell(r["vlm_calls_per_robot"]); }, 8},
      {"reas s/rob", [](const json& r) { return cell(r["reasoning_s_per_robot"]); }, 10},
      {"failures", [](const json& r) { return failures_text(r["failures"]); }, 0},
  };
  return c;
}

}  // namespace

json aggregate_table(const std::vector<json>& trials) {
  json rows = json::array();
  std::map<std::string, std::pair<double, double>> greedy;  // group -> (ct, steps)
  for (const auto& [key, v] : grouped(trials)) {
    std::vector<double> ct, steps, ratio, lb, bytes, calls, reasoning;
    std::map<std::string, std::vector<double>> sn;
    json failures = json::object();
    for (const json* t : v) {
      const bool ok = t->value("success", false);
      if (t->contains("lower_bound_s") && (*t)["lower_bound_s"].is_number()) lb.push_back((*t)["lower_bound_s"].get<double>());
      bytes.push_back(per_robot(t->value("bytes_sent", json::object())) / 1000.0);
      calls.push_back(per_robot(t->value("vlm_calls", json::object())));
      reasoning.push_back(per_robot(t->value("reasoning_time_s", json::object())));
      if (!ok) {
        const json& st = (*t)["failure_stage"];
        const std::string stage = st.is_string() ? st.get<std::string>() : "unknown";
        failures[stage] = failures.value(stage, 0) + 1;
        continue;
      }
      const double c = (*t)["completion_time_s"].get<double>();
      ct.push_back(c);
      steps.push_back(t->value("total_steps", 0));
      for (const auto& [id, n] : (*t)["steps"].items()) sn[id].push_back(n.get<double>());
      const json& l = t->value("lower_bound_s", json());
      if (l.is_number() && l.get<double>() > 0) ratio.push_back(c / l.get<double>());
    }
    json r;
    r["group"] = key.first;
    r["policy"] = key.second;
    r["trials"] = v.size();
    r["successes"] = ct.size();
    r["sr_pct"] = round_to(100.0 * static_cast<double>(ct.size()) / static_cast<double>(v.size()), 0.1);
    r["ct_mean_s"] = maybe(mean(ct), !ct.empty());
    r["ct_std_s"] = maybe(stddev(ct), !ct.empty());
    json sn_row = json::object();
    for (const auto& [id, x] : sn) sn_row[id] = round_to(mean(x), 0.1);
    r["sn"] = sn_row;
    r["steps_mean"] = maybe(mean(steps), !steps.empty());
    r["lower_bound_mean_s"] = maybe(mean(lb), !lb.empty());
    r["ct_over_lb"] = maybe(mean(ratio), !ratio.empty(), 0.01);
    r["kbytes_sent_per_robot"] = round_to(mean(bytes), 0.1);
    r["vlm_calls_per_robot"] = round_to(mean(calls), 0.1);
    r["reasoning_s_per_robot"] = round_to(mean(reasoning), 0.1);
    r["failures"] = failures;
    r["dct_pct"] = nullptr;
    r["dsteps_pct"] = nullptr;
    if (key.second == "greedy" && !ct.empty()) greedy[key.first] = {mean(ct), mean(steps)};
    rows.push_back(r);
  }
  for (auto& r : rows) {
    const auto g = greedy.find(r["group"].get<std::string>());
    if (r["policy"] == "greedy" || g == greedy.end() || r["ct_mean_s"].is_null()) continue;
    r["dct_pct"] = round_to(100.0 * (g->second.first - r["ct_mean_s"].get<double>()) / g->second.first, 0.1);
    if (g->second.second > 0)
      r["dsteps_pct"] = round_to(100.0 * (g->second.second - r["steps_mean"].get<double>()) / g->second.second, 0.1);
  }
  return rows;
}

json aggregate_timing(const std::vector<json>& trials) {
  json rows = json::array();
  for (const auto& [key, v] : grouped(trials)) {
    std::vector<double> p50, wall;
    double p99 = 0;
    for (const json* t : v) {
      if (t->contains("decision_cycle_ms")) {
        p50.push_back((*t)["decision_cycle_ms"].value("p50", 0.0));
        p99 = std::max(p99, (*t)["decision_cycle_ms"].value("p99", 0.0));
      }
      if (t->contains("wall_time_s")) wall.push_back((*t)["wall_time_s"].get<double>());
    }
    rows.push_back({{"group", key.first}, {"policy", key.second}, {"decision_cycle_p50_ms", round_to(mean(p50), 0.01)},
                    {"decision_cycle_p99_ms", round_to(p99, 0.01)}, {"wall_mean_s", round_to(mean(wall), 0.01)},
                    {"wall_total_s", round_to(mean(wall) * static_cast<double>(wall.size()), 0.1)}});
  }
  return rows;
}

std::string format_table_text(const json& table) {
  std::string s;
  for (const auto& c : columns()) s += fmt::format("{:<{}} ", c.title, c.width);
  s += "\n";
  for (const auto& r : table) {
    for (const auto& c : columns()) s += fmt::format("{:<{}} ", c.get(r), c.width);
    s += "\n";
  }
  return s;
}

std::string format_timing_text(const json& timing) {
  std::string s = fmt::format("{:<16} {:<7} {:>14} {:>14} {:>11}\n", "group", "policy", "cycle p50 ms", "cycle p99 ms", "wall s/trial");
  for (const auto& r : timing)
    s += fmt::format("{:<16} {:<7} {:>14.2f} {:>14.2f} {:>11.2f}\n", r["group"].get<std::string>(), r["policy"].get<std::string>(),
                     r["decision_cycle_p50_ms"].get<double>(), r["decision_cycle_p99_ms"].get<double>(),
                     r["wall_mean_s"].get<double>());
  return s;
}

std::string format_table_csv(const json& table) {
  std::string s;
  for (const auto& c : columns()) s += fmt::format("{}{}", s.empty() ? "" : ",", c.title);
  s += "\n";
  for (const auto& r : table) {
    std::string line;
    for (const auto& c : columns()) line += fmt::format("{}\"{}\"", line.empty() ? "" : ",", c.get(r));
    s += line + "\n";
  }
  return s;
}

std::string format_table_markdown(const json& table, const json& timing) {
  std::string s = "# dvlc bench\n\nCT: completion time in sim seconds over successful trials (mean +- std); SN: "
                  "high-level steps per robot (successful trials); dCT/dSteps: reduction against greedy; LB: "
                  "known-map lower bound.\n\n|";
  for (const auto& c : columns()) s += fmt::format(" {} |", c.title);
  s += "\n|";
  for (size_t i = 0; i < columns().size(); ++i) s += "---|";
  s += "\n";
  for (const auto& r : table) {
    s += "|";
    for (const auto& c : columns()) s += fmt::format(" {} |", c.get(r));
    s += "\n";
  }
  s += "\n## Timing (wall clock; varies from run to run)\n\n```\n" + format_timing_text(timing) + "```\n";
  return s;
}

}  // namespace dvlc::tools
