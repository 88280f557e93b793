#pragma once
// The mini-map legend (paper, exploration prompt): the colours the renderer
// draws and the exploration prompt explains. A candidate square's red channel
// carries its id (0..kMaxCandidateId) so that its number can be read back from
// the pixels as well as from the printed digits.
#include <cstdint>

#include "hal/object_vocabulary.hpp"

namespace dvlc::onboard::minimap {

constexpr int kWidth = 640;
constexpr int kHeight = 480;
constexpr hal::Rgb kUnknown{255, 255, 255};        // white
constexpr hal::Rgb kExplored{255, 192, 203};       // pink: explored, traversable
constexpr hal::Rgb kWall{0, 0, 0};                 // black: walls, obstacles
constexpr hal::Rgb kSelf{255, 230, 0};             // yellow cross: this robot
constexpr hal::Rgb kTeammate{150, 0, 200};         // purple crosses: teammates
constexpr hal::Rgb kTeammateTarget{0, 90, 255};    // blue circles: teammates' targets
constexpr hal::Rgb kSelfTarget{230, 0, 0};         // red circle: this robot's target
constexpr uint8_t kCandidateGreen = 200;           // numbered green squares: candidates
constexpr int kMaxCandidateId = 99;
constexpr int kCandidateHalfSize = 7;              // pixels
inline hal::Rgb candidate_colour(int id) { return {static_cast<uint8_t>(id), kCandidateGreen, 0}; }
inline bool is_candidate_pixel(hal::Rgb c) { return c.g == kCandidateGreen && c.b == 0 && c.r <= kMaxCandidateId; }

}  // namespace dvlc::onboard::minimap
