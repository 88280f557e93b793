#pragma once
// Text-only reasoning (the ablation of the paper's LLM-GR): each camera image
// is replaced by what an object detector says about it, a list of detections
// (class or door part, colour attribute, the class it rests on, box), and
// the images are not sent. A text model reasons over that list; the built-in
// reasoner pictures it back as a schematic image (a flat box per detection,
// the colour as a band above it, the support as a strip under it) and answers
// from that. What the list does not say is lost: a clock's dial and hands.
#include <vector>

#include "hal/types.hpp"
#include "onboard/reasoning/contracts.hpp"

namespace dvlc::onboard {

// {"width", "height", "detections": [{"object", "colour"?, "on"?, "box": [x0, y0, x1, y1], "pixels"}]}
Json describe_image(const hal::Image& img);
// Moves every image of the request into user["image_descriptions"] (one per
// image, an empty image gives null) and clears the images.
void make_text_only(ReasonerRequest& req);
// Schematic pictures of descriptions (empty images for null entries).
std::vector<hal::Image> imagine_images(const Json& descriptions);

}  // namespace dvlc::onboard
