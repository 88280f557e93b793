#pragma once
// The operator's side of the team link (dvlc launch, mission, status): a DDS
// participant on the team domain as robot kOperatorId or kStatusOperatorId.
#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "onboard/team/dds_team_link.hpp"

namespace dvlc::tools {

struct OperatorLinkOptions {
  int domain = 0;
  std::string cyclonedds;  // "" = config/cyclonedds.xml next to the team file
  std::string team_file;   // "" = config/team.yaml
  std::string fleet_key;   // "" = the team file's fleet_key_file (tools/dvlc/fleet_operator_link.hpp)
};

// Opens the plain DDS link (no authentication: FleetOperatorLink adds it);
// throws std::runtime_error with what to fix.
std::unique_ptr<onboard::DdsTeamLink> open_operator_link(const OperatorLinkOptions& o, int self_id,
                                                         const hal::Clock& clock, std::vector<int>* team_ids = nullptr,
                                                         int* leader = nullptr);
// Waits until `robots` teammates are alive (or the timeout), then publishes
// the mission; returns how many robots were alive when it was sent.
int send_mission(onboard::DdsTeamLink& link, const std::string& instruction, int leader, int robots,
                 std::chrono::milliseconds timeout);
// The same through `io` (e.g. an authenticated decorator of `presence`),
// waiting also for `ready` when given.
int send_mission(onboard::TeamLink& io, onboard::DdsTeamLink& presence, const std::string& instruction, int leader,
                 int robots, std::chrono::milliseconds timeout, const std::function<bool()>& ready = {});

}  // namespace dvlc::tools
