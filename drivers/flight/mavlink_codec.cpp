#include "drivers/flight/mavlink_codec.hpp"

#include <bit>
#include <cstring>

namespace dvlc::drivers::mavlink {

namespace {

// CRC_EXTRA and lengths as in common.xml's generated headers (checked
// against the MAVLink C library's MAVLINK_MSG_ID_*_CRC / _LEN).
constexpr MessageSpec kMessages[] = {
    {kMsgHeartbeat, 50, 9, "HEARTBEAT"},
    {kMsgLocalPositionNed, 185, 28, "LOCAL_POSITION_NED"},
    {kMsgCommandLong, 152, 33, "COMMAND_LONG"},
    {kMsgSetPositionTargetLocalNed, 143, 53, "SET_POSITION_TARGET_LOCAL_NED"},
};

class Writer {
 public:
  explicit Writer(uint8_t* p) : p_(p) {}
  void u8(uint8_t v) { *p_++ = v; }
  void u16(uint16_t v) {
    u8(static_cast<uint8_t>(v));
    u8(static_cast<uint8_t>(v >> 8));
  }
  void u32(uint32_t v) {
    u16(static_cast<uint16_t>(v));
    u16(static_cast<uint16_t>(v >> 16));
  }
  void f32(float v) { u32(std::bit_cast<uint32_t>(v)); }

 private:
  uint8_t* p_;
};

class Reader {
 public:
  explicit Reader(const uint8_t* p) : p_(p) {}
  uint8_t u8() { return *p_++; }
  uint16_t u16() {
    const uint16_t lo = u8();
    return static_cast<uint16_t>(lo | (u8() << 8));
  }
  uint32_t u32() {
    const uint32_t lo = u16();
    return lo | (static_cast<uint32_t>(u16()) << 16);
  }
  float f32() { return std::bit_cast<float>(u32()); }

