#pragma once
// Message loss injection for tests: a decorator over any TeamLink that drops
// a fraction of the messages published through it, deterministically for a
// seed (the same seed drops the same publications). Receiving is untouched.
// Packet-level loss inside Cyclone DDS is the other tool:
// <Internal><Test><XmitLossiness>per-mille</XmitLossiness></Test></Internal>.
#include <cstdint>
#include <functional>
#include <random>
#include <string>

#include "onboard/team/team_link.hpp"

namespace dvlc::onboard {

class LossyTeamLink final : public TeamLink {
 public:
  // `inner` must outlive this wrapper. loss in [0, 1].
  LossyTeamLink(TeamLink& inner, double loss, uint64_t seed);

  int self_id() const override { return inner_.self_id(); }
  void publish(const TeamMessage& msg) override;
  std::optional<Envelope> receive() override { return inner_.receive(); }
  // The inner link's stats with the injected drops added to `dropped`.
  const LinkStats& stats() const override;

  void set_loss(double loss);
  double loss() const { return loss_; }
  // Only messages for which this returns true may be dropped (default: all).
  void set_filter(std::function<bool(const TeamMessage&)> may_drop) { may_drop_ = std::move(may_drop); }
  uint64_t offered() const { return offered_; }
  uint64_t injected_drops() const { return injected_; }
  std::string status() const;

 private:
  TeamLink& inner_;
  double loss_;
  std::mt19937_64 rng_;
  std::function<bool(const TeamMessage&)> may_drop_;
  uint64_t offered_ = 0, injected_ = 0;
  mutable LinkStats merged_;
};

}  // namespace dvlc::onboard
