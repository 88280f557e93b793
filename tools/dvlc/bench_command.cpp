#include <memory>

#include "tools/bench/bench_plan.hpp"
#include "tools/bench/bench_runner.hpp"
#include "tools/bench/capability_table.hpp"
#include "tools/dvlc/commands.hpp"

namespace dvlc::tools {

void add_bench_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<BenchOptions>();
  auto budget = std::make_shared<double>(0);
  auto* c = app.add_subcommand("bench", "trials scenarios x seeds x policies in worker processes, and the paper's table");
  c->add_option("--scenarios", a->scenarios, "names, files or gen:KIND:A-B, separated by , or |")->capture_default_str();
  c->add_option("--seeds", a->seeds, "trial seeds, e.g. 1-10")->capture_default_str();
  c->add_option("--policies", a->policies, "greedy,dvlc,dvlc-nocap,dvlc-textonly")->capture_default_str();
  c->add_flag("--ablations", a->ablations, "add the ablation rows dvlc-nocap and dvlc-textonly");
  c->add_option("--out", a->out_dir, "output folder")->required();
  c->add_option("--jobs", a->jobs, "worker processes (default: number of cores)");
  c->add_option("--budget", *budget, "sim-time budget per trial (s); default: each scenario's");
  c->add_option("--trial-timeout", a->trial_timeout_s, "wall-clock limit per trial (s)")->capture_default_str();
  c->add_option("--reasoner", a->base.reasoner, "builtin | http | replay");
  c->add_option("--vlm-url", a->base.vlm_url, "OpenAI-compatible base URL (http reasoner)");
  c->add_option("--vlm-model", a->base.vlm_model, "model name (http reasoner)");
  c->add_option("--team", a->base.team_file, "team file (default config/team.yaml)");
  c->add_flag("--pictures", a->base.pictures, "keep each trial's mini-maps and animation");
  c->add_flag("--no-capability-awareness", a->base.ablations.no_capability_awareness, "ablation");
  c->add_flag("--text-only", a->base.ablations.text_only, "ablation: no images to the reasoner");
  c->add_flag("--no-progress", [a](int64_t) { a->progress = false; }, "no progress bar");
  a->base.pictures = false;
  auto capability = std::make_shared<bool>(false);
  c->add_flag("--capability", *capability,
              "the capability tasks (paper, Table 3) with dvlc, no-capability and text-only: which method succeeds");
  c->callback([a, budget, capability, c, &exit_code] {
    if (*budget > 0) a->base.budget_s = *budget;
    if (*capability) {  // tools/bench/capability_table.cpp
      CapabilityOptions co;
      co.out_dir = a->out_dir;
      co.base = a->base;
      co.jobs = a->jobs > 0 ? a->jobs : 2;
      if (c->count("--scenarios")) co.tasks = split_tokens(a->scenarios);
      if (c->count("--seeds")) co.seeds = parse_seed_list(a->seeds);
      exit_code = run_capability_table(co);
      return;
    }
    exit_code = run_bench(*a);
  });
}

}  // namespace dvlc::tools
