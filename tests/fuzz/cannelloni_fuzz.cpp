// Fuzz target: the cannelloni (CAN over UDP) packet decoder. Nothing may
// crash; every decoded frame is within CAN / CAN FD limits; the frames of an
// accepted packet re-encode to a packet that decodes to the same frames.
#include <cstddef>
#include <cstdint>
#include <span>

#include "drivers/can/cannelloni_codec.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using namespace dvlc;
using namespace dvlc::drivers;

namespace {
bool same(const hal::CanFrame& a, const hal::CanFrame& b) {
  if (a.id != b.id || a.extended != b.extended || a.rtr != b.rtr || a.error != b.error || a.fd != b.fd ||
      a.len != b.len)
    return false;
  if (a.rtr) return true;
  for (size_t i = 0; i < a.len; ++i)
    if (a.data[i] != b.data[i]) return false;
  return true;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto p = decode_cannelloni(std::span<const uint8_t>(data, size));
  if (!p.ok) FUZZ_CHECK(!p.error.empty());
  for (const auto& f : p.frames) {
    FUZZ_CHECK(f.len <= (f.fd ? hal::kCanFdMaxData : hal::kCanMaxData));
    FUZZ_CHECK(f.id <= (f.extended ? hal::kCanEffMask : hal::kCanSffMask) || f.error);
  }
  if (!p.ok || p.frames.empty()) return 0;
  const auto again = encode_cannelloni(std::span<const hal::CanFrame>(p.frames), p.seq_no);
  auto q = decode_cannelloni(again);
  FUZZ_CHECK(q.ok);
  FUZZ_CHECK(q.seq_no == p.seq_no);
  FUZZ_CHECK(q.frames.size() == p.frames.size());
  for (size_t i = 0; i < q.frames.size(); ++i) FUZZ_CHECK(same(q.frames[i], p.frames[i]));
  return 0;
}
