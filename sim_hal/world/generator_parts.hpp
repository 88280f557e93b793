#pragma once
// Internal to the world generator: one drawing function per kind and the
// helpers they share. A drawing function may return nullopt when the draw
// did not work out; the caller re-draws with the next attempt.
#include <optional>
#include <string>
#include <vector>

#include "sim_hal/world/furnisher.hpp"
#include "sim_hal/world/generator_rng.hpp"
#include "sim_hal/world/scenario.hpp"

namespace dvlc::sim::gen {

std::optional<Scenario> draw_home(GeneratorRng& rng);
std::optional<Scenario> draw_hospital(GeneratorRng& rng);
std::optional<Scenario> draw_ruins(GeneratorRng& rng);

// A door in a straight wall line: the line from `lo` to `hi` at fixed
// coordinate `at`, vertical (x = at) or horizontal (y = at).
struct Opening {
  double from = 0, to = 0;  // along the line
  std::string door_id;      // "" for a plain opening without a door
  DoorState state = DoorState::Open;
};
struct WallLine {
  bool vertical = false;
  double at = 0, lo = 0, hi = 0;
  std::vector<Opening> openings;
};
// Adds the wall pieces between the openings and a door for each opening with an id.
void emit_wall_line(Scenario& s, const WallLine& line);

// Three robot starts around c (two drones side by side, the manipulator
// behind), facing `yaw`.
void place_robots(Scenario& s, Vec2 c, double yaw);

// Capitalised verb phrase for a search: "Find", "Locate", "Look for", ...
std::string search_verb(GeneratorRng& rng);
// Lower-case room name from a type: "Living Room" -> "living_room".
std::string slug(const std::string& type);

// Rounds every coordinate to the centimetre.
void round_scenario(Scenario& s);

}  // namespace dvlc::sim::gen
