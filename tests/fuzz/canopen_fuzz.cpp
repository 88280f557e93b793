// Fuzz target: the CANopen frame decoders (NMT, heartbeat, SYNC, EMCY, SDO,
// PDO) on frames built from the input. Nothing may crash; an accepted SDO or
// PDO re-encodes to the same frame content.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "drivers/canopen/canopen_codec.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using namespace dvlc;
using namespace dvlc::drivers::canopen;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 3) return 0;
  hal::CanFrame f;
  f.id = (uint32_t(data[0]) << 8 | data[1]) & hal::kCanSffMask;
  f.rtr = data[2] & 0x80;
  f.extended = data[2] & 0x40;
  if (f.extended) f.id |= uint32_t(data[2] & 0x1f) << 11;
  f.len = static_cast<uint8_t>((data[2] & 0x0f) % 9);
  const size_t n = std::min<size_t>(size - 3, hal::kCanMaxData);
  std::memcpy(f.data.data(), data + 3, n);

  (void)decode_nmt(f);
  (void)decode_heartbeat(f);
  (void)is_sync(f);
  if (auto e = decode_emcy(f)) FUZZ_CHECK(!emcy_text(e->error_code).empty());
  if (auto s = decode_sdo(f)) {
    FUZZ_CHECK(s->size <= 4);
    FUZZ_CHECK(!sdo_abort_text(s->value).empty());
    if (s->kind == SdoKind::DownloadRequest && s->size > 0) {
      auto g = encode_sdo_download_request(s->node, s->index, s->subindex, s->value, s->size);
      auto t = decode_sdo(g);
      FUZZ_CHECK(t && t->kind == s->kind && t->index == s->index && t->subindex == s->subindex && t->size == s->size);
      const uint32_t mask = s->size >= 4 ? 0xffffffffu : (1u << (8 * s->size)) - 1;
      FUZZ_CHECK((t->value & mask) == (s->value & mask));
    }
  }
  // A PDO mapping from the input's tail: up to 8 entries of 0..40 bits.
  PdoMapping m;
  for (size_t i = 3 + n; i < size && m.size() < 8; ++i) m.push_back({0x6000, 0, static_cast<uint8_t>((data[i] % 6) * 8)});
  if (auto v = decode_pdo(f, m)) {
    FUZZ_CHECK(v->size() == m.size());
    FUZZ_CHECK(pdo_length(m) <= f.len);
    auto g = encode_pdo(f.id, m, *v);
    FUZZ_CHECK(g.has_value());
    FUZZ_CHECK(std::memcmp(g->data.data(), f.data.data(), pdo_length(m)) == 0);
    for (size_t i = 0; i < m.size(); ++i)
      if (m[i].bits > 0) (void)sign_extend((*v)[i], m[i].bits);
  }
  return 0;
}
