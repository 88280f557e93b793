// Fuzz target: the VLP-16 data packet parser and the point conversion.
// Nothing may crash; an accepted packet re-encodes to the same bytes' fields,
// and every point is finite with a ring of 0..15.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "drivers/lidar/vlp16_codec.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using namespace dvlc::drivers::vlp16;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Packet p;
  const DecodeResult r = decode_packet(std::span<const uint8_t>(data, size), p);
  FUZZ_CHECK(decode_result_name(r) != nullptr);
  if (r != DecodeResult::Ok) return 0;
  const auto bytes = encode_packet(p);
  Packet q;
  FUZZ_CHECK(decode_packet(bytes, q) == DecodeResult::Ok);
  FUZZ_CHECK(q.timestamp_us == p.timestamp_us && q.return_mode == p.return_mode && q.product_id == p.product_id);
  for (int b = 0; b < kBlocks; ++b) {
    FUZZ_CHECK(q.blocks[b].azimuth == p.blocks[b].azimuth);
    for (int s = 0; s < 2; ++s) FUZZ_CHECK(firing_azimuth(p, b, s) < 36000);
  }
  std::vector<Point> pts;
  packet_points(p, pts);
  for (const auto& pt : pts) {
    FUZZ_CHECK(std::isfinite(pt.x) && std::isfinite(pt.y) && std::isfinite(pt.z));
    FUZZ_CHECK(pt.ring < 16 && pt.laser < 16);
    FUZZ_CHECK(pt.azimuth_deg >= 0 && pt.azimuth_deg < 360.0f);
  }
  return 0;
}
