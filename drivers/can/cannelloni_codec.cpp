#include "drivers/can/cannelloni_codec.hpp"

#include <algorithm>

namespace dvlc::drivers {

std::size_t cannelloni_frame_size(const hal::CanFrame& f) {
  return 4 + 1 + (f.fd ? 1 : 0) + (f.rtr ? 0 : f.len);
}

std::size_t encode_cannelloni(std::span<const hal::CanFrame> frames, uint8_t seq_no, std::span<uint8_t> out,
                              std::size_t& encoded) {
  encoded = 0;
  if (out.size() < kCannelloniHeaderSize) return 0;
  std::size_t pos = kCannelloniHeaderSize;
  for (const auto& f : frames) {
    const std::size_t len = std::min<std::size_t>(f.len, f.max_len());
    hal::CanFrame g = f;
    g.len = static_cast<uint8_t>(len);
    if (pos + cannelloni_frame_size(g) > out.size()) break;
    const uint32_t w = g.wire_id();
    out[pos++] = static_cast<uint8_t>(w >> 24);
    out[pos++] = static_cast<uint8_t>(w >> 16);
    out[pos++] = static_cast<uint8_t>(w >> 8);
    out[pos++] = static_cast<uint8_t>(w);
    out[pos++] = static_cast<uint8_t>(len | (g.fd ? kCannelloniFdFlag : 0));
    if (g.fd) out[pos++] = g.brs ? kCanFdBrsFlag : 0;
    if (!g.rtr) {
      std::copy_n(g.data.begin(), len, out.begin() + static_cast<std::ptrdiff_t>(pos));
      pos += len;
    }
    ++encoded;
  }
  out[0] = kCannelloniVersion;
  out[1] = kCannelloniOpData;
  out[2] = seq_no;
  out[3] = static_cast<uint8_t>(encoded >> 8);
  out[4] = static_cast<uint8_t>(encoded);
  return pos;
}

std::vector<uint8_t> encode_cannelloni(std::span<const hal::CanFrame> frames, uint8_t seq_no) {
  std::size_t total = kCannelloniHeaderSize;
  for (const auto& f : frames) total += cannelloni_frame_size(f);
  std::vector<uint8_t> out(total);
  std::size_t n = 0;
  out.resize(encode_cannelloni(frames, seq_no, out, n));
  return out;
}

CannelloniPacket decode_cannelloni(std::span<const uint8_t> p) {
  CannelloniPacket r;
  if (p.size() < kCannelloniHeaderSize) {
    r.error = "packet shorter than the 5-byte header";
    return r;
  }
  if (p[0] != kCannelloniVersion) {
    r.error = "unsupported cannelloni version " + std::to_string(p[0]) + " (expected 2)";
    return r;
  }
  if (p[1] != kCannelloniOpData) {
    r.error = "not a DATA packet (op_code " + std::to_string(p[1]) + ")";
    return r;
  }
  r.seq_no = p[2];
  const std::size_t count = (static_cast<std::size_t>(p[3]) << 8) | p[4];
  std::size_t pos = kCannelloniHeaderSize;
  for (std::size_t i = 0; i < count; ++i) {
    if (pos + 5 > p.size()) {
      r.error = "truncated frame header in frame " + std::to_string(i);
      return r;
    }
    hal::CanFrame f;
    const uint32_t w = (static_cast<uint32_t>(p[pos]) << 24) | (static_cast<uint32_t>(p[pos + 1]) << 16) |
                       (static_cast<uint32_t>(p[pos + 2]) << 8) | p[pos + 3];
    f.set_wire_id(w);
    const uint8_t lenbyte = p[pos + 4];
    pos += 5;
    f.fd = (lenbyte & kCannelloniFdFlag) != 0;
    f.len = lenbyte & static_cast<uint8_t>(~kCannelloniFdFlag);
    if (f.fd) {
      if (pos + 1 > p.size()) {
        r.error = "truncated FD flags in frame " + std::to_string(i);
        return r;
      }
      f.brs = (p[pos++] & kCanFdBrsFlag) != 0;
    }
    if (f.len > f.max_len()) {
      r.error = "frame " + std::to_string(i) + " length " + std::to_string(f.len) + " too large";
      return r;
    }
    if (!f.rtr) {
      if (pos + f.len > p.size()) {
        r.error = "truncated data in frame " + std::to_string(i);
        return r;
      }
      std::copy_n(p.begin() + static_cast<std::ptrdiff_t>(pos), f.len, f.data.begin());
      pos += f.len;
    }
    r.frames.push_back(f);
  }
  r.ok = true;
  return r;
}

}  // namespace dvlc::drivers
