#include "onboard/team/auth_envelope.hpp"

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/sha.h>
#include <sys/stat.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace dvlc::onboard {

namespace {

void put_be(std::vector<uint8_t>& out, uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

uint64_t get_be(const uint8_t* p, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

const char* to_string(EnvelopeError e) {
  switch (e) {
    case EnvelopeError::None: return "none";
    case EnvelopeError::TooShort: return "too short";
    case EnvelopeError::BadMagic: return "bad magic";
    case EnvelopeError::BadLength: return "payload length does not match";
    case EnvelopeError::BadMac: return "bad MAC";
  }
  return "?";
}

Mac hmac_sha256(const std::vector<uint8_t>& key, const uint8_t* data, size_t size) {
  static const uint8_t kEmpty = 0;
  Mac mac{};
  size_t len = 0;
  const uint8_t* k = key.empty() ? &kEmpty : key.data();
  const uint8_t* d = size == 0 ? &kEmpty : data;
  if (EVP_Q_mac(nullptr, "HMAC", nullptr, "SHA256", nullptr, k, key.size(), d, size, mac.data(), mac.size(), &len) ==
          nullptr ||
      len != mac.size())
    throw std::runtime_error("HMAC-SHA256 failed (OpenSSL EVP_Q_mac)");
  return mac;
}

std::vector<uint8_t> seal_envelope(const std::vector<uint8_t>& key, const AuthHeader& h,
                                   const std::vector<uint8_t>& payload) {
  std::vector<uint8_t> out;
  out.reserve(kAuthOverhead + payload.size());
  out.insert(out.end(), kAuthMagic.begin(), kAuthMagic.end());
  put_be(out, static_cast<uint32_t>(h.sender), 4);
  put_be(out, h.seq, 8);
  put_be(out, static_cast<uint64_t>(h.timestamp_ns), 8);
  out.push_back(h.kind);
  put_be(out, static_cast<uint32_t>(payload.size()), 4);
  out.insert(out.end(), payload.begin(), payload.end());
  const Mac mac = hmac_sha256(key, out);
  out.insert(out.end(), mac.begin(), mac.end());
  return out;
}

std::optional<OpenedEnvelope> parse_envelope(const std::vector<uint8_t>& bytes, EnvelopeError* error) {
  auto fail = [&](EnvelopeError e) -> std::optional<OpenedEnvelope> {
    if (error) *error = e;
    return std::nullopt;
  };
  if (bytes.size() < kAuthOverhead) return fail(EnvelopeError::TooShort);
  if (!std::equal(kAuthMagic.begin(), kAuthMagic.end(), bytes.begin())) return fail(EnvelopeError::BadMagic);
  const uint8_t* p = bytes.data();
  const uint64_t n = get_be(p + 25, 4);
  if (n > kAuthMaxPayload || n != bytes.size() - kAuthOverhead) return fail(EnvelopeError::BadLength);
  OpenedEnvelope o;
  o.header.sender = static_cast<int32_t>(static_cast<uint32_t>(get_be(p + 4, 4)));
  o.header.seq = get_be(p + 8, 8);
  o.header.timestamp_ns = static_cast<int64_t>(get_be(p + 16, 8));
  o.header.kind = p[24];
  o.payload.assign(p + kAuthHeaderSize, p + kAuthHeaderSize + n);
  std::copy(p + kAuthHeaderSize + n, p + bytes.size(), o.mac.begin());
  if (error) *error = EnvelopeError::None;
  return o;
}

std::optional<OpenedEnvelope> open_envelope(const std::vector<uint8_t>& key, const std::vector<uint8_t>& bytes,
                                            EnvelopeError* error) {
  auto o = parse_envelope(bytes, error);
  if (!o) return std::nullopt;
  const Mac want = hmac_sha256(key, bytes.data(), bytes.size() - kAuthMacSize);
  if (CRYPTO_memcmp(want.data(), o->mac.data(), kAuthMacSize) != 0) {
    if (error) *error = EnvelopeError::BadMac;
    return std::nullopt;
  }
  return o;
}

FleetKeyResult parse_fleet_key(const std::string& text, const std::string& path) {
  FleetKeyResult r;
  size_t b = 0, e = text.size();
  while (b < e && std::isspace(static_cast<unsigned char>(text[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(text[e - 1]))) --e;
  const size_t digits = e - b;
  for (size_t i = b; i < e; ++i)
    if (hex_digit(text[i]) < 0) {
      r.error = "fleet key file " + path + ": not hex (character " + std::to_string(i - b + 1) +
                "); write the key as hex digits, e.g. openssl rand -hex 32 > " + path;
      return r;
    }
  if (digits % 2 != 0 || digits / 2 < kFleetKeyMinBytes) {
    r.error = "fleet key file " + path + ": the key must be at least " + std::to_string(kFleetKeyMinBytes) +
              " bytes (" + std::to_string(2 * kFleetKeyMinBytes) + " hex digits, an even number); it has " +
              std::to_string(digits) + " hex digits";
    return r;
  }
  r.key.reserve(digits / 2);
  for (size_t i = b; i < e; i += 2)
    r.key.push_back(static_cast<uint8_t>(hex_digit(text[i]) * 16 + hex_digit(text[i + 1])));
  return r;
}

FleetKeyResult read_fleet_key(const std::string& path) {
  FleetKeyResult r;
  struct stat st {};
  if (path.empty()) {
    r.error = "fleet key file: no path given";
    return r;
  }
  if (::stat(path.c_str(), &st) != 0) {
    r.error = "fleet key file " + path + " does not exist (the team's shared key in hex: openssl rand -hex 32)";
    return r;
  }
  if (!S_ISREG(st.st_mode)) {
    r.error = "fleet key file " + path + " is not a regular file";
    return r;
  }
  if ((st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    r.error = "fleet key file " + path + " has group/other permissions (mode " + mode + "): chmod 600 " + path;
    return r;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    r.error = "fleet key file " + path + " cannot be read (permissions of the service user?)";
    return r;
  }
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  r = parse_fleet_key(text, path);
  OPENSSL_cleanse(text.data(), text.size());
  return r;
}

std::string key_fingerprint(const std::vector<uint8_t>& key) {
  uint8_t d[SHA256_DIGEST_LENGTH];
  SHA256(key.data(), key.size(), d);
  char out[9];
  std::snprintf(out, sizeof out, "%02x%02x%02x%02x", d[0], d[1], d[2], d[3]);
  return out;
}

}  // namespace dvlc::onboard
