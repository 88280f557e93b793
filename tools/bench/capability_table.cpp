#include "tools/bench/capability_table.hpp"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "sim_hal/world/scenario_loader.hpp"

namespace dvlc::tools {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kTaskNames[] = {"appearance_grasp", "relation_grasp", "clock_reading"};

std::string cell_text(const CapabilityCell* c, bool markdown) {
  if (!c || c->trials == 0) return "-";
  if (c->successes == c->trials) return markdown ? "✓" : "yes";
  if (c->successes == 0) return markdown ? "×" : "no";
  return fmt::format("{}/{}", c->successes, c->trials);
}

struct Layout {
  std::vector<std::string> tasks, methods;
  std::map<std::pair<std::string, std::string>, const CapabilityCell*> at;
};

Layout layout(const std::vector<CapabilityCell>& cells) {
  Layout l;
  for (const auto& c : cells) {
    if (std::find(l.tasks.begin(), l.tasks.end(), c.task) == l.tasks.end()) l.tasks.push_back(c.task);
    if (std::find(l.methods.begin(), l.methods.end(), c.method) == l.methods.end()) l.methods.push_back(c.method);
    l.at[{c.method, c.task}] = &c;
  }
  return l;
}

// One trial in a child process: run_mission writes DIR/report.json.
pid_t spawn(const RunOptions& o) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid != 0) return pid;
  int code = 0;
  try {
    run_mission(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "trial %s: %s\n", o.out_dir.c_str(), e.what());
    code = 2;
  }
  std::fflush(nullptr);
  _exit(code);
}

}  // namespace

std::vector<CapabilityMethod> capability_methods() {
  std::vector<CapabilityMethod> m(3);
  m[0].name = "dvlc";
  m[1].name = "no-capability";
  m[1].ablations.no_capability_awareness = true;
  m[2].name = "text-only";
  m[2].ablations.text_only = true;
  return m;
}

std::vector<std::string> default_capability_tasks() {
  std::vector<std::string> out;
  for (const char* name : kTaskNames)
    for (const auto& d : sim::default_scenario_dirs()) {
      const fs::path p = fs::path(d) / "capability" / (std::string(name) + ".yaml");
      std::error_code ec;
      if (fs::is_regular_file(p, ec)) {
        out.push_back(p.string());
        break;
      }
    }
  return out;
}

std::vector<CapabilityCell> capability_cells(const std::vector<json>& reports, const std::vector<std::string>& task_order) {
  std::vector<CapabilityCell> cells;
  for (const auto& m : capability_methods())
    for (const auto& t : task_order) cells.push_back({t, m.name, 0, 0, {}});
  for (const auto& r : reports) {
    const std::string task = r.value("scenario", ""), method = r.value("ablation", "");
    auto it = std::find_if(cells.begin(), cells.end(), [&](const CapabilityCell& c) { return c.task == task && c.method == method; });
    if (it == cells.end()) {
      cells.push_back({task, method, 0, 0, {}});
      it = cells.end() - 1;
    }
    ++it->trials;
    if (r.value("success", false)) ++it->successes;
    else it->failure_stages.push_back(r["failure_stage"].is_string() ? r["failure_stage"].get<std::string>() : "none");
  }
  return cells;
}

std::string capability_table_text(const std::vector<CapabilityCell>& cells) {
  const Layout l = layout(cells);
  std::string s = fmt::format("{:<16}", "method");
  for (const auto& t : l.tasks) s += fmt::format(" {:>18}", t);
  s += "\n";
  for (const auto& m : l.methods) {
    s += fmt::format("{:<16}", m);
    for (const auto& t : l.tasks) {
      auto it = l.at.find({m, t});
      s += fmt::format(" {:>18}", cell_text(it == l.at.end() ? nullptr : it->second, false));
    }
    s += "\n";
  }
  return s;
}

std::string capability_table_markdown(const std::vector<CapabilityCell>& cells) {
  const Layout l = layout(cells);
  std::string s = "| method |";
  for (const auto& t : l.tasks) s += " " + t + " |";
  s += "\n|---|";
  for (size_t i = 0; i < l.tasks.size(); ++i) s += "---|";
  s += "\n";
  for (const auto& m : l.methods) {
    s += "| " + m + " |";
    for (const auto& t : l.tasks) {
      auto it = l.at.find({m, t});
      const CapabilityCell* c = it == l.at.end() ? nullptr : it->second;
      std::string txt = cell_text(c, true);
      if (c && !c->failure_stages.empty()) txt += " (" + c->failure_stages.front() + ")";
      s += " " + txt + " |";
    }
    s += "\n";
  }
  return s;
}

int run_capability_table(const CapabilityOptions& opt) {
  const auto tasks = opt.tasks.empty() ? default_capability_tasks() : opt.tasks;
  if (tasks.empty()) {
    std::fprintf(stderr, "dvlc bench --capability: no capability tasks found (config/scenarios/capability/)\n");
    return 2;
  }
  struct Trial {
    RunOptions run;
    std::string method;
  };
  std::vector<Trial> trials;
  for (const auto& task : tasks)
    for (const auto& m : capability_methods())
      for (uint64_t seed : opt.seeds) {
        Trial t{opt.base, m.name};
        t.run.scenario = task;
        t.run.seed = seed;
        t.run.ablations = m.ablations;
        t.run.progress = false;
        t.run.pictures = false;
        t.run.out_dir = (fs::path(opt.out_dir) / "trials" /
                         fmt::format("{}_{}_s{}", fs::path(task).stem().string(), m.name, seed)).string();
        trials.push_back(t);
      }
  std::map<pid_t, size_t> running;
  size_t next = 0, done = 0;
  const int jobs = std::max(1, opt.jobs);
  while (done < trials.size()) {
    while (next < trials.size() && static_cast<int>(running.size()) < jobs) {
      fs::create_directories(trials[next].run.out_dir);
      running[spawn(trials[next].run)] = next;
      ++next;
    }
    int status = 0;
    const pid_t pid = wait(&status);
    if (pid < 0) break;
    if (running.erase(pid)) {
      ++done;
      std::fprintf(stderr, "\r[capability] %zu/%zu trials", done, trials.size());
    }
  }
  std::fprintf(stderr, "\n");
  std::vector<json> reports;
  std::vector<std::string> order;
  for (const auto& t : trials) {
    json r;
    std::ifstream in(fs::path(t.run.out_dir) / "report.json");
    if (in) {
      try {
        in >> r;
      } catch (...) {
        r = json::object();
      }
    }
    if (!r.is_object() || !r.contains("success"))
      r = {{"scenario", fs::path(t.run.scenario).stem().string()}, {"success", false}, {"failure_stage", "crash"}};
    r["ablation"] = t.method;
    r.erase("timeline");
    const std::string name = r.value("scenario", "");
    if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
    reports.push_back(r);
  }
  const auto cells = capability_cells(reports, order);
  std::printf("%s", capability_table_text(cells).c_str());
  json out = {{"trials", reports}, {"table", json::array()}};
  for (const auto& c : cells)
    out["table"].push_back({{"task", c.task}, {"method", c.method}, {"trials", c.trials}, {"successes", c.successes},
                            {"failure_stages", c.failure_stages}});
  std::ofstream(fs::path(opt.out_dir) / "capability.json") << out.dump(2) << "\n";
  std::ofstream(fs::path(opt.out_dir) / "capability.md")
      << "# Capability tasks (paper, Table 3)\n\n" << capability_table_markdown(cells);
  return 0;
}

}  // namespace dvlc::tools
