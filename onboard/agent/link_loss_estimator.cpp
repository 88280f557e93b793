#include "onboard/agent/link_loss_estimator.hpp"

#include <algorithm>
#include <cmath>

namespace dvlc::onboard {

void LinkLossEstimator::arrived(double t_s) {
  if (last_s_ >= 0 && t_s > last_s_ && cfg_.period_s > 0) {
    const double periods = std::max(1.0, std::round((t_s - last_s_) / cfg_.period_s));
    expected_ = expected_ * cfg_.decay + periods;
    received_ = received_ * cfg_.decay + 1.0;
  }
  last_s_ = std::max(last_s_, t_s);
}

double LinkLossEstimator::loss() const {
  if (expected_ < cfg_.min_expected) return 0.0;
  return std::clamp(1.0 - received_ / expected_, 0.0, 1.0);
}

double LinkLossEstimator::silence_s() const {
  const double p = loss();
  if (p <= 0.0) return cfg_.silence_s;
  const double cap = cfg_.max_factor * cfg_.silence_s;
  if (p >= 1.0) return cap;
  // n lost in a row (probability p^n below the false-alarm rate), then the
  // next one arrives: a silence of (n + 1) periods.
  const double n = std::ceil(std::log(cfg_.false_alarm) / std::log(p));
  return std::clamp((n + 1.0) * cfg_.period_s, cfg_.silence_s, cap);
}

}  // namespace dvlc::onboard
