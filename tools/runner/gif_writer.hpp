#pragma once
// An animated GIF from RGB frames (giflib), with a fixed 6x7x6 colour cube
// palette: good enough for maps and tracks, and cheap.
#include <memory>
#include <string>

#include "hal/types.hpp"

namespace dvlc::tools {

class GifWriter {
 public:
  GifWriter(const std::string& path, int width, int height, int delay_cs);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;
  bool ok() const { return ok_; }
  // Frames of another size are scaled (nearest) to the GIF's size.
  bool add_frame(const hal::Image& frame);
  bool close();
  int frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool ok_ = false;
  int frames_ = 0;
};

}  // namespace dvlc::tools
