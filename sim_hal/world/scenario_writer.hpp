#pragma once
// Writes a Scenario as YAML in the contract format of DESIGN.md: one line per
// door, room, object and robot, points in flow style. Numbers are written in
// their shortest exact form, so load(write(s)) gives back s.
#include <string>

#include "sim_hal/world/scenario.hpp"

namespace dvlc::sim {

std::string write_scenario_yaml(const Scenario& s);
// Writes to a file; false (and a reason in *why) when the file cannot be written.
bool write_scenario_file(const Scenario& s, const std::string& path, std::string* why = nullptr);

}  // namespace dvlc::sim
