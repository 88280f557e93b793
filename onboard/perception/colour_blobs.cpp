// Blobs of reserved colours in a camera image, and the closed-door check.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "onboard/perception/image_analysis.hpp"
#include "onboard/perception/pixel_components.hpp"

namespace dvlc::onboard {

namespace {

// Palette entry: a class colour or one of the three door colours.
struct PaletteEntry {
  hal::Rgb colour;
  const hal::ObjectClass* cls = nullptr;
  std::string name;
};

const std::vector<PaletteEntry>& palette() {
  static const std::vector<PaletteEntry> entries = [] {
    std::vector<PaletteEntry> p;
    for (const auto& c : hal::object_classes()) p.push_back({c.colour, &c, std::string(c.name)});
    p.push_back({hal::kClosedDoorColour, nullptr, "closed door"});
    p.push_back({hal::kDoorHandleColour, nullptr, "door handle"});
    p.push_back({hal::kOpenDoorColour, nullptr, "open door"});
    return p;
  }();
  return entries;
}

int channel_distance(hal::Rgb a, hal::Rgb b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

// The smallest max-min spread of any palette colour: a pixel whose spread is
// much lower cannot be within tolerance of a reserved colour.
int min_palette_spread() {
  static const int spread = [] {
    int s = 255;
    for (const auto& e : palette()) {
      const auto& c = e.colour;
      s = std::min(s, std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}));
    }
    return s;
  }();
  return spread;
}

// Per-pixel palette index (nearest within tolerance), -1 for none.
std::vector<int8_t> label_pixels(const hal::Image& img, int tolerance) {
  const auto& pal = palette();
  const int reject_below = min_palette_spread() - 2 * tolerance;
  std::vector<int8_t> labels(static_cast<size_t>(img.width) * img.height, -1);
  hal::Rgb last{0, 0, 0};
  int8_t last_label = -1;
  bool have_last = false;
  for (size_t i = 0; i < labels.size(); ++i) {
    const uint8_t* p = img.rgb.data() + 3 * i;
    const hal::Rgb c{p[0], p[1], p[2]};
    if (have_last && c == last) {
      labels[i] = last_label;
      continue;
    }
    int8_t best = -1;
    const int spread = std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b});
    if (spread >= reject_below) {
      int best_d = tolerance + 1;
      for (size_t k = 0; k < pal.size(); ++k) {
        const int d = channel_distance(c, pal[k].colour);
        if (d < best_d) {
          best_d = d;
          best = static_cast<int8_t>(k);
        }
      }
    }
    labels[i] = best;
    last = c;
    last_label = best;
    have_last = true;
  }
  return labels;
}

BoundingBox to_box(const PixelComponent& c) { return {c.u_min, c.v_min, c.u_max + 1, c.v_max + 1}; }

bool valid_image(const hal::Image& img) {
  return !img.empty() && img.width > 0 && img.height > 0 &&
         img.rgb.size() >= static_cast<size_t>(img.width) * img.height * 3;
}

// All blobs of an image (min_pixels 1), largest first.
std::vector<ColourBlob> all_blobs(const hal::Image& img, int tolerance) {
  std::vector<ColourBlob> blobs;
  const auto labels = label_pixels(img, tolerance);
  const auto comps = label_components(labels, img.width, img.height, kBlobMaxGap, 1);
  const auto& pal = palette();
  for (const auto& c : comps) {
    const auto& e = pal[static_cast<size_t>(c.label)];
    blobs.push_back({e.cls, e.name, to_box(c), c.pixels});
  }
  std::stable_sort(blobs.begin(), blobs.end(), [](const ColourBlob& a, const ColourBlob& b) {
    if (a.pixels != b.pixels) return a.pixels > b.pixels;
    if (a.box.y_min != b.box.y_min) return a.box.y_min < b.box.y_min;
    return a.box.x_min < b.box.x_min;
  });
  return blobs;
}

uint64_t pixel_hash(const std::vector<uint8_t>& rgb) {
  uint64_t h = 0x9e3779b97f4a7c15ull ^ rgb.size();
  size_t i = 0;
  for (; i + 8 <= rgb.size(); i += 8) {
    uint64_t w;
    std::memcpy(&w, rgb.data() + i, 8);
    h = (h ^ w) * 0x100000001b3ull;
    h ^= h >> 29;
  }
  for (; i < rgb.size(); ++i) h = (h ^ rgb[i]) * 0x100000001b3ull;
  return h;
}

// One camera image reaches several prompts of a perception round
// (verification, the blocked-door check, the task summary, scene text): the
// blob lists of the last few images are kept per thread and reused when the
// pixels are the same (compared in full, the hash only picks the entry).
struct BlobCacheEntry {
  bool used = false;
  int width = 0, height = 0, tolerance = 0;
  uint64_t hash = 0;
  std::vector<uint8_t> rgb;
  std::vector<ColourBlob> blobs;
};
constexpr size_t kBlobCacheEntries = 8;

const std::vector<ColourBlob>& cached_blobs(const hal::Image& img, int tolerance) {
  thread_local std::array<BlobCacheEntry, kBlobCacheEntries> cache;
  thread_local size_t next = 0;
  const uint64_t h = pixel_hash(img.rgb);
  for (auto& e : cache)
    if (e.used && e.hash == h && e.width == img.width && e.height == img.height && e.tolerance == tolerance &&
        e.rgb == img.rgb)
      return e.blobs;
  BlobCacheEntry& e = cache[next];
  next = (next + 1) % kBlobCacheEntries;
  e.used = true;
  e.width = img.width;
  e.height = img.height;
  e.tolerance = tolerance;
  e.hash = h;
  e.rgb = img.rgb;
  e.blobs = all_blobs(img, tolerance);
  return e.blobs;
}

}  // namespace

// The blobs of at least min_pixels pixels are those of the full list, in the
// same order (the order is by pixel count, then position; equal keys keep
// the order of the components).
std::vector<ColourBlob> find_colour_blobs(const hal::Image& img, int min_pixels, int tolerance) {
  std::vector<ColourBlob> blobs;
  if (!valid_image(img)) return blobs;
  const int keep = std::max(1, min_pixels);
  for (const auto& b : cached_blobs(img, tolerance))
    if (b.pixels >= keep) blobs.push_back(b);
  return blobs;
}

std::optional<DoorSighting> find_closed_door(const hal::Image& img, int min_pixels) {
  const auto blobs = find_colour_blobs(img, 1);
  std::optional<DoorSighting> best;
  for (const auto& b : blobs) {
    if (b.name != "closed door" || b.pixels < min_pixels) continue;
    if (b.box.height() < b.box.width()) continue;  // a doorway is taller than wide
    if (!best || b.pixels > best->pixels) best = DoorSighting{b.box, std::nullopt, b.pixels};
  }
  if (!best) return best;
  // The handle: the largest handle blob whose centre lies inside the panel's box.
  int handle_pixels = 0;
  for (const auto& b : blobs) {
    if (b.name != "door handle") continue;
    const int cu2 = b.box.x_min + b.box.x_max, cv2 = b.box.y_min + b.box.y_max;  // twice the centre
    const auto& p = best->panel;
    if (cu2 < 2 * p.x_min || cu2 > 2 * p.x_max || cv2 < 2 * p.y_min || cv2 > 2 * p.y_max) continue;
    if (b.pixels > handle_pixels) {
      handle_pixels = b.pixels;
      best->handle = b.box;
    }
  }
  return best;
}

}  // namespace dvlc::onboard
