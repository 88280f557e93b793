#pragma once
// Bounding-box conventions of vision-language models, converted to pixels of
// our own image before a reply is validated:
//   pixels          absolute pixels of the image we sent;
//   pixels_resized  absolute pixels of the image as the model's processor
//                   resized it (Qwen2.5-VL "smart resize": each side rounded
//                   to a multiple of `factor`, the area kept within
//                   [min_pixels, max_pixels]), or of a fixed input size;
//   norm1000        coordinates normalised to 0..1000 (Qwen2-VL, CogVLM,
//                   several hosted models).
// Numbers are rounded to integers; anything that is not a number is left
// for the validator to reject.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "onboard/reasoning/contracts.hpp"

namespace dvlc::onboard {

enum class BboxFormat { Pixels, PixelsResized, Norm1000 };

std::string_view bbox_format_name(BboxFormat f);
std::optional<BboxFormat> bbox_format_from_name(std::string_view name);

struct ResizePolicy {
  int factor = 28;                      // Qwen2.5-VL: patch 14 x merge 2
  int64_t min_pixels = 56 * 56;         // its processor's defaults
  int64_t max_pixels = 12845056;        // 28 * 28 * 16384
  int fixed_width = 0, fixed_height = 0;  // > 0: a fixed input size instead
};

struct PixelSize {
  int width = 0, height = 0;
};

// The size the model saw for an image of w x h (Qwen2.5-VL smart resize).
PixelSize resized_input_size(int w, int h, const ResizePolicy& p);

// One coordinate pair converted to pixels of a w x h image.
double to_image_x(double x, int w, int h, BboxFormat f, const ResizePolicy& p);
double to_image_y(double y, int w, int h, BboxFormat f, const ResizePolicy& p);

// The reply with its "bounding_box" (grounding, blocked door) converted to
// pixels of a w x h image; other prompt types are returned unchanged.
Json convert_reply_boxes(PromptType t, Json reply, int w, int h, BboxFormat f, const ResizePolicy& p);

}  // namespace dvlc::onboard
