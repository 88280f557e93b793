#include "onboard/daemon/lifecycle.hpp"

#include <spdlog/spdlog.h>

namespace dvlc::onboard {

const char* lifecycle_state_name(LifecycleState s) {
  switch (s) {
    case LifecycleState::Unconfigured: return "unconfigured";
    case LifecycleState::Inactive: return "inactive";
    case LifecycleState::Active: return "active";
    case LifecycleState::Finalized: return "finalized";
  }
  return "?";
}

Lifecycle::Lifecycle(LifecycleHooks hooks, std::string name) : hooks_(std::move(hooks)), name_(std::move(name)) {}

void Lifecycle::record(LifecycleTransition t) {
  if (t.ok) {
    spdlog::info("{}: {} -> {} ({}){}{}", name_, lifecycle_state_name(t.from), lifecycle_state_name(t.to), t.label,
                 t.message.empty() ? "" : ": ", t.message);
  } else {
    spdlog::error("{}: {} failed, staying {}: {}", name_, t.label, lifecycle_state_name(t.from), t.message);
  }
  history_.push_back(std::move(t));
}

bool Lifecycle::step(const std::string& label, LifecycleState from, LifecycleState to,
                     const std::function<SetupStatus()>& hook) {
  if (state_ != from) {
    spdlog::warn("{}: {} ignored in state {} (needs {})", name_, label, lifecycle_state_name(state_),
                 lifecycle_state_name(from));
    return false;
  }
  SetupStatus st = hook ? hook() : SetupStatus::success();
  if (!st) {
    record({from, from, label, false, st.message});
    return false;
  }
  state_ = to;
  const char* meaning = to == LifecycleState::Inactive   ? "buses up, sensors read, drives disabled: no motion"
                        : to == LifecycleState::Active   ? "drives enabled"
                        : to == LifecycleState::Unconfigured ? "buses and sensors closed"
                                                         : "";
  record({from, to, label, true, meaning});
  return true;
}

bool Lifecycle::configure() {
  return step("configure", LifecycleState::Unconfigured, LifecycleState::Inactive, hooks_.on_configure);
}

bool Lifecycle::activate() {
  return step("activate", LifecycleState::Inactive, LifecycleState::Active, hooks_.on_activate);
}

bool Lifecycle::deactivate() {
  return step("deactivate", LifecycleState::Active, LifecycleState::Inactive, [this] {
    if (hooks_.on_deactivate) hooks_.on_deactivate();
    return SetupStatus::success();
  });
}

bool Lifecycle::cleanup() {
  return step("cleanup", LifecycleState::Inactive, LifecycleState::Unconfigured, [this] {
    if (hooks_.on_cleanup) hooks_.on_cleanup();
    return SetupStatus::success();
  });
}

void Lifecycle::quick_stop() {
  ++quick_stops_;
  spdlog::warn("{}: quick stop", name_);
  if (hooks_.on_quick_stop) hooks_.on_quick_stop();
}

void Lifecycle::error(const std::string& reason) {
  if (state_ == LifecycleState::Finalized) return;
  const LifecycleState from = state_;
  if (from == LifecycleState::Active) quick_stop();
  if (from != LifecycleState::Unconfigured && hooks_.on_cleanup) hooks_.on_cleanup();
  state_ = LifecycleState::Unconfigured;
  spdlog::error("{}: error: {}", name_, reason);
  record({from, state_, "error", true, reason});
}

void Lifecycle::shutdown(const std::string& reason) {
  if (state_ == LifecycleState::Finalized) return;
  const LifecycleState from = state_;
  if (from == LifecycleState::Active) {
    quick_stop();
    if (hooks_.on_deactivate) hooks_.on_deactivate();
  }
  if (from != LifecycleState::Unconfigured && hooks_.on_cleanup) hooks_.on_cleanup();
  if (hooks_.on_shutdown) hooks_.on_shutdown(reason);
  state_ = LifecycleState::Finalized;
  record({from, state_, "shutdown", true, reason});
}

}  // namespace dvlc::onboard
