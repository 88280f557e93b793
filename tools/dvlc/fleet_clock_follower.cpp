#include "tools/dvlc/fleet_clock_follower.hpp"

#include <openssl/crypto.h>

#include "onboard/team/auth_envelope.hpp"

namespace dvlc::tools {

FleetClockFollower::FleetClockFollower(onboard::TeamLink& inner, std::vector<uint8_t> key, const hal::Clock& fallback)
    : inner_(inner), key_(std::move(key)), clock_(fallback) {}

FleetClockFollower::~FleetClockFollower() {
  if (!key_.empty()) OPENSSL_cleanse(key_.data(), key_.size());
}

std::optional<onboard::Envelope> FleetClockFollower::receive() {
  auto e = inner_.receive();
  if (!e || e->sender == self_id()) return e;
  if (const auto* s = std::get_if<onboard::SealedMsg>(&e->body)) {
    ++sealed_seen_;
    if (auto o = key_.empty() ? std::nullopt : onboard::open_envelope(key_, s->bytes); o && o->header.sender == e->sender) {
      ++verified_;
      const hal::Time t(o->header.timestamp_ns);
      if (!clock_.synced || t > clock_.latest) clock_.latest = t;
      clock_.synced = true;
    }
  }
  return e;
}

}  // namespace dvlc::tools
