#pragma once
// What the built-in reasoner reads off an object's blob beyond its class, as
// a VLM reads appearance, relations and state from the picture: the colour
// attribute painted on it (hal/attribute_colours.hpp), whether it rests on an
// object of another class (the pixels just under it), and the time a clock's
// hands show. Pure functions on hal::Image; boxes as in image_analysis.hpp.
#include <optional>
#include <string>
#include <string_view>

#include "hal/attribute_colours.hpp"
#include "hal/types.hpp"
#include "onboard/reasoning/contracts.hpp"

namespace dvlc::onboard {

// The attribute colour on the blob (its columns, from one blob height above
// it to its bottom), the most frequent one with at least kMinAttributePixels
// pixels; nullopt when none.
constexpr int kMinAttributePixels = 3;
std::optional<std::string> colour_attribute(const hal::Image& img, const BoundingBox& blob);

// The fraction of the pixels in the kSupportRows rows right under the blob
// (its columns) that belong to `support_class`; pixels of the colour band or
// of label ink are not counted. A blob rests on the class when it is at least
// kRestsOnFraction.
constexpr int kSupportRows = 3;
constexpr double kRestsOnFraction = 0.5;
double support_fraction(const hal::Image& img, const BoundingBox& blob, std::string_view support_class);
inline bool rests_on(const hal::Image& img, const BoundingBox& blob, std::string_view support_class) {
  return support_fraction(img, blob, support_class) >= kRestsOnFraction;
}

// The time on a clock's dial inside `blob` (the box of its class-coloured
// ring): the light dial's extent gives its centre and radii (an oblique view
// is an ellipse), the dark pixels far out are the long minute hand, the
// others near the hub the short hour hand. nullopt when there is no dial or
// it is smaller than kMinDialRadius pixels (too far to read: at a 9-pixel
// radius, 3.6 m from a 0.4 m dial, the hour hand was read an hour off; a
// robot that cannot read it yet goes closer).
constexpr int kMinDialRadius = 10;
std::optional<hal::ClockTime> read_clock(const hal::Image& img, const BoundingBox& blob);

}  // namespace dvlc::onboard
