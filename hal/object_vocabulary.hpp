#pragma once
// The object vocabulary: every class the simulated world can hold, with the
// render colour reserved for it. No wall, floor or ceiling shade uses a
// reserved colour (walls and floors are low-saturation; every class colour is
// saturated), so a camera pixel of a class colour belongs to that class.
// A real camera knows nothing of these colours; the built-in reasoner uses
// them the way a VLM uses its knowledge of what things look like.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace dvlc::hal {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

enum class ObjectKind { Furniture, Item, Person, Vehicle, Obstacle, Fixture };

struct ObjectClass {
  std::string_view name;       // the class id used in scenario files
  std::string_view label;      // how it is written on the image
  Rgb colour;                  // reserved render colour
  double default_height;       // top above floor when the scenario gives none
  double extent;               // vertical extent; mounted objects float
  bool mounted;                // hangs on a wall (clock, whiteboard, tv)
  ObjectKind kind;
  std::string_view room_hint;  // the room type it most indicates, "" if none
};

std::span<const ObjectClass> object_classes();
const ObjectClass* find_object_class(std::string_view name);
// Class whose reserved colour is within `tolerance` of c on every channel.
const ObjectClass* object_class_by_colour(Rgb c, int tolerance = 10);

// Door colours: reserved as well.
constexpr Rgb kClosedDoorColour{150, 75, 0};      // panel of a closed door
constexpr Rgb kDoorHandleColour{255, 215, 40};    // handle on a closed door
constexpr Rgb kOpenDoorColour{60, 180, 255};      // frame of an open door
// True when a colour is saturated enough to be reserved (class or door).
bool is_reserved_colour(Rgb c);

}  // namespace dvlc::hal
