#pragma once
// Builds a robot's Reasoner from the run options: the built-in reasoner with
// the latency model (default); the HTTP and replay backends join here.
#include <memory>

#include "hal/clock.hpp"
#include "onboard/reasoning/reasoner.hpp"
#include "tools/runner/mission_runner.hpp"

namespace dvlc::tools {

std::unique_ptr<onboard::Reasoner> make_reasoner(const RunOptions& opt, int robot, const hal::Clock& clock);

}  // namespace dvlc::tools
