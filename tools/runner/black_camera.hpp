#pragma once
// A camera that delivers black frames (issue 9, fault matrix: a covered lens
// or a dead sensor): the inner camera's frames with the same size and stamps,
// every pixel zero.
#include <algorithm>
#include <cstdint>

#include "hal/sensors.hpp"

namespace dvlc::tools {

class BlackCamera final : public hal::Camera {
 public:
  explicit BlackCamera(hal::Camera& inner) : inner_(inner) {}

  const hal::CameraInfo& info() const override { return inner_.info(); }
  std::optional<hal::Image> latest() override {
    auto img = inner_.latest();
    if (img) {
      std::fill(img->rgb.begin(), img->rgb.end(), uint8_t{0});
      ++frames_;
    }
    return img;
  }
  uint64_t frames() const { return frames_; }

 private:
  hal::Camera& inner_;
  uint64_t frames_ = 0;
};

}  // namespace dvlc::tools
