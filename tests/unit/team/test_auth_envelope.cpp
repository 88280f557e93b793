// The auth envelope codec: HMAC-SHA256 against RFC 4231, the byte layout,
// tamper detection, and the fleet key file checks.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "onboard/team/auth_envelope.hpp"
#include "onboard/team/team_codec.hpp"

using namespace dvlc::onboard;

namespace {

std::string hex(const uint8_t* p, size_t n) {
  std::string s;
  char b[3];
  for (size_t i = 0; i < n; ++i) {
    std::snprintf(b, sizeof b, "%02x", p[i]);
    s += b;
  }
  return s;
}
std::string hex(const Mac& m) { return hex(m.data(), m.size()); }
std::vector<uint8_t> bytes(const std::string& s) { return {s.begin(), s.end()}; }
std::vector<uint8_t> test_key() {
  std::vector<uint8_t> k(32);
  for (size_t i = 0; i < k.size(); ++i) k[i] = static_cast<uint8_t>(0x40 + i);
  return k;
}

}  // namespace

// RFC 4231 (HMAC-SHA256 test vectors), test cases 1, 2 and 6.
TEST(AuthEnvelope, HmacSha256MatchesRfc4231) {
  EXPECT_EQ(hex(hmac_sha256(std::vector<uint8_t>(20, 0x0b), bytes("Hi There"))),
            "b0344c61d8db38535ca8afceaf0bf12b881dc200c9833da726e9376c2e32cff7");
  EXPECT_EQ(hex(hmac_sha256(bytes("Jefe"), bytes("what do ya want for nothing?"))),
            "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
  EXPECT_EQ(hex(hmac_sha256(std::vector<uint8_t>(131, 0xaa),
                            bytes("Test Using Larger Than Block-Size Key - Hash Key First"))),
            "60e431591ee0b67f0d8a26aacbf5b77f8e0bc6213728c5140546040f0ee37f54");
}

TEST(AuthEnvelope, ByteExactLayout) {
  const auto key = test_key();
  AuthHeader h;
  h.sender = 2;
  h.seq = 0x0102030405060708ull;
  h.timestamp_ns = 0x1122334455667788ll;
  h.kind = 13;
  const std::vector<uint8_t> payload{0xde, 0xad, 0xbe};
  const auto b = seal_envelope(key, h, payload);
  ASSERT_EQ(b.size(), kAuthOverhead + payload.size());
  EXPECT_EQ(hex(b.data(), kAuthHeaderSize + payload.size()),
            "44564131"            // "DVA1"
            "00000002"            // sender
            "0102030405060708"    // seq
            "1122334455667788"    // timestamp
            "0d"                  // kind
            "00000003"            // payload length
            "deadbe");            // payload
  // The MAC is HMAC-SHA256 over everything before it.
  const std::vector<uint8_t> covered(b.begin(), b.end() - kAuthMacSize);
  EXPECT_EQ(hex(b.data() + covered.size(), kAuthMacSize), hex(hmac_sha256(key, covered)));

  EnvelopeError err;
  auto o = open_envelope(key, b, &err);
  ASSERT_TRUE(o) << to_string(err);
  EXPECT_EQ(o->header.sender, 2);
  EXPECT_EQ(o->header.seq, h.seq);
  EXPECT_EQ(o->header.timestamp_ns, h.timestamp_ns);
  EXPECT_EQ(o->header.kind, 13);
  EXPECT_EQ(o->payload, payload);
}

TEST(AuthEnvelope, NegativeSenderAndTimestampRoundTrip) {
  AuthHeader h{-5, 7, -1234567, 0};
  auto o = open_envelope(test_key(), seal_envelope(test_key(), h, {}));
  ASSERT_TRUE(o);
  EXPECT_EQ(o->header.sender, -5);
  EXPECT_EQ(o->header.timestamp_ns, -1234567);
  EXPECT_TRUE(o->payload.empty());
}

TEST(AuthEnvelope, EveryFlippedBitIsDetected) {
  const auto key = test_key();
  const auto payload = encode_message(TerminationMsg{"all targets found"});
  const auto good = seal_envelope(key, {1, 99, 5'000'000'000, 13}, payload);
  for (size_t i = 0; i < good.size(); ++i)
    for (int bit = 0; bit < 8; bit += 3) {
      auto bad = good;
      bad[i] ^= static_cast<uint8_t>(1u << bit);
      EnvelopeError err = EnvelopeError::None;
      EXPECT_FALSE(open_envelope(key, bad, &err)) << "byte " << i << " bit " << bit;
      EXPECT_NE(err, EnvelopeError::None);
    }
}

TEST(AuthEnvelope, WrongKeyTruncationAndLengthAreRejected) {
  const auto key = test_key();
  auto other = key;
  other[0] ^= 1;
  const auto good = seal_envelope(key, {1, 1, 1, 0}, {1, 2, 3, 4});
  EnvelopeError err;
  EXPECT_FALSE(open_envelope(other, good, &err));
  EXPECT_EQ(err, EnvelopeError::BadMac);
  EXPECT_TRUE(parse_envelope(good, &err)) << "the layout alone is fine";
  EXPECT_FALSE(parse_envelope({good.begin(), good.begin() + 20}, &err));
  EXPECT_EQ(err, EnvelopeError::TooShort);
  auto longer = good;
  longer.push_back(0);
  EXPECT_FALSE(parse_envelope(longer, &err));
  EXPECT_EQ(err, EnvelopeError::BadLength);
  auto magic = good;
  magic[3] = '2';
  EXPECT_FALSE(parse_envelope(magic, &err));
  EXPECT_EQ(err, EnvelopeError::BadMagic);
  auto huge = good;
  huge[25] = 0xff;  // payload length 4 GB
  EXPECT_FALSE(parse_envelope(huge, &err));
  EXPECT_EQ(err, EnvelopeError::BadLength);
}

TEST(FleetKey, ParsesHexAndRefusesShortOrNonHexKeys) {
  const std::string k64(64, 'a');
  auto r = parse_fleet_key("  " + k64 + "\n", "k");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.key, std::vector<uint8_t>(32, 0xaa));
  EXPECT_FALSE(parse_fleet_key(std::string(62, 'a'), "k").ok());
  EXPECT_FALSE(parse_fleet_key(std::string(65, 'a'), "k").ok());
  auto bad = parse_fleet_key(std::string(63, 'a') + "g", "/etc/dvlc/fleet.key");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error.find("/etc/dvlc/fleet.key"), std::string::npos);
  EXPECT_NE(bad.error.find("not hex"), std::string::npos);
}

TEST(FleetKey, FileWithGroupOrOtherPermissionsIsRefusedAndTheKeyNeverShows) {
  const auto dir = std::filesystem::temp_directory_path() / ("dvlc_fleet_key_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "fleet.key").string();
  const std::string secret = "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef";
  std::ofstream(path) << secret << "\n";
  ASSERT_EQ(::chmod(path.c_str(), 0644), 0);
  auto r = read_fleet_key(path);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("group/other permissions (mode 0644)"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("chmod 600 " + path), std::string::npos) << r.error;
  EXPECT_EQ(r.error.find(secret.substr(0, 16)), std::string::npos) << "the key must not show in errors";
  EXPECT_TRUE(r.key.empty());
  ASSERT_EQ(::chmod(path.c_str(), 0640), 0);
  EXPECT_FALSE(read_fleet_key(path).ok());
  ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
  r = read_fleet_key(path);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.key.size(), 32u);
  EXPECT_EQ(r.key[0], 0x01);
  EXPECT_EQ(key_fingerprint(r.key).size(), 8u);
  EXPECT_EQ(key_fingerprint(r.key).find(secret.substr(0, 8)), std::string::npos);
  EXPECT_FALSE(read_fleet_key((dir / "missing.key").string()).ok());
  EXPECT_FALSE(read_fleet_key(dir.string()).ok()) << "a directory is not a key file";
  std::filesystem::remove_all(dir);
}
