#include "tools/dvlc/fleet_operator_link.hpp"

#include <fmt/format.h>
#include <openssl/crypto.h>

#include <stdexcept>

#include "onboard/team/auth_envelope.hpp"
#include "tools/dvlcd/operator_team_link.hpp"
#include "tools/runner/mission_setup.hpp"

namespace dvlc::tools {

std::unique_ptr<FleetOperatorLink> FleetOperatorLink::open(const OperatorLinkOptions& o, int self_id,
                                                           std::vector<int>* team_ids, int* leader) {
  std::unique_ptr<FleetOperatorLink> l(new FleetOperatorLink);
  const auto team = load_mission_team(o.team_file);
  l->key_file_ = o.fleet_key.empty() ? team.fleet_key_file : o.fleet_key;
  onboard::FleetKeyResult key;
  if (!l->key_file_.empty()) {
    key = onboard::read_fleet_key(l->key_file_);  // the daemons' check: never shows the key
    if (!key.ok()) throw std::runtime_error(key.error);
  }
  std::vector<int> ids;
  l->dds_ = open_operator_link(o, self_id, l->local_, &ids, leader);
  if (team_ids) *team_ids = ids;
  l->follower_ = std::make_unique<FleetClockFollower>(*l->dds_, key.key, l->realtime_);
  if (key.key.empty()) return l;
  onboard::AuthOptions ao;
  ao.team = ids;  // only the robots speak to the operator
  l->auth_ = std::make_unique<onboard::AuthenticatedTeamLink>(*l->follower_, std::move(key.key), l->follower_->clock(), ao);
  if (!key.key.empty()) OPENSSL_cleanse(key.key.data(), key.key.size());
  return l;
}

std::string FleetOperatorLink::auth_summary() const {
  if (!auth_)
    return follower_->sealed_seen() == 0
               ? "team messages not authenticated (no fleet key)"
               : fmt::format("no fleet key, but the team seals its messages ({} seen, none readable): give "
                             "--fleet-key FILE or fleet_key_file in the team file",
                             follower_->sealed_seen());
  const auto& a = auth_->auth_stats();
  std::string s = fmt::format("team messages authenticated (fleet key {} from {}): accepted {}, rejected {}",
                              auth_->fingerprint(), key_file_, a.accepted, a.rejected());
  if (!a.last_rejection.empty()) s += " (last: " + a.last_rejection + ")";
  if (follower_->sealed_seen() > 0 && follower_->verified() == 0)
    s += fmt::format("; none of the team's {} sealed messages opened with this key: wrong fleet key?",
                     follower_->sealed_seen());
  return s;
}

int send_mission(FleetOperatorLink& link, const std::string& instruction, int leader, int robots,
                 std::chrono::milliseconds timeout) {
  return send_mission(link.team(), link.dds(), instruction, leader, robots, timeout,
                      [&] { return !link.authenticated() || link.synced(); });
}

}  // namespace dvlc::tools
