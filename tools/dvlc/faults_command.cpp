// dvlc faults: the fault matrix of issue 9 (tools/faults/fault_matrix.hpp).
#include <memory>

#include "tools/dvlc/commands.hpp"
#include "tools/faults/fault_matrix.hpp"
#include "tools/runner/fault_plan.hpp"

namespace dvlc::tools {

void add_faults_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<FaultMatrixOptions>();
  auto budget = std::make_shared<double>(0);
  auto list = std::make_shared<std::string>();
  auto* c = app.add_subcommand("faults", "missions under each fault (loss, latency, kill, restart, VLM, sensors, "
                                         "door, CAN): DIR/faults.json and DIR/faults.md");
  c->add_option("--out", a->out_dir, "output folder")->required();
  c->add_option("--scenario", a->scenario, "scenario name or file")->capture_default_str();
  c->add_option("--seeds", a->seeds, "trial seeds, e.g. 1-3")->capture_default_str();
  c->add_option("--faults", *list, "faults separated by ',' (default: the whole matrix); forms: " + fault_forms());
  c->add_option("--jobs", a->jobs, "worker processes (default: number of cores)");
  c->add_option("--budget", *budget, "sim-time budget per trial (s); default: the scenario's");
  c->add_option("--trial-timeout", a->trial_timeout_s, "wall-clock limit per trial (s)")->capture_default_str();
  c->add_option("--team", a->base.team_file, "team file (default config/team.yaml)");
  c->add_flag("--no-progress", [a](int64_t) { a->progress = false; }, "no progress lines");
  c->callback([a, budget, list, &exit_code] {
    if (*budget > 0) a->base.budget_s = *budget;
    a->faults.clear();
    std::string cur;
    for (char ch : *list + ",") {
      if (ch == ',') {
        if (!cur.empty()) a->faults.push_back(cur);
        cur.clear();
      } else if (ch != ' ') {
        cur += ch;
      }
    }
    exit_code = run_fault_matrix(*a);
  });
}

}  // namespace dvlc::tools
