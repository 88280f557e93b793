#pragma once
// The in-process mission: the world, one agent per robot with its own
// reasoner and team link, all on the world's virtual clock, deterministic for
// a seed. Writes report.json / report.md, the mini-maps and an animation.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "onboard/agent/agent_config.hpp"
#include "tools/runner/fault_plan.hpp"

namespace dvlc::tools {

struct RunOptions {
  std::string scenario;          // name (config/scenarios/NAME.yaml) or file
  std::string team_file;         // "" = default config/team.yaml
  uint64_t seed = 1;
  onboard::Policy policy = onboard::Policy::Dvlc;
  onboard::Ablations ablations;
  std::string reasoner = "builtin";  // builtin | http | replay
  std::string vlm_url, vlm_model, vlm_key_file, replay_file, record_file;
  std::string bbox_format = "pixels";  // http: pixels | pixels_resized | norm1000
  std::string image_format = "png";    // http: png | jpeg data URLs
  std::string prompts_dir;             // "" = $DVLC_PROMPTS, ./prompts, installed (prompt_library.hpp)
  // The HTTP client (HttpReasonerConfig's fields and defaults).
  int vlm_connect_timeout_ms = 5000, vlm_total_timeout_ms = 120000;
  int vlm_max_retries = 3;
  int vlm_max_concurrency = 2;         // worker threads per robot
  bool vlm_structured_output = true;
  double vlm_temperature = 0.0;
  int vlm_max_tokens = 1024;
  bool vlm_virtual_clock = true;       // false: a reply is handed out when it arrives (a robot on hardware)
  double reasoning_latency_s = 2.0;  // mean modelled latency per call (builtin)
  double http_latency_s = 0;         // > 0: HTTP replies after this sim time (deterministic)
  double link_latency_s = 0.05;
  double link_loss = 0.0;
  std::string out_dir;               // "" = write nothing
  bool pictures = true;              // mini-maps and the animation
  bool progress = true;              // a progress line on stderr
  double control_period_s = 0.1;     // agents' tick
  std::optional<double> budget_s;    // default: the scenario's
  std::optional<FaultPlan> fault;    // what goes wrong (issue 9; dvlc run --fault, dvlc faults)
  bool direct_actuators = false;     // manipulator Base/Arm straight on the body, not over CAN
  std::string lidar = "sim";         // sim | vlp16: each robot's LiDAR as VLP-16 packets over UDP loopback
  // Threads the robots' ticks run on (sensors rendered, agent ticked): 0 =
  // one per robot up to the machine's cores, 1 = one after the other. The
  // report is the same for any number (runs with a fault plan use 1).
  int threads = 0;
};

// The report of DESIGN.md (report.json), plus the timeline.
using Report = nlohmann::json;

// Runs one mission; throws std::runtime_error with a readable message for a
// scenario or team file that cannot be loaded.
Report run_mission(const RunOptions& opt);

// Writes report.md next to report.json from a report.
std::string report_markdown(const Report& r);

}  // namespace dvlc::tools
