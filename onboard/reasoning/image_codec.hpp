#pragma once
// PNG (libpng) and JPEG (OpenCV's imgcodecs, kept out of this header)
// encoding and decoding of hal::Image (8-bit RGB), and base64 for data URLs.
#include <optional>
#include <string>
#include <vector>

#include "hal/types.hpp"

namespace dvlc::onboard {

std::vector<uint8_t> encode_png(const hal::Image& img);
std::optional<hal::Image> decode_png(const std::vector<uint8_t>& bytes);
bool write_png(const std::string& path, const hal::Image& img);
// quality 1..100; empty when the image is empty or cannot be encoded.
std::vector<uint8_t> encode_jpeg(const hal::Image& img, int quality = 90);
// Any baseline or progressive JPEG, converted to RGB; nullopt when it is not one.
std::optional<hal::Image> decode_jpeg(const std::vector<uint8_t>& bytes);
std::string base64_encode(const std::vector<uint8_t>& bytes);
std::optional<std::vector<uint8_t>> base64_decode(const std::string& text);

}  // namespace dvlc::onboard
