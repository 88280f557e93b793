#include "tools/runner/gif_writer.hpp"

#include <gif_lib.h>

#include <cstring>
#include <vector>

namespace dvlc::tools {

namespace {
constexpr int kR = 6, kG = 7, kB = 6;  // 252 colours
inline uint8_t level(int v, int n) { return static_cast<uint8_t>((v * (n - 1) + 127) / 255); }
}  // namespace

struct GifWriter::Impl {
  GifFileType* gif = nullptr;
  int width = 0, height = 0, delay = 10;
  std::vector<GifByteType> line;
};

GifWriter::GifWriter(const std::string& path, int width, int height, int delay_cs) : impl_(std::make_unique<Impl>()) {
  impl_->width = width;
  impl_->height = height;
  impl_->delay = delay_cs;
  int err = 0;
  impl_->gif = EGifOpenFileName(path.c_str(), false, &err);
  if (!impl_->gif) return;
  ColorMapObject* cmap = GifMakeMapObject(256, nullptr);
  for (int i = 0; i < 256; ++i) cmap->Colors[i] = {0, 0, 0};
  for (int r = 0; r < kR; ++r)
    for (int g = 0; g < kG; ++g)
      for (int b = 0; b < kB; ++b) {
        const int i = (r * kG + g) * kB + b;
        cmap->Colors[i] = {static_cast<GifByteType>(r * 255 / (kR - 1)), static_cast<GifByteType>(g * 255 / (kG - 1)),
                           static_cast<GifByteType>(b * 255 / (kB - 1))};
      }
  EGifSetGifVersion(impl_->gif, true);
  ok_ = EGifPutScreenDesc(impl_->gif, width, height, 8, 0, cmap) == GIF_OK;
  GifFreeMapObject(cmap);
  // Loop forever (NETSCAPE2.0 application extension).
  const unsigned char nsle[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
  const unsigned char sub[] = {1, 0, 0};
  ok_ = ok_ && EGifPutExtensionLeader(impl_->gif, APPLICATION_EXT_FUNC_CODE) == GIF_OK &&
        EGifPutExtensionBlock(impl_->gif, sizeof(nsle), nsle) == GIF_OK &&
        EGifPutExtensionBlock(impl_->gif, sizeof(sub), sub) == GIF_OK && EGifPutExtensionTrailer(impl_->gif) == GIF_OK;
  impl_->line.resize(width);
}

GifWriter::~GifWriter() { close(); }

bool GifWriter::add_frame(const hal::Image& f) {
  if (!ok_ || f.empty()) return false;
  auto* gif = impl_->gif;
  GraphicsControlBlock gcb{};
  gcb.DelayTime = impl_->delay;
  gcb.TransparentColor = NO_TRANSPARENT_COLOR;
  GifByteType ext[4];
  const size_t n = EGifGCBToExtension(&gcb, ext);
  if (EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(n), ext) != GIF_OK) return ok_ = false;
  if (EGifPutImageDesc(gif, 0, 0, impl_->width, impl_->height, false, nullptr) != GIF_OK) return ok_ = false;
  for (int v = 0; v < impl_->height; ++v) {
    const int sv = v * f.height / impl_->height;
    for (int u = 0; u < impl_->width; ++u) {
      const uint8_t* p = f.at(u * f.width / impl_->width, sv);
      impl_->line[u] = static_cast<GifByteType>((level(p[0], kR) * kG + level(p[1], kG)) * kB + level(p[2], kB));
    }
    if (EGifPutLine(gif, impl_->line.data(), impl_->width) != GIF_OK) return ok_ = false;
  }
  ++frames_;
  return true;
}

bool GifWriter::close() {
  if (!impl_ || !impl_->gif) return false;
  int err = 0;
  const bool r = EGifCloseFile(impl_->gif, &err) == GIF_OK;
  impl_->gif = nullptr;
  return r && ok_;
}

}  // namespace dvlc::tools
