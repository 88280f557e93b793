#pragma once
// Room classification of the built-in reasoner, our own rules in the spirit of
// the room-classification contract:
//  - corridor first: one side at least kCorridorAspect times the other and at
//    most kCorridorMaxObjects objects -> Corridor;
//  - sparse areas (<= kSparseMaxObjects objects): a type only when every
//    indicative object is compatible with it and it is the single best;
//    otherwise Unknown;
//  - dense areas (>= kSparseMaxObjects + 1): the dominant type by summed evidence;
//  - office vs meeting room: a computer or laptop makes a workspace an Office;
//    a table with three or more chairs and no computer, a Meeting Room.
// Evidence per object class: its hal room_hint weighs 2, a few secondary
// compatibilities weigh 1 (a sink fits a bathroom, a toilet or a kitchen).
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "onboard/reasoning/contracts.hpp"

namespace dvlc::onboard {

constexpr int kSparseMaxObjects = 5;
constexpr int kCorridorMaxObjects = 4;
constexpr double kCorridorAspect = 3.0;

// (room type, weight) pairs an object class supports; empty for neutral ones.
std::vector<std::pair<std::string, int>> room_evidence(std::string_view object_class);

// "name,x,y" -> the object class it names ("" when not in the vocabulary)
// and the name as written.
std::pair<std::string, std::string> parse_area_object(const std::string& entry);

// The room type for a bag of object classes and an optional footprint
// (width/height 0 = unknown shape). "Unknown" when the rules do not decide.
std::string classify_objects(const std::vector<std::string>& classes, double width = 0, double height = 0);

// One to three sentences: the shape, every object (counted), the inferred type.
std::string describe_area(const AreaObservation& area, const std::string& area_type);

RoomResult classify_area(const AreaObservation& area);

}  // namespace dvlc::onboard
