#pragma once
// The auth envelope of team messages: pure functions over bytes, HMAC-SHA256
// (OpenSSL) with the fleet key. Layout (integers big-endian):
//
//   offset  size  field
//   0       4     magic "DVA1" (format and version; also separates the MAC's domain)
//   4       4     sender robot id (int32)
//   8       8     sequence number (uint64), strictly increasing per sender
//   16      8     timestamp (int64 ns, the sender's fleet clock)
//   24      1     kind: TeamMessage alternative index of the payload
//   25      4     payload length n (uint32)
//   29      n     payload: encode_message() bytes of the inner message
//   29+n    32    HMAC-SHA256(fleet key, bytes [0, 29+n))
//
// so an envelope is 61 + n bytes. The MAC covers everything before it.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace dvlc::onboard {

inline constexpr std::array<uint8_t, 4> kAuthMagic{'D', 'V', 'A', '1'};
inline constexpr size_t kAuthHeaderSize = 29;
inline constexpr size_t kAuthMacSize = 32;
inline constexpr size_t kAuthOverhead = kAuthHeaderSize + kAuthMacSize;
inline constexpr size_t kAuthMaxPayload = 16u << 20;
inline constexpr size_t kFleetKeyMinBytes = 32;

using Mac = std::array<uint8_t, kAuthMacSize>;

// HMAC-SHA256 (OpenSSL EVP_MAC). Any key length.
Mac hmac_sha256(const std::vector<uint8_t>& key, const uint8_t* data, size_t size);
inline Mac hmac_sha256(const std::vector<uint8_t>& key, const std::vector<uint8_t>& data) {
  return hmac_sha256(key, data.data(), data.size());
}

struct AuthHeader {
  int32_t sender = 0;
  uint64_t seq = 0;
  int64_t timestamp_ns = 0;
  uint8_t kind = 0;
};

struct OpenedEnvelope {
  AuthHeader header;
  std::vector<uint8_t> payload;
  Mac mac{};
};

enum class EnvelopeError { None, TooShort, BadMagic, BadLength, BadMac };
const char* to_string(EnvelopeError e);

// The envelope's bytes with its MAC.
std::vector<uint8_t> seal_envelope(const std::vector<uint8_t>& key, const AuthHeader& h,
                                   const std::vector<uint8_t>& payload);
// Parses the layout only (no key): nothing and `error` set when malformed.
std::optional<OpenedEnvelope> parse_envelope(const std::vector<uint8_t>& bytes, EnvelopeError* error = nullptr);
// Parses and checks the MAC in constant time.
std::optional<OpenedEnvelope> open_envelope(const std::vector<uint8_t>& key, const std::vector<uint8_t>& bytes,
                                            EnvelopeError* error = nullptr);

// The fleet key: a file holding the key in hex (at least 32 bytes, i.e. 64
// hex digits; `openssl rand -hex 32 > fleet.key && chmod 600 fleet.key`),
// surrounding whitespace ignored. Refused, with a message that never shows
// the key, when the file is missing, not a regular file, readable or
// writable by group or others, too short or not hex.
struct FleetKeyResult {
  std::vector<uint8_t> key;
  std::string error;  // "" when read
  bool ok() const { return error.empty(); }
};
FleetKeyResult read_fleet_key(const std::string& path);
// Pure part of read_fleet_key: parses the file's text.
FleetKeyResult parse_fleet_key(const std::string& text, const std::string& path);
// A short public fingerprint (first 4 bytes of SHA-256(key), hex) so that two
// robots can compare keys in their logs without showing them.
std::string key_fingerprint(const std::vector<uint8_t>& key);

}  // namespace dvlc::onboard
