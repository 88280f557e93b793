#include "tools/dvlc/operator_link.hpp"

#include <filesystem>
#include <stdexcept>
#include <thread>

#include "onboard/daemon/team_config.hpp"
#include "tools/dvlcd/operator_team_link.hpp"
#include "tools/runner/mission_setup.hpp"

namespace dvlc::tools {

std::unique_ptr<onboard::DdsTeamLink> open_operator_link(const OperatorLinkOptions& o, int self_id,
                                                         const hal::Clock& clock, std::vector<int>* team_ids,
                                                         int* leader) {
  const std::string team_file = o.team_file.empty() ? onboard::default_team_file() : o.team_file;
  const auto team = load_mission_team(team_file);
  onboard::DdsTeamLinkConfig c;
  c.domain_id = o.domain;
  c.self_id = self_id;
  for (const auto& r : team.robots) c.team.push_back(r.description.id);
  if (team_ids) *team_ids = c.team;
  if (leader) *leader = team.leader;
  c.team.push_back(kOperatorId);
  c.team.push_back(kStatusOperatorId);
  c.cyclone_config = o.cyclonedds.empty()
                         ? (std::filesystem::path(team_file).parent_path() / "cyclonedds.xml").string()
                         : o.cyclonedds;
  std::string err;
  auto link = onboard::DdsTeamLink::open(c, clock, &err);
  if (!link) throw std::runtime_error(err);
  return link;
}

int send_mission(onboard::DdsTeamLink& link, const std::string& instruction, int leader, int robots,
                 std::chrono::milliseconds timeout) {
  return send_mission(link, link, instruction, leader, robots, timeout);
}

int send_mission(onboard::TeamLink& io, onboard::DdsTeamLink& presence, const std::string& instruction, int leader,
                 int robots, std::chrono::milliseconds timeout, const std::function<bool()>& ready) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  auto alive = [&] {
    int n = 0;
    for (int r : presence.live_teammates()) n += r != kOperatorId && r != kStatusOperatorId;
    return n;
  };
  while (std::chrono::steady_clock::now() < end) {
    while (io.receive()) {
    }
    if (alive() >= robots && presence.matched_readers(onboard::TeamTopic::Mission) >= robots && (!ready || ready()))
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  io.publish(onboard::MissionMsg{instruction, leader});
  return alive();
}

}  // namespace dvlc::tools
