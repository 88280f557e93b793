// Fuzz target: the robot YAML loader of dvlcd (onboard/daemon/robot_config),
// on text placed as config/robots/fuzz.yaml of the source tree (so relative
// paths find config/team.yaml and prompts/). Nothing may crash, hang or
// throw; every error has the form file:line: field: message.
#include <cstddef>
#include <cstdint>
#include <string>

#include "onboard/daemon/robot_config.hpp"
#include "tests/fuzz/fuzz_check.hpp"

#ifndef DVLC_SOURCE_DIR
#error "DVLC_SOURCE_DIR must name the source tree"
#endif

using namespace dvlc::onboard;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return 0;
  static const std::string file = std::string(DVLC_SOURCE_DIR) + "/config/robots/fuzz.yaml";
  const std::string text(reinterpret_cast<const char*>(data), size);
  RobotConfigOptions opt;
  opt.require_environment = false;
  const auto r = parse_robot_config(text, file, opt);
  for (const auto& e : r.errors) {
    FUZZ_CHECK(!e.empty());
    FUZZ_CHECK(e.find(':') != std::string::npos);
  }
  if (r.ok()) {
    FUZZ_CHECK(!summary(r.config, r.team).empty());
    (void)to_agent_config(r.config, r.team);
  }
  return 0;
}
