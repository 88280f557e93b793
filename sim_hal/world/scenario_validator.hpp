#pragma once
// Checks a Scenario against the rules of the world: geometry inside the map,
// doors in wall gaps, nothing inside walls, robots starting free, classes of
// the vocabulary, unique names and mission targets that exist. Every problem
// is reported, not just the first.
#include <vector>

#include "sim_hal/world/scenario.hpp"
#include "sim_hal/world/scenario_error.hpp"

namespace dvlc::sim {

constexpr double kRobotRadius = 0.35;       // metres, every robot, for start checks
constexpr double kDoorSnapTolerance = 0.05; // door ends this close to a wall count as on it
constexpr double kDoorHalfThickness = 0.025;

// `lines` (from the loader) gives the line of each field; without it the
// element's own SourceRef line is used. File names come from s.file.
std::vector<ScenarioError> validate_scenario(const Scenario& s, const FieldLines& lines = {});

// The vocabulary class nearest to a misspelt name, "" when none is close.
std::string suggest_object_class(const std::string& name);

}  // namespace dvlc::sim
