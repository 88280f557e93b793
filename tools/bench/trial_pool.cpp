#include "tools/bench/trial_pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <fmt/format.h>

#include "tools/bench/bench_policy.hpp"

namespace dvlc::tools {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr auto kPollPeriod = std::chrono::milliseconds(50);

[[noreturn]] void child_main(const TrialSpec& t, const PoolOptions& opt) {
  // Quiet the child: its output goes to log.txt in the trial folder.
  const std::string log = (fs::path(t.out_dir) / "log.txt").string();
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::close(fd);
  }
  int rc = 0;
  try {
    RunOptions o = opt.base;
    o.scenario = t.scenario.path;
    o.seed = t.seed;
    const auto pol = parse_bench_policy(t.policy);
    if (!pol) throw std::runtime_error("unknown policy " + t.policy);
    o.policy = pol->policy;
    o.ablations.no_capability_awareness = o.ablations.no_capability_awareness || pol->ablations.no_capability_awareness;
    o.ablations.text_only = o.ablations.text_only || pol->ablations.text_only;
    o.out_dir = t.out_dir;
    o.progress = false;
    // The workers already fill the cores: one thread per trial unless asked.
    if (o.threads == 0 && opt.jobs > 1) o.threads = 1;
    run_mission(o);  // writes report.json
  } catch (const std::exception& e) {
    std::fprintf(stderr, "trial failed: %s\n", e.what());
    rc = 3;
  }
  std::fflush(nullptr);
  ::_exit(rc);
}

json read_report(const TrialSpec& t) {
  std::ifstream in(fs::path(t.out_dir) / "report.json");
  if (!in) return failed_record(t, "crash", "no report.json");
  try {
    return json::parse(in);
  } catch (const std::exception& e) {
    return failed_record(t, "crash", std::string("unreadable report.json: ") + e.what());
  }
}

}  // namespace

json failed_record(const TrialSpec& t, const std::string& stage, const std::string& detail) {
  return json{{"scenario", t.scenario.label}, {"scenario_file", t.scenario.path}, {"seed", t.seed},
              {"policy", t.policy},           {"success", false},                 {"completion_time_s", nullptr},
              {"steps", json::object()},      {"total_steps", 0},                 {"failure_stage", stage},
              {"failure_detail", detail},     {"bytes_sent", json::object()},     {"vlm_calls", json::object()},
              {"reasoning_time_s", json::object()}};
}

std::vector<json> run_trials(const std::vector<TrialSpec>& trials, const PoolOptions& opt,
                             const std::function<void(const PoolProgress&)>& on_progress) {
  using clock = std::chrono::steady_clock;
  std::vector<json> out(trials.size());
  struct Running {
    size_t index;
    clock::time_point started;
  };
  std::map<pid_t, Running> running;
  PoolProgress prog;
  prog.total = trials.size();
  const auto t0 = clock::now();
  size_t next = 0;
  const int jobs = std::max(1, opt.jobs);
  auto report = [&] {
    prog.elapsed_s = std::chrono::duration<double>(clock::now() - t0).count();
    if (on_progress) on_progress(prog);
  };
  report();
  while (next < trials.size() || !running.empty()) {
    while (next < trials.size() && static_cast<int>(running.size()) < jobs) {
      const TrialSpec& t = trials[next];
      fs::remove_all(t.out_dir);
      fs::create_directories(t.out_dir);
      std::fflush(nullptr);
      const pid_t pid = ::fork();
      if (pid == 0) child_main(t, opt);
      if (pid < 0) {
        out[next] = failed_record(t, "crash", "fork failed");
        ++prog.done;
      } else {
        running[pid] = {next, clock::now()};
      }
      ++next;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const Running r = running[pid];
      running.erase(pid);
      const TrialSpec& t = trials[r.index];
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        out[r.index] = read_report(t);
      } else if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL && out[r.index].is_object()) {
        // killed by us for the time limit: the record is already there
      } else {
        out[r.index] = failed_record(t, "crash",
                                     WIFSIGNALED(status) ? fmt::format("signal {}", WTERMSIG(status))
                                                         : fmt::format("exit code {}", WEXITSTATUS(status)));
      }
      ++prog.done;
      if (out[r.index].value("success", false)) ++prog.successes;
      report();
      continue;
    }
    for (auto& [p, r] : running) {
      if (out[r.index].is_object()) continue;
      if (std::chrono::duration<double>(clock::now() - r.started).count() > opt.trial_timeout_s) {
        out[r.index] = failed_record(trials[r.index], "timeout", fmt::format("killed after {} s wall", opt.trial_timeout_s));
        ::kill(p, SIGKILL);
      }
    }
    std::this_thread::sleep_for(kPollPeriod);
    report();
  }
  return out;
}

}  // namespace dvlc::tools
