#include "onboard/reasoning/bbox_format.hpp"

#include <algorithm>
#include <cmath>

namespace dvlc::onboard {

std::string_view bbox_format_name(BboxFormat f) {
  switch (f) {
    case BboxFormat::Pixels: return "pixels";
    case BboxFormat::PixelsResized: return "pixels_resized";
    case BboxFormat::Norm1000: return "norm1000";
  }
  return "pixels";
}

std::optional<BboxFormat> bbox_format_from_name(std::string_view name) {
  if (name == "pixels") return BboxFormat::Pixels;
  if (name == "pixels_resized") return BboxFormat::PixelsResized;
  if (name == "norm1000") return BboxFormat::Norm1000;
  return std::nullopt;
}

PixelSize resized_input_size(int w, int h, const ResizePolicy& p) {
  if (p.fixed_width > 0 && p.fixed_height > 0) return {p.fixed_width, p.fixed_height};
  if (w <= 0 || h <= 0) return {w, h};
  const double f = std::max(1, p.factor);
  // Each side to the nearest multiple of the factor (at least one factor),
  // then scaled down or up as a whole to respect the pixel budget.
  double hb = std::max(f, std::round(h / f) * f);
  double wb = std::max(f, std::round(w / f) * f);
  if (hb * wb > static_cast<double>(p.max_pixels)) {
    const double beta = std::sqrt(static_cast<double>(h) * w / static_cast<double>(p.max_pixels));
    hb = std::max(f, std::floor(h / beta / f) * f);
    wb = std::max(f, std::floor(w / beta / f) * f);
  } else if (hb * wb < static_cast<double>(p.min_pixels)) {
    const double beta = std::sqrt(static_cast<double>(p.min_pixels) / (static_cast<double>(h) * w));
    hb = std::ceil(h * beta / f) * f;
    wb = std::ceil(w * beta / f) * f;
  }
  return {static_cast<int>(wb), static_cast<int>(hb)};
}

double to_image_x(double x, int w, int h, BboxFormat f, const ResizePolicy& p) {
  switch (f) {
    case BboxFormat::Pixels: return x;
    case BboxFormat::Norm1000: return x * w / 1000.0;
    case BboxFormat::PixelsResized: {
      const PixelSize s = resized_input_size(w, h, p);
      return s.width > 0 ? x * w / s.width : x;
    }
  }
  return x;
}

double to_image_y(double y, int w, int h, BboxFormat f, const ResizePolicy& p) {
  switch (f) {
    case BboxFormat::Pixels: return y;
    case BboxFormat::Norm1000: return y * h / 1000.0;
    case BboxFormat::PixelsResized: {
      const PixelSize s = resized_input_size(w, h, p);
      return s.height > 0 ? y * h / s.height : y;
    }
  }
  return y;
}

Json convert_reply_boxes(PromptType t, Json reply, int w, int h, BboxFormat f, const ResizePolicy& p) {
  if (t != PromptType::Grounding && t != PromptType::BlockedDoor) return reply;
  if (!reply.is_object()) return reply;
  auto it = reply.find("bounding_box");
  if (it == reply.end() || !it->is_array() || it->size() != 4) return reply;
  for (const auto& v : *it)
    if (!v.is_number()) return reply;  // the validator reports it
  Json out = Json::array();
  for (size_t i = 0; i < 4; ++i) {
    const double v = (*it)[i].get<double>();
    if (!std::isfinite(v) || std::abs(v) > 1e7) return reply;
    const double c = (i % 2 == 0) ? to_image_x(v, w, h, f, p) : to_image_y(v, w, h, f, p);
    out.push_back(static_cast<int64_t>(std::llround(c)));
  }
  *it = std::move(out);
  return reply;
}

}  // namespace dvlc::onboard
