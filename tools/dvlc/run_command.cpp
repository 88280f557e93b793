#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "tools/dvlc/commands.hpp"
#include "tools/bench/bench_plan.hpp"
#include "tools/runner/mission_runner.hpp"

namespace dvlc::tools {

namespace {
struct RunArgs {
  RunOptions opt;
  double budget_s = 0;
  std::string policy = "dvlc";
  bool no_pictures = false, quiet = false;
  std::string fault;  // NAME[:ARG] (issue 9)
};

void print_outcome(const Report& r, const std::string& out, bool pictures) {
  fmt::print("{}: {} in {} sim s, steps {} (total {}), wall {} s ({}x real time)\n", r["scenario"].get<std::string>(),
             r["success"].get<bool>() ? "SUCCESS" : "FAILED",
             r["completion_time_s"].is_null() ? "-" : r["completion_time_s"].dump(), r["steps"].dump(),
             r["total_steps"].get<int>(), r["wall_time_s"].dump(), r["speedup"].dump());
  for (const auto& f : r["found"])
    fmt::print("  found {} (robot {}, {} s)\n", f["target"].get<std::string>(), f["by"].get<int>(), f["time_s"].dump());
  for (const auto& f : r["rooms"])
    fmt::print("  room {} (robot {}, {} s)\n", f["target"].get<std::string>(), f["by"].get<int>(), f["time_s"].dump());
  for (const auto& f : r["doors_opened"])
    fmt::print("  door {} opened (robot {}, {} s)\n", f["door"].get<std::string>(), f["by"].get<int>(), f["time_s"].dump());
  if (!r["failure_stage"].is_null()) fmt::print("  failure stage: {}\n", r["failure_stage"].get<std::string>());
  if (!out.empty() && pictures)
    fmt::print("  report: {0}/report.json, {0}/report.md; pictures: {0}/tracks.png, {0}/animation.gif, {0}/minimaps/\n", out);
  else if (!out.empty())
    fmt::print("  report: {0}/report.json, {0}/report.md (no pictures: --no-pictures)\n", out);
}

// "gen:KIND:N": building N of that kind, written to OUT/scenario.yaml (the
// file that was run, next to its report); the path of that file.
std::string generated_scenario(const std::string& spec, const std::string& out_dir) {
  const auto second = spec.find(':', 4);
  if (second != std::string::npos) {
    const std::string num = spec.substr(second + 1);
    if (num.empty() || num.find_first_not_of("0123456789") != std::string::npos)
      throw std::runtime_error(fmt::format("{}: one building number expected after the kind (gen:{}:7)", spec,
                                           spec.substr(4, second - 4)));
  }
  const GeneratedBuildings gen = parse_generated(spec);
  std::filesystem::create_directories(out_dir);
  const std::string path = (std::filesystem::path(out_dir) / "scenario.yaml").string();
  write_generated(gen.kind, gen.numbers.front(), path);
  return path;
}

int execute(const RunArgs& a) {
  RunOptions opt = a.opt;
  opt.policy = a.policy == "greedy" ? onboard::Policy::Greedy : onboard::Policy::Dvlc;
  opt.pictures = !a.no_pictures;
  opt.progress = !a.quiet;
  if (a.budget_s > 0) opt.budget_s = a.budget_s;
  if (!a.fault.empty()) {
    std::string err;
    opt.fault = parse_fault(a.fault, &err);
    if (!opt.fault) {
      std::cerr << "dvlc run: " << err << "\n";
      return 2;
    }
  }
  try {
    if (opt.scenario.rfind("gen:", 0) == 0) opt.scenario = generated_scenario(opt.scenario, opt.out_dir);
    const Report r = run_mission(opt);
    print_outcome(r, opt.out_dir, opt.pictures);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "dvlc run: " << e.what() << "\n";
    return 2;
  }
}

void add_options(CLI::App* c, RunArgs& a) {
  c->add_option("--seed", a.opt.seed, "seed of the trial (sensor noise, reasoning latency)");
  c->add_option("--policy", a.policy, "dvlc or greedy")->check(CLI::IsMember({"dvlc", "greedy"}));
  c->add_option("--team", a.opt.team_file, "team file (default config/team.yaml)");
  c->add_option("--reasoner", a.opt.reasoner, "builtin | http | replay");
  c->add_option("--vlm-url", a.opt.vlm_url, "OpenAI-compatible base URL, e.g. http://127.0.0.1:8000/v1");
  c->add_option("--vlm-model", a.opt.vlm_model, "model name for the HTTP backend");
  c->add_option("--vlm-key-file", a.opt.vlm_key_file, "file holding the API key (mode 0600)");
  c->add_option("--bbox-format", a.opt.bbox_format, "box convention of the model: pixels | pixels_resized | norm1000");
  c->add_option("--vlm-image-format", a.opt.image_format, "images sent as png or jpeg data URLs")
      ->check(CLI::IsMember({"png", "jpeg"}))
      ->capture_default_str();
  c->add_option("--vlm-connect-timeout-ms", a.opt.vlm_connect_timeout_ms, "HTTP connect timeout per attempt (ms)")
      ->check(CLI::Range(1, 600000))
      ->capture_default_str();
  c->add_option("--vlm-total-timeout-ms", a.opt.vlm_total_timeout_ms, "HTTP timeout of a whole attempt (ms)")
      ->check(CLI::Range(1, 3600000))
      ->capture_default_str();
  c->add_option("--vlm-max-retries", a.opt.vlm_max_retries, "retries after a timeout, connection error, 429 or 5xx")
      ->check(CLI::Range(0, 20))
      ->capture_default_str();
  c->add_option("--vlm-max-concurrency", a.opt.vlm_max_concurrency, "HTTP requests in flight per robot")
      ->check(CLI::Range(1, 32))
      ->capture_default_str();
  c->add_option("--prompts", a.opt.prompts_dir, "prompts folder (default: $DVLC_PROMPTS, ./prompts, installed)");
  c->add_option("--record", a.opt.record_file, "write a JSONL transcript of every reasoner call");
  c->add_option("--replay", a.opt.replay_file, "answer from a recorded transcript");
  c->add_option("--latency", a.opt.reasoning_latency_s, "mean modelled reasoning latency per call (s)");
  c->add_option("--http-latency", a.opt.http_latency_s,
                "hand HTTP replies out after this many sim seconds (deterministic); default: measured latency");
  c->add_option("--link-latency", a.opt.link_latency_s, "team link latency (s)");
  c->add_option("--link-loss", a.opt.link_loss, "team packet loss probability (reliable topics retransmitted, as over DDS)");
  c->add_flag("--no-capability-awareness", a.opt.ablations.no_capability_awareness, "ablation");
  c->add_flag("--text-only", a.opt.ablations.text_only, "ablation: no images to the reasoner");
  c->add_option("--budget", a.budget_s, "sim-time budget (s); default: the scenario's budget_s");
  c->add_flag("--no-pictures", a.no_pictures, "skip mini-maps and the animation");
  c->add_flag("--quiet", a.quiet, "no progress line");
  c->add_option("--fault", a.fault, "inject a fault, NAME[:ARG]: " + fault_forms());
  c->add_option("--lidar", a.opt.lidar, "sim, or vlp16: the simulated LiDAR as VLP-16 packets over UDP loopback")
      ->check(CLI::IsMember({"sim", "vlp16"}));
  c->add_option("--threads", a.opt.threads,
                "threads the robots tick on: 0 = one per robot up to the cores (default), 1 = one after the other; "
                "the report is the same for any number")
      ->check(CLI::NonNegativeNumber);
  c->add_flag("--direct-actuators", a.opt.direct_actuators,
              "manipulator Base/Arm straight on the simulated body instead of CANopen drives on the memory bus");
}
}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<RunArgs>();
  auto* c = app.add_subcommand("run", "run one mission in-process on the virtual clock");
  c->add_option("--scenario", a->opt.scenario, "scenario name (config/scenarios), file, or gen:KIND:N (a generated building)")
      ->required();
  c->add_option("--out", a->opt.out_dir, "output folder for report.json and pictures")->required();
  add_options(c, *a);
  c->callback([a, &exit_code] { exit_code = execute(*a); });
}

void add_demo_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<RunArgs>();
  a->opt.scenario = "home";
  a->opt.out_dir = "out/demo";
  auto* c = app.add_subcommand("demo", "the home mission: find the clock and check the garage");
  c->add_option("--scenario", a->opt.scenario, "scenario (default home)");
  c->add_option("--out", a->opt.out_dir, "output folder (default out/demo)");
  add_options(c, *a);
  c->callback([a, &exit_code] {
    fmt::print("dvlc demo: two drones and a mobile manipulator, scenario '{}', instruction from the scenario file\n",
               a->opt.scenario);
    exit_code = execute(*a);
  });
}

}  // namespace dvlc::tools
