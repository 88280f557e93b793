#pragma once
// The operator's team link (dvlc mission, dvlc status, dvlc launch) with the
// team's authentication when the team has a fleet key: `--fleet-key FILE`,
// else the team file's `fleet_key_file` (both empty: plain messages, as a
// team without a key expects). The key file is read with the daemons' own
// check (read_fleet_key: refused when group/other can read or write it, too
// short, not hex; the message never shows the key); only its fingerprint is
// ever printed.
//
// Authenticated, the link is  DDS -> FleetClockFollower -> AuthenticatedTeamLink:
// what the operator sends is sealed (sender kOperatorId, which the daemons
// accept, or kStatusOperatorId), what it reads is checked (only the team's
// robots are accepted as senders) and stamped on the fleet's clock as the
// team's verified messages tell it (tools/dvlc/fleet_clock_follower.hpp).
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "drivers/can/realtime_clock.hpp"
#include "drivers/can/steady_clock.hpp"
#include "onboard/team/authenticated_team_link.hpp"
#include "onboard/team/dds_team_link.hpp"
#include "tools/dvlc/fleet_clock_follower.hpp"
#include "tools/dvlc/operator_link.hpp"

namespace dvlc::tools {

class FleetOperatorLink {
 public:
  // Throws std::runtime_error with what to fix (team file, key file, DDS).
  static std::unique_ptr<FleetOperatorLink> open(const OperatorLinkOptions& o, int self_id,
                                                 std::vector<int>* team_ids = nullptr, int* leader = nullptr);
  FleetOperatorLink(const FleetOperatorLink&) = delete;
  FleetOperatorLink& operator=(const FleetOperatorLink&) = delete;

  // Publish and receive here (sealed and checked when authenticated).
  onboard::TeamLink& team() { return auth_ ? static_cast<onboard::TeamLink&>(*auth_) : *follower_; }
  // Presence (alive, lost, matched readers) and byte counters.
  onboard::DdsTeamLink& dds() { return *dds_; }
  const onboard::DdsTeamLink& dds() const { return *dds_; }
  bool authenticated() const { return auth_ != nullptr; }
  // Authenticated: a teammate's message has been verified (the fleet clock is known).
  bool synced() const { return follower_ && follower_->synced(); }
  const FleetClockFollower* follower() const { return follower_.get(); }
  const onboard::AuthenticatedTeamLink* auth() const { return auth_.get(); }
  const std::string& key_file() const { return key_file_; }
  // One line for the operator: key fingerprint, accepted/rejected counts,
  // and a hint when sealed messages arrive that the key does not open (or
  // that no key was given for).
  std::string auth_summary() const;

 private:
  FleetOperatorLink() = default;
  drivers::SteadyClock local_;       // the DDS link's own timing
  drivers::RealtimeClock realtime_;  // the fleet clock until a teammate is verified
  std::string key_file_;
  std::unique_ptr<onboard::DdsTeamLink> dds_;
  std::unique_ptr<FleetClockFollower> follower_;
  std::unique_ptr<onboard::AuthenticatedTeamLink> auth_;
};

// send_mission() on the operator link; authenticated, it also waits (within
// `timeout`) until the fleet clock is known, so the mission is sealed at the
// team's time.
int send_mission(FleetOperatorLink& link, const std::string& instruction, int leader, int robots,
                 std::chrono::milliseconds timeout);

}  // namespace dvlc::tools
