#pragma once
// Procedural scenarios: a different building per seed, deterministic for a
// given seed on any platform (own uniform mapping over std::mt19937_64, every
// coordinate rounded to the centimetre). Each generated scenario passes
// validate_scenario() and reachability_problems(); a failed draw is re-drawn.
//   home:     rooms by recursive splitting of a rectangle, doors in the shared
//             walls, some closed, furniture by room type, an object target and
//             sometimes a room (a garage behind a closed door).
//   hospital: a corridor spine with rooms on both sides, one restroom.
//   ruins:    a square of broken walls, hall shells, rubble and survivors.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim_hal/world/scenario.hpp"

namespace dvlc::sim {

enum class WorldKind { Home, Hospital, Ruins };

std::optional<WorldKind> parse_world_kind(std::string_view s);  // home | hospital | ruins
std::string_view world_kind_name(WorldKind k);

struct GeneratorOptions {
  double check_resolution = 0.1;  // raster used for the reachability check
  int max_attempts = 200;         // re-draws before giving up (then throws)
};

Scenario generate_scenario(WorldKind kind, uint64_t seed, const GeneratorOptions& opt = {});

// What keeps a scenario from being fully usable: each room and each success
// object the ground robot (the last robot start, radius `radius`) cannot
// reach with every door open, and for open layouts free space cut off from
// the start. Empty when fine.
std::vector<std::string> reachability_problems(const Scenario& s, double resolution = 0.1, double radius = 0.35);

}  // namespace dvlc::sim
