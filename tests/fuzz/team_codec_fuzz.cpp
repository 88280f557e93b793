// Fuzz target: the team message decoder (CBOR map, zlib map deltas, sealed
// messages) as every link applies it to received bytes. Nothing may crash,
// hang or throw; a decoded message re-encodes to bytes that decode to the
// same message (the codec is stable on everything it accepts).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "onboard/team/team_codec.hpp"
#include "onboard/team/team_link.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using namespace dvlc::onboard;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<uint8_t> bytes(data, data + size);
  std::string err;
  auto m = decode_message(bytes, &err);
  if (!m) {
    FUZZ_CHECK(!err.empty());
    return 0;
  }
  FUZZ_CHECK(message_kind(*m) != nullptr);
  const auto again = encode_message(*m);
  FUZZ_CHECK(!again.empty());
  auto m2 = decode_message(again, &err);
  FUZZ_CHECK(m2.has_value());
  FUZZ_CHECK(m2->index() == m->index());
  FUZZ_CHECK(encode_message(*m2) == again);
  FUZZ_CHECK(encoded_size(*m) == again.size());
  if (const auto* d = std::get_if<MapDeltaMsg>(&*m)) FUZZ_CHECK(d->rle.size() <= (8u << 20));
  // The zlib inflater on its own, with a small output cap.
  if (auto z = zlib_decompress(bytes, 4096)) FUZZ_CHECK(z->size() <= 4096 + 16384);
  return 0;
}
