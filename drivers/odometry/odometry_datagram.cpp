#include "drivers/odometry/odometry_datagram.hpp"

#include <bit>
#include <cmath>
#include <cstring>

namespace dvlc::drivers::odometry {

namespace {
template <class T>
void put(uint8_t* p, T v) {
  uint8_t b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  // Little-endian on the wire whatever the host.
  if constexpr (std::endian::native == std::endian::big)
    for (size_t i = 0; i < sizeof(T); ++i) p[i] = b[sizeof(T) - 1 - i];
  else
    std::memcpy(p, b, sizeof(T));
}
template <class T>
T get(const uint8_t* p) {
  uint8_t b[sizeof(T)];
  if constexpr (std::endian::native == std::endian::big)
    for (size_t i = 0; i < sizeof(T); ++i) b[i] = p[sizeof(T) - 1 - i];
  else
    std::memcpy(b, p, sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}
}  // namespace

const char* decode_result_name(DecodeResult r) {
  switch (r) {
    case DecodeResult::Ok: return "ok";
    case DecodeResult::WrongSize: return "wrong size (expected 52 bytes)";
    case DecodeResult::BadMagic: return "bad magic (expected DVOD)";
    case DecodeResult::BadVersion: return "unsupported version (expected 1)";
    case DecodeResult::NotFinite: return "pose is not finite";
  }
  return "?";
}

std::array<uint8_t, kDatagramSize> encode(const Datagram& d) {
  std::array<uint8_t, kDatagramSize> out{};
  std::memcpy(out.data(), kMagic.data(), 4);
  put<uint16_t>(out.data() + 4, kVersion);
  put<uint16_t>(out.data() + 6, 0);
  put<uint32_t>(out.data() + 8, d.seq);
  put<int64_t>(out.data() + 12, d.time_ns);
  put<double>(out.data() + 20, d.pose.x);
  put<double>(out.data() + 28, d.pose.y);
  put<double>(out.data() + 36, d.pose.z);
  put<double>(out.data() + 44, d.pose.yaw);
  return out;
}

DecodeResult decode(std::span<const uint8_t> b, Datagram& out) {
  if (b.size() != kDatagramSize) return DecodeResult::WrongSize;
  if (std::memcmp(b.data(), kMagic.data(), 4) != 0) return DecodeResult::BadMagic;
  if (get<uint16_t>(b.data() + 4) != kVersion) return DecodeResult::BadVersion;
  Datagram d;
  d.seq = get<uint32_t>(b.data() + 8);
  d.time_ns = get<int64_t>(b.data() + 12);
  d.pose.x = get<double>(b.data() + 20);
  d.pose.y = get<double>(b.data() + 28);
  d.pose.z = get<double>(b.data() + 36);
  d.pose.yaw = get<double>(b.data() + 44);
  for (double v : {d.pose.x, d.pose.y, d.pose.z, d.pose.yaw})
    if (!std::isfinite(v)) return DecodeResult::NotFinite;
  out = d;
  return DecodeResult::Ok;
}

}  // namespace dvlc::drivers::odometry