 private:
  const uint8_t* p_;
};

// The payload of a frame holding message `id`, or null.
const uint8_t* payload_of(const Frame& f, uint32_t id) {
  const MessageSpec* s = find_message(id);
  if (f.msgid != id || !s || f.payload.size() < s->length) return nullptr;
  return f.payload.data();
}

}  // namespace

const MessageSpec* find_message(uint32_t id) {
  for (const auto& m : kMessages)
    if (m.id == id) return &m;
  return nullptr;
}

uint16_t crc_accumulate(uint8_t byte, uint16_t crc) {
  uint8_t tmp = byte ^ static_cast<uint8_t>(crc & 0xFF);
  tmp ^= static_cast<uint8_t>(tmp << 4);
  return static_cast<uint16_t>((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4));
}

uint16_t crc16(std::span<const uint8_t> bytes, uint16_t crc) {
  for (uint8_t b : bytes) crc = crc_accumulate(b, crc);
  return crc;
}

std::vector<uint8_t> encode_frame(const Header& h, uint32_t msgid, std::span<const uint8_t> payload) {
  const MessageSpec* spec = find_message(msgid);
  if (!spec || payload.size() > kMaxPayload) return {};
  size_t n = payload.size();
  while (n > 1 && payload[n - 1] == 0) --n;  // MAVLink 2 truncation; the first byte stays
  std::vector<uint8_t> f(kHeaderSizeV2 + n + kChecksumSize);
  f[0] = kStxV2;
  f[1] = static_cast<uint8_t>(n);
  f[2] = 0;  // incompat_flags: unsigned
  f[3] = 0;  // compat_flags
  f[4] = h.seq;
  f[5] = h.sysid;
  f[6] = h.compid;
  f[7] = static_cast<uint8_t>(msgid);
  f[8] = static_cast<uint8_t>(msgid >> 8);
  f[9] = static_cast<uint8_t>(msgid >> 16);
  if (n) std::memcpy(f.data() + kHeaderSizeV2, payload.data(), n);
  uint16_t crc = crc16(std::span<const uint8_t>(f.data() + 1, kHeaderSizeV2 - 1 + n));
  crc = crc_accumulate(spec->crc_extra, crc);
  f[kHeaderSizeV2 + n] = static_cast<uint8_t>(crc);
  f[kHeaderSizeV2 + n + 1] = static_cast<uint8_t>(crc >> 8);
  return f;
}

const char* decode_result_name(DecodeResult r) {
  switch (r) {
    case DecodeResult::Ok: return "ok";
    case DecodeResult::NeedMore: return "need more bytes";
    case DecodeResult::BadMagic: return "not a frame start (0xFD / 0xFE)";
    case DecodeResult::UnknownMessage: return "message id without a known CRC_EXTRA";
    case DecodeResult::BadChecksum: return "bad checksum";
    case DecodeResult::UnsupportedFlags: return "unsupported incompat_flags";
  }
  return "?";
}

DecodeResult decode_frame(std::span<const uint8_t> b, Frame& out, size_t& frame_size) {
  frame_size = 0;
  if (b.empty()) return DecodeResult::NeedMore;
  const bool v2 = b[0] == kStxV2;
  if (!v2 && b[0] != kStxV1) return DecodeResult::BadMagic;
  const size_t header = v2 ? kHeaderSizeV2 : kHeaderSizeV1;
  if (b.size() < header) return DecodeResult::NeedMore;
  const size_t len = b[1];
  const uint8_t incompat = v2 ? b[2] : 0;
  frame_size = header + len + kChecksumSize + ((incompat & kIncompatSigned) ? kSignatureSize : 0);
  if (b.size() < frame_size) return DecodeResult::NeedMore;
  const uint32_t msgid = v2 ? (b[7] | (b[8] << 8) | (static_cast<uint32_t>(b[9]) << 16)) : b[5];
  const MessageSpec* spec = find_message(msgid);
  if (!spec) return DecodeResult::UnknownMessage;
  uint16_t crc = crc16(b.subspan(1, header - 1 + len));
  crc = crc_accumulate(spec->crc_extra, crc);
  const uint16_t sent = static_cast<uint16_t>(b[header + len] | (b[header + len + 1] << 8));
  if (crc != sent) return DecodeResult::BadChecksum;
  if (incompat & ~kIncompatSigned) return DecodeResult::UnsupportedFlags;
  out.version = v2 ? 2 : 1;
  out.incompat_flags = incompat;
  out.compat_flags = v2 ? b[3] : 0;
  out.seq = v2 ? b[4] : b[2];
  out.sysid = v2 ? b[5] : b[3];
  out.compid = v2 ? b[6] : b[4];
  out.msgid = msgid;
  out.payload.assign(b.begin() + header, b.begin() + header + len);
  if (out.payload.size() < spec->length) out.payload.resize(spec->length, 0);
  return DecodeResult::Ok;
}

std::array<uint8_t, 9> pack(const Heartbeat& m) {
  std::array<uint8_t, 9> p{};
  Writer w(p.data());
  w.u32(m.custom_mode);
  w.u8(m.type);
  w.u8(m.autopilot);
  w.u8(m.base_mode);
  w.u8(m.system_status);
  w.u8(m.mavlink_version);
  return p;
}

std::array<uint8_t, 28> pack(const LocalPositionNed& m) {
  std::array<uint8_t, 28> p{};
  Writer w(p.data());
  w.u32(m.time_boot_ms);
  for (float v : {m.x, m.y, m.z, m.vx, m.vy, m.vz}) w.f32(v);
  return p;
}

std::array<uint8_t, 33> pack(const CommandLong& m) {
  std::array<uint8_t, 33> p{};
  Writer w(p.data());
  for (float v : m.param) w.f32(v);
  w.u16(m.command);
  w.u8(m.target_system);
  w.u8(m.target_component);
  w.u8(m.confirmation);
  return p;
}

std::array<uint8_t, 53> pack(const SetPositionTargetLocalNed& m) {
  std::array<uint8_t, 53> p{};
  Writer w(p.data());
  w.u32(m.time_boot_ms);
  for (float v : {m.x, m.y, m.z, m.vx, m.vy, m.vz, m.afx, m.afy, m.afz, m.yaw, m.yaw_rate}) w.f32(v);
  w.u16(m.type_mask);
  w.u8(m.target_system);
  w.u8(m.target_component);
  w.u8(m.coordinate_frame);
  return p;
}

std::vector<uint8_t> encode(const Header& h, const Heartbeat& m) { return encode_frame(h, kMsgHeartbeat, pack(m)); }
std::vector<uint8_t> encode(const Header& h, const LocalPositionNed& m) {
  return encode_frame(h, kMsgLocalPositionNed, pack(m));
}
std::vector<uint8_t> encode(const Header& h, const CommandLong& m) { return encode_frame(h, kMsgCommandLong, pack(m)); }
std::vector<uint8_t> encode(const Header& h, const SetPositionTargetLocalNed& m) {
  return encode_frame(h, kMsgSetPositionTargetLocalNed, pack(m));
}

bool unpack(const Frame& f, Heartbeat& out) {
  const uint8_t* p = payload_of(f, kMsgHeartbeat);
  if (!p) return false;
  Reader r(p);
  out.custom_mode = r.u32();
  out.type = r.u8();
  out.autopilot = r.u8();
  out.base_mode = r.u8();
  out.system_status = r.u8();
  out.mavlink_version = r.u8();
  return true;
}

bool unpack(const Frame& f, LocalPositionNed& out) {
  const uint8_t* p = payload_of(f, kMsgLocalPositionNed);
  if (!p) return false;
  Reader r(p);
  out.time_boot_ms = r.u32();
  for (float* v : {&out.x, &out.y, &out.z, &out.vx, &out.vy, &out.vz}) *v = r.f32();
  return true;
}

bool unpack(const Frame& f, CommandLong& out) {
  const uint8_t* p = payload_of(f, kMsgCommandLong);
  if (!p) return false;
  Reader r(p);
  for (float& v : out.param) v = r.f32();
  out.command = r.u16();
  out.target_system = r.u8();
  out.target_component = r.u8();
  out.confirmation = r.u8();
  return true;
}

bool unpack(const Frame& f, SetPositionTargetLocalNed& out) {
  const uint8_t* p = payload_of(f, kMsgSetPositionTargetLocalNed);
  if (!p) return false;
  Reader r(p);
  out.time_boot_ms = r.u32();
  for (float* v : {&out.x, &out.y, &out.z, &out.vx, &out.vy, &out.vz, &out.afx, &out.afy, &out.afz, &out.yaw,
                   &out.yaw_rate})
    *v = r.f32();
  out.type_mask = r.u16();
  out.target_system = r.u8();
  out.target_component = r.u8();
  out.coordinate_frame = r.u8();
  return true;
}

}  // namespace dvlc::drivers::mavlink
