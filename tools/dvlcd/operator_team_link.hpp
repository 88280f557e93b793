#pragma once
// The daemon's team link as the agent sees it: the DDS link, minus what the
// operator sends (dvlc mission / dvlc launch publish a MissionMsg as robot
// kOperatorId; dvlc status listens as kStatusOperatorId). A mission from the
// operator is handed to `on_mission` instead of the agent's message loop
// (the agent only listens to its teammates). With a fleet key the daemon puts
// this behind its AuthenticatedTeamLink, so only a sealed mission (dvlc
// mission --fleet-key) gets here; an unsigned or forged one is rejected and
// counted there.
#include <functional>
#include <string>

#include "onboard/team/team_link.hpp"

namespace dvlc::tools {

inline constexpr int kOperatorId = 99;        // dvlc mission, dvlc launch
inline constexpr int kStatusOperatorId = 98;  // dvlc status

class OperatorTeamLink final : public onboard::TeamLink {
 public:
  OperatorTeamLink(onboard::TeamLink& inner, std::function<void(const std::string&)> on_mission)
      : inner_(inner), on_mission_(std::move(on_mission)) {}
  int self_id() const override { return inner_.self_id(); }
  void publish(const onboard::TeamMessage& msg) override { inner_.publish(msg); }
  std::optional<onboard::Envelope> receive() override {
    while (auto e = inner_.receive()) {
      if (e->sender != kOperatorId && e->sender != kStatusOperatorId) return e;
      if (const auto* m = std::get_if<onboard::MissionMsg>(&e->body)) on_mission_(m->instruction);
    }
    return std::nullopt;
  }
  const onboard::LinkStats& stats() const override { return inner_.stats(); }

 private:
  onboard::TeamLink& inner_;
  std::function<void(const std::string&)> on_mission_;
};

}  // namespace dvlc::tools
