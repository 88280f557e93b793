#pragma once
// Builds a robot's Reasoner from the run options: the built-in reasoner with
// the latency model (default), the HTTP client, or a replay. `dvlc run` fills
// the options from its flags, dvlcd from the robot's YAML (reasoner_options).
#include <memory>

#include "hal/clock.hpp"
#include "onboard/daemon/robot_config.hpp"
#include "onboard/reasoning/http_reasoner.hpp"
#include "onboard/reasoning/reasoner.hpp"
#include "tools/runner/mission_runner.hpp"

namespace dvlc::tools {

std::unique_ptr<onboard::Reasoner> make_reasoner(const RunOptions& opt, int robot, const hal::Clock& clock);

// The HTTP client's configuration from the options; throws std::runtime_error
// naming the flag for a box or image format it does not know.
onboard::HttpReasonerConfig http_reasoner_config(const RunOptions& opt);

// A robot YAML's reasoner section and prompts_dir as run options (dvlcd).
RunOptions reasoner_options(const onboard::RobotConfig& c);

}  // namespace dvlc::tools
