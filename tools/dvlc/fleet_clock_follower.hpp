#pragma once
// The operator's view of the fleet clock. An authenticated team stamps and
// checks its messages on a clock the robots share (tools/dvlcd: the world's
// sim clock with hal: sim, the system clock with hal: hardware), and rejects
// a message older, or further ahead, than max_age (30 s). The operator's
// laptop has neither the world's sim clock nor, necessarily, an NTP-synced
// system clock, so dvlc mission and dvlc status follow the team instead:
// this decorator of the operator's team link opens every sealed message it
// passes on with the fleet key and, when the MAC checks out, takes the
// envelope's timestamp (the latest seen) as the fleet's time. Unverified
// messages (wrong key, forged) never move it. Until one is verified, clock()
// reads `fallback` (the system clock: right on NTP-synced hardware). With
// an empty key nothing is verified (it only counts sealed messages seen).
// No extrapolation: the sim may run faster or slower than the wall, so the
// time is the newest stamp itself; a mission sealed right after a teammate's
// message is as old, at the robots, as that message.
#include <cstdint>
#include <vector>

#include "hal/clock.hpp"
#include "onboard/team/team_link.hpp"

namespace dvlc::tools {

class FleetClockFollower final : public onboard::TeamLink {
 public:
  // `inner` and `fallback` must outlive this decorator.
  FleetClockFollower(onboard::TeamLink& inner, std::vector<uint8_t> key, const hal::Clock& fallback);
  ~FleetClockFollower() override;
  FleetClockFollower(const FleetClockFollower&) = delete;
  FleetClockFollower& operator=(const FleetClockFollower&) = delete;

  int self_id() const override { return inner_.self_id(); }
  void publish(const onboard::TeamMessage& msg) override { inner_.publish(msg); }
  std::optional<onboard::Envelope> receive() override;
  const onboard::LinkStats& stats() const override { return inner_.stats(); }

  // The fleet's time as the team's verified messages tell it.
  const hal::Clock& clock() const { return clock_; }
  bool synced() const { return clock_.synced; }
  uint64_t sealed_seen() const { return sealed_seen_; }  // sealed messages from others
  uint64_t verified() const { return verified_; }        // of which the key opened

 private:
  struct Followed final : hal::Clock {
    explicit Followed(const hal::Clock& f) : fallback(f) {}
    hal::Time now() const override { return synced ? latest : fallback.now(); }
    const hal::Clock& fallback;
    bool synced = false;
    hal::Time latest{0};
  };
  onboard::TeamLink& inner_;
  std::vector<uint8_t> key_;
  Followed clock_;
  uint64_t sealed_seen_ = 0, verified_ = 0;
};

}  // namespace dvlc::tools
