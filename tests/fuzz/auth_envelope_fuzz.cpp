// Fuzz target: the auth envelope (onboard/team/auth_envelope.hpp) and the
// receive check of AuthenticatedTeamLink on arbitrary sealed bytes. Nothing
// may crash or throw; random bytes never authenticate; a genuinely sealed
// payload with one byte changed (input-chosen) is always rejected.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hal/manual_clock.hpp"
#include "onboard/team/auth_envelope.hpp"
#include "onboard/team/authenticated_team_link.hpp"
#include "onboard/team/team_codec.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using namespace dvlc;
using namespace dvlc::onboard;

namespace {

// A TeamLink that delivers nothing: the fuzz target calls check() directly.
class NullLink final : public TeamLink {
 public:
  int self_id() const override { return 1; }
  void publish(const TeamMessage&) override {}
  std::optional<Envelope> receive() override { return std::nullopt; }
  const LinkStats& stats() const override { return stats_; }

 private:
  LinkStats stats_;
};

// The seed corpus is sealed with 0x42 x 32; the target's key differs, so no
// input can authenticate except what the target seals itself.
const std::vector<uint8_t> kKey(32, 0x24);

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<uint8_t> bytes(data, data + size);
  EnvelopeError err = EnvelopeError::None;
  auto parsed = parse_envelope(bytes, &err);
  if (parsed) {
    FUZZ_CHECK(bytes.size() == kAuthOverhead + parsed->payload.size());
  } else {
    FUZZ_CHECK(err != EnvelopeError::None);
  }
  FUZZ_CHECK(!open_envelope(kKey, bytes, &err));  // a forgery would need the key

  static hal::ManualClock clock(hal::Time(std::chrono::seconds(1000)));
  static NullLink inner;
  static AuthenticatedTeamLink link(inner, kKey, clock, {});
  Envelope in;
  in.sender = size > 0 ? data[0] % 4 : 0;
  in.body = SealedMsg{static_cast<uint8_t>(size > 1 ? data[1] % 16 : 0), bytes};
  Envelope out;
  FUZZ_CHECK(link.check(in, &out) != AuthVerdict::Accepted);

  // Seal the input as the payload of robot 0 (kind from the input): the link
  // accepts it exactly when the payload decodes to a message of that kind.
  const uint8_t kind = static_cast<uint8_t>(size % 14);
  static uint64_t seq = 0;  // robot 0's sequence, one step per input
  AuthHeader h{0, ++seq, clock.now().count(), kind};
  auto sealed = seal_envelope(kKey, h, bytes);
  auto opened = open_envelope(kKey, sealed, &err);
  FUZZ_CHECK(opened && opened->payload == bytes && opened->header.seq == h.seq);
  auto decoded = decode_message(bytes);
  const bool valid = decoded && decoded->index() == kind;
  Envelope genuine;
  genuine.sender = 0;
  genuine.body = SealedMsg{kind, sealed};
  const AuthVerdict v = link.check(genuine, &out);
  FUZZ_CHECK(v == (valid ? AuthVerdict::Accepted : AuthVerdict::Malformed));
  if (valid) {
    FUZZ_CHECK(out.body.index() == kind && encode_message(out.body) == encode_message(*decoded));
    FUZZ_CHECK(link.check(genuine, &out) == AuthVerdict::Replayed);
  }
  clock.advance(std::chrono::microseconds(1));
  if (size > 0) {
    const size_t at = (static_cast<size_t>(data[0]) * 131 + size) % sealed.size();
    sealed[at] ^= static_cast<uint8_t>(1u << (size % 8));
    FUZZ_CHECK(!open_envelope(kKey, sealed, &err));
  }
  return 0;
}
