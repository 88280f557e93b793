#include "sim_hal/server/sim_wire.hpp"

#include <zlib.h>

#include <cmath>
#include <cstring>

namespace dvlc::sim {

namespace {

class Writer {
 public:
  template <class T>
  void put(T v) {
    const size_t n = out.size();
    out.resize(n + sizeof(T));
    std::memcpy(out.data() + n, &v, sizeof(T));
  }
  void f64(double v) { put<double>(v); }
  void str(const std::string& s) {
    put<uint32_t>(static_cast<uint32_t>(s.size()));
    out.insert(out.end(), s.begin(), s.end());
  }
  void bytes(const std::vector<uint8_t>& b) {
    put<uint32_t>(static_cast<uint32_t>(b.size()));
    out.insert(out.end(), b.begin(), b.end());
  }
  std::vector<uint8_t> out;
};

class Reader {
 public:
  explicit Reader(const std::vector<uint8_t>& p) : p_(p) {}
  template <class T>
  T get() {
    T v{};
    if (pos_ + sizeof(T) > p_.size()) {
      ok = false;
      return v;
    }
    std::memcpy(&v, p_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  double f64() { return get<double>(); }
  std::string str() {
    const uint32_t n = get<uint32_t>();
    if (!ok || pos_ + n > p_.size()) {
      ok = false;
      return {};
    }
    std::string s(p_.begin() + static_cast<long>(pos_), p_.begin() + static_cast<long>(pos_ + n));
    pos_ += n;
    return s;
  }
  std::vector<uint8_t> bytes() {
    const uint32_t n = get<uint32_t>();
    if (!ok || pos_ + n > p_.size()) {
      ok = false;
      return {};
    }
    std::vector<uint8_t> b(p_.begin() + static_cast<long>(pos_), p_.begin() + static_cast<long>(pos_ + n));
    pos_ += n;
    return b;
  }
  bool ok = true;

 private:
  const std::vector<uint8_t>& p_;
  size_t pos_ = 0;
};

std::vector<uint8_t> deflate_bytes(const std::vector<uint8_t>& in) {
  uLongf n = compressBound(static_cast<uLong>(in.size()));
  std::vector<uint8_t> out(n);
  if (compress2(out.data(), &n, in.data(), static_cast<uLong>(in.size()), 1) != Z_OK) return {};
  out.resize(n);
  return out;
}

bool inflate_bytes(const std::vector<uint8_t>& in, size_t raw_size, std::vector<uint8_t>& out) {
  out.resize(raw_size);
  uLongf n = static_cast<uLongf>(raw_size);
  if (uncompress(out.data(), &n, in.data(), static_cast<uLong>(in.size())) != Z_OK) return false;
  return n == raw_size;
}

void put_pose(Writer& w, const hal::Pose& p) {
  w.f64(p.x);
  w.f64(p.y);
  w.f64(p.z);
  w.f64(p.yaw);
}
hal::Pose get_pose(Reader& r) {
  hal::Pose p;
  p.x = r.f64();
  p.y = r.f64();
  p.z = r.f64();
  p.yaw = r.f64();
  return p;
}

constexpr uint32_t kMaxRaw = 64u << 20;  // nothing legitimate is larger

}  // namespace

const char* to_string(SimKind k) {
  switch (k) {
    case SimKind::Body: return "body";
    case SimKind::Lidar: return "lidar";
    case SimKind::Camera: return "camera";
    case SimKind::Tick: return "tick";
    case SimKind::End: return "end";
    case SimKind::Hello: return "hello";
    case SimKind::Ack: return "ack";
    case SimKind::Flight: return "flight";
    case SimKind::Base: return "base";
    case SimKind::Arm: return "arm";
    case SimKind::Event: return "event";
    case SimKind::Status: return "status";
    case SimKind::Bye: return "bye";
  }
  return "?";
}

std::vector<uint8_t> encode(const BodyState& b) {
  Writer w;
  put_pose(w, b.pose);
  uint8_t flags = (b.moving ? 1 : 0) | (b.has_arm ? 2 : 0) | (b.arm_moving ? 4 : 0) | (b.gripper_closed ? 8 : 0);
  w.put<uint8_t>(flags);
  if (b.has_arm)
    for (double q : b.joints) w.f64(q);
  return std::move(w.out);
}

std::optional<BodyState> decode_body(const std::vector<uint8_t>& p) {
  Reader r(p);
  BodyState b;
  b.pose = get_pose(r);
  const auto flags = r.get<uint8_t>();
  b.moving = flags & 1;
  b.has_arm = flags & 2;
  b.arm_moving = flags & 4;
  b.gripper_closed = flags & 8;
  if (b.has_arm)
    for (double& q : b.joints) q = r.f64();
  if (!r.ok) return std::nullopt;
  return b;
}

std::vector<uint8_t> encode(const LidarFrame& f) {
  Writer w;
  w.f64(f.max_range);
  w.f64(f.mount_height);
  w.put<int64_t>(f.scan.stamp.count());
  const size_t n = f.scan.points.size();
  w.put<uint32_t>(static_cast<uint32_t>(n));
  // Planar layout (all x, all y, all z, rings) compresses better.
  std::vector<uint8_t> raw(n * 7);
  auto q = [](float v) {
    const long mm = std::lround(static_cast<double>(v) * 1000.0);
    return static_cast<int16_t>(std::max(-32767L, std::min(32767L, mm)));
  };
  for (size_t i = 0; i < n; ++i) {
    const int16_t c[3] = {q(f.scan.points[i].x), q(f.scan.points[i].y), q(f.scan.points[i].z)};
    for (int k = 0; k < 3; ++k) std::memcpy(raw.data() + (static_cast<size_t>(k) * n + i) * 2, &c[k], 2);
    raw[6 * n + i] = i < f.scan.ring.size() ? f.scan.ring[i] : 0;
  }
  w.bytes(deflate_bytes(raw));
  return std::move(w.out);
}

std::optional<LidarFrame> decode_lidar(const std::vector<uint8_t>& p) {
  Reader r(p);
  LidarFrame f;
  f.max_range = r.f64();
  f.mount_height = r.f64();
  f.scan.stamp = hal::Time(r.get<int64_t>());
  const uint32_t n = r.get<uint32_t>();
  const auto z = r.bytes();
  if (!r.ok || n * 7ull > kMaxRaw) return std::nullopt;
  std::vector<uint8_t> raw;
  if (!inflate_bytes(z, n * 7ull, raw)) return std::nullopt;
  f.scan.points.resize(n);
  f.scan.ring.resize(n);
  for (size_t i = 0; i < n; ++i) {
    int16_t c[3];
    for (int k = 0; k < 3; ++k) std::memcpy(&c[k], raw.data() + (static_cast<size_t>(k) * n + i) * 2, 2);
    f.scan.points[i] = {c[0] / 1000.0f, c[1] / 1000.0f, c[2] / 1000.0f};
    f.scan.ring[i] = raw[6 * n + i];
  }
  return f;
}

std::vector<uint8_t> encode(const CameraFrame& f) {
  Writer w;
  w.put<int32_t>(f.index);
  w.str(f.info.name);
  w.f64(f.info.yaw_offset);
  w.f64(f.info.hfov);
  w.put<int32_t>(f.info.width);
  w.put<int32_t>(f.info.height);
  w.f64(f.info.mount_height);
  w.put<int64_t>(f.image.stamp.count());
  w.put<int32_t>(f.image.width);
  w.put<int32_t>(f.image.height);
  w.bytes(deflate_bytes(f.image.rgb));
  return std::move(w.out);
}

std::optional<CameraFrame> decode_camera(const std::vector<uint8_t>& p) {
  Reader r(p);
  CameraFrame f;
  f.index = r.get<int32_t>();
  f.info.name = r.str();
  f.info.yaw_offset = r.f64();
  f.info.hfov = r.f64();
  f.info.width = r.get<int32_t>();
  f.info.height = r.get<int32_t>();
  f.info.mount_height = r.f64();
  f.image.stamp = hal::Time(r.get<int64_t>());
  f.image.width = r.get<int32_t>();
  f.image.height = r.get<int32_t>();
  const auto z = r.bytes();
  if (!r.ok || f.image.width < 0 || f.image.height < 0) return std::nullopt;
  const uint64_t raw = 3ull * static_cast<uint64_t>(f.image.width) * static_cast<uint64_t>(f.image.height);
  if (raw > kMaxRaw) return std::nullopt;
  if (raw > 0 && !inflate_bytes(z, raw, f.image.rgb)) return std::nullopt;
  return f;
}

std::vector<uint8_t> encode(const FlightCommand& c) {
  Writer w;
  w.f64(c.vx);
  w.f64(c.vy);
  w.f64(c.vz);
  w.f64(c.yaw_rate);
  w.put<uint8_t>(c.hover ? 1 : 0);
  return std::move(w.out);
}
std::optional<FlightCommand> decode_flight(const std::vector<uint8_t>& p) {
  Reader r(p);
  FlightCommand c;
  c.vx = r.f64();
  c.vy = r.f64();
  c.vz = r.f64();
  c.yaw_rate = r.f64();
  c.hover = r.get<uint8_t>() != 0;
  if (!r.ok || !std::isfinite(c.vx + c.vy + c.vz + c.yaw_rate)) return std::nullopt;
  return c;
}

std::vector<uint8_t> encode(const BaseCommand& c) {
  Writer w;
  w.f64(c.v);
  w.f64(c.omega);
  w.put<uint8_t>(c.stop ? 1 : 0);
  return std::move(w.out);
}
std::optional<BaseCommand> decode_base(const std::vector<uint8_t>& p) {
  Reader r(p);
  BaseCommand c;
  c.v = r.f64();
  c.omega = r.f64();
  c.stop = r.get<uint8_t>() != 0;
  if (!r.ok || !std::isfinite(c.v + c.omega)) return std::nullopt;
  return c;
}

std::vector<uint8_t> encode(const ArmCommand& c) {
  Writer w;
  w.put<uint8_t>((c.stop ? 1 : 0) | (c.has_target ? 2 : 0) | (c.gripper_closed ? 4 : 0));
  for (double q : c.target) w.f64(q);
  return std::move(w.out);
}
std::optional<ArmCommand> decode_arm(const std::vector<uint8_t>& p) {
  Reader r(p);
  ArmCommand c;
  const auto f = r.get<uint8_t>();
  c.stop = f & 1;
  c.has_target = f & 2;
  c.gripper_closed = f & 4;
  for (double& q : c.target) q = r.f64();
  if (!r.ok) return std::nullopt;
  return c;
}

std::vector<uint8_t> encode_text(const std::string& s) { return {s.begin(), s.end()}; }
std::string decode_text(const std::vector<uint8_t>& p) { return {p.begin(), p.end()}; }

}  // namespace dvlc::sim
