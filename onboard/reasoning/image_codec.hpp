#pragma once
// PNG encoding and decoding of hal::Image (libpng), and base64 for data URLs.
#include <optional>
#include <string>
#include <vector>

#include "hal/types.hpp"

namespace dvlc::onboard {

std::vector<uint8_t> encode_png(const hal::Image& img);
std::optional<hal::Image> decode_png(const std::vector<uint8_t>& bytes);
bool write_png(const std::string& path, const hal::Image& img);
std::string base64_encode(const std::vector<uint8_t>& bytes);
std::optional<std::vector<uint8_t>> base64_decode(const std::string& text);

}  // namespace dvlc::onboard
