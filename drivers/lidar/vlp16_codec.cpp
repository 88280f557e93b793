#include "drivers/lidar/vlp16_codec.hpp"

#include <cmath>

namespace dvlc::drivers::vlp16 {

namespace {

constexpr int kMaxBlockGap = 500;  // 5 deg between blocks: beyond that the gap is not trusted

uint16_t rd16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
uint32_t rd32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) | (static_cast<uint32_t>(p[2]) << 16) |
         (static_cast<uint32_t>(p[3]) << 24);
}
void wr16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v & 0xFF);
  p[1] = static_cast<uint8_t>(v >> 8);
}
void wr32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>((v >> (8 * i)) & 0xFF);
}

int block_gap(const Packet& p, int block) {
  auto gap = [&](int a, int b) { return (p.blocks[b].azimuth - p.blocks[a].azimuth + 36000) % 36000; };
  const int g = block + 1 < kBlocks ? gap(block, block + 1) : gap(kBlocks - 2, kBlocks - 1);
  return g <= kMaxBlockGap ? g : 0;
}

struct Trig {
  std::array<double, kLasers> cos_w{}, sin_w{};
  Trig() {
    for (int i = 0; i < kLasers; ++i) {
      const double w = kLaserElevationDeg[i] * M_PI / 180.0;
      cos_w[i] = std::cos(w);
      sin_w[i] = std::sin(w);
    }
  }
};
const Trig& trig() {
  static const Trig t;
  return t;
}

}  // namespace

const char* decode_result_name(DecodeResult r) {
  switch (r) {
    case DecodeResult::Ok: return "ok";
    case DecodeResult::WrongSize: return "wrong size (not 1206 bytes)";
    case DecodeResult::BadFlag: return "block flag is not FF EE";
    case DecodeResult::BadAzimuth: return "azimuth above 35999";
  }
  return "?";
}

DecodeResult decode_packet(std::span<const uint8_t> bytes, Packet& out) {
  if (bytes.size() != kPacketSize) return DecodeResult::WrongSize;
  for (int b = 0; b < kBlocks; ++b) {
    const uint8_t* blk = bytes.data() + b * kBlockSize;
    if (blk[0] != kFlagByte0 || blk[1] != kFlagByte1) return DecodeResult::BadFlag;
    Block& o = out.blocks[b];
    o.azimuth = rd16(blk + 2);
    if (o.azimuth >= 36000) return DecodeResult::BadAzimuth;
    for (int r = 0; r < kReturnsPerBlock; ++r) {
      const uint8_t* ret = blk + 4 + 3 * r;
      o.returns[r].distance = rd16(ret);
      o.returns[r].reflectivity = ret[2];
    }
  }
  const uint8_t* tail = bytes.data() + kBlocks * kBlockSize;
  out.timestamp_us = rd32(tail);
  out.return_mode = tail[4];
  out.product_id = tail[5];
  return DecodeResult::Ok;
}

std::array<uint8_t, kPacketSize> encode_packet(const Packet& p) {
  std::array<uint8_t, kPacketSize> out{};
  for (int b = 0; b < kBlocks; ++b) {
    uint8_t* blk = out.data() + b * kBlockSize;
    blk[0] = kFlagByte0;
    blk[1] = kFlagByte1;
    wr16(blk + 2, static_cast<uint16_t>(p.blocks[b].azimuth % 36000));
    for (int r = 0; r < kReturnsPerBlock; ++r) {
      uint8_t* ret = blk + 4 + 3 * r;
      wr16(ret, p.blocks[b].returns[r].distance);
      ret[2] = p.blocks[b].returns[r].reflectivity;
    }
  }
  uint8_t* tail = out.data() + kBlocks * kBlockSize;
  wr32(tail, p.timestamp_us);
  tail[4] = p.return_mode;
  tail[5] = p.product_id;
  return out;
}

uint16_t firing_azimuth(const Packet& p, int block, int seq) {
  const int az = p.blocks[block].azimuth;
  if (seq == 0) return static_cast<uint16_t>(az);
  return static_cast<uint16_t>((az + block_gap(p, block) / 2) % 36000);
}

bool to_point(const Packet& p, int block, int ret, Point& out) {
  const Return& r = p.blocks[block].returns[ret];
  if (r.distance == 0) return false;
  const int seq = ret / kLasers;
  const int laser = ret % kLasers;
  const double az_deg = firing_azimuth(p, block, seq) * 0.01;
  const double a = az_deg * M_PI / 180.0;
  const double d = r.distance * kDistanceUnit;
  const double xy = d * trig().cos_w[laser];
  out.x = static_cast<float>(xy * std::cos(a));
  out.y = static_cast<float>(-xy * std::sin(a));
  out.z = static_cast<float>(d * trig().sin_w[laser]);
  out.distance = static_cast<float>(d);
  out.azimuth_deg = static_cast<float>(az_deg);
  out.laser = static_cast<uint8_t>(laser);
  out.ring = static_cast<uint8_t>(laser_to_ring(laser));
  out.reflectivity = r.reflectivity;
  out.block = static_cast<uint8_t>(block);
  out.sequence = static_cast<uint8_t>(seq);
  return true;
}

void packet_points(const Packet& p, std::vector<Point>& out) {
  Point pt;
  for (int b = 0; b < kBlocks; ++b)
    for (int r = 0; r < kReturnsPerBlock; ++r)
      if (to_point(p, b, r, pt)) out.push_back(pt);
}

}  // namespace dvlc::drivers::vlp16
