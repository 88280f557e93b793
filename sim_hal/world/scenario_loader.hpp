#pragma once
// Loading the scenario file of DESIGN.md with yaml-cpp. The loader reads the
// contract fields exactly (plus the optional object extras yaw, color and
// shows), then runs validate_scenario(), and reports every problem it finds,
// each as "file:line: field: message".
#include <optional>
#include <string>
#include <vector>

#include "sim_hal/world/scenario.hpp"
#include "sim_hal/world/scenario_error.hpp"

namespace dvlc::sim {

struct LoadResult {
  Scenario scenario;                  // complete when ok(); partial otherwise
  std::vector<ScenarioError> errors;  // every problem, in file order
  FieldLines lines;                   // where each field was written

  bool ok() const { return errors.empty(); }
  // All errors, one "file:line: field: message" a line.
  std::string error_text() const;
};

// Reads and validates a file. A missing or unreadable file is one error.
LoadResult load_scenario_file(const std::string& path);
// The same on text already in memory; `filename` is used in the messages.
LoadResult load_scenario_text(const std::string& text, const std::string& filename = "<text>");

// Where scenarios are looked for by name, in order: every folder of
// $DVLC_SCENARIOS (colon separated), ./config/scenarios, <dir of the running
// executable>/../share/dvlc/config/scenarios, and the source tree's
// config/scenarios.
std::vector<std::string> default_scenario_dirs();
// `home` -> <dir>/home.yaml for the first dir that has it; an existing path is
// returned as is. nullopt when nothing is found.
std::optional<std::string> resolve_scenario(const std::string& name_or_path,
                                            const std::vector<std::string>& search_dirs = default_scenario_dirs());

}  // namespace dvlc::sim
