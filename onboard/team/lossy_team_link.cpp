#include "onboard/team/lossy_team_link.hpp"

#include <algorithm>
#include <sstream>

namespace dvlc::onboard {

LossyTeamLink::LossyTeamLink(TeamLink& inner, double loss, uint64_t seed) : inner_(inner), rng_(seed) {
  set_loss(loss);
}

void LossyTeamLink::set_loss(double loss) { loss_ = std::clamp(loss, 0.0, 1.0); }

void LossyTeamLink::publish(const TeamMessage& msg) {
  ++offered_;
  // One draw per publication whatever the filter says, so that the drop
  // pattern depends only on the seed and the publication count.
  const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  if (u < loss_ && (!may_drop_ || may_drop_(msg))) {
    ++injected_;
    return;
  }
  inner_.publish(msg);
}

const LinkStats& LossyTeamLink::stats() const {
  merged_ = inner_.stats();
  merged_.dropped += injected_;
  return merged_;
}

std::string LossyTeamLink::status() const {
  std::ostringstream os;
  os << "lossy link robot " << self_id() << ": loss " << loss_ << ", offered " << offered_ << ", dropped "
     << injected_;
  if (offered_ > 0) os << " (" << 100.0 * static_cast<double>(injected_) / static_cast<double>(offered_) << " %)";
  return os.str();
}

}  // namespace dvlc::onboard
