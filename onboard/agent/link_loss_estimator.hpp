#pragma once
// How much of a teammate's periodic best-effort traffic (its robot state, sent
// every `period_s`) is lost on the way, estimated from the gaps between the
// messages that arrive: a gap of k periods means k - 1 lost. From it, how long
// a silence has to last before the teammate is presumed lost: on a clean link
// the configured silence (a dead teammate noticed within 3 s); on a lossy one
// long enough that a live teammate's state is lost that many times in a row
// with probability below `false_alarm` (at 50 % loss, 10 in a row: 0.1 %).
// Pure: time comes from the caller.
namespace dvlc::onboard {

struct LinkLossConfig {
  double period_s = 0.5;      // the sender's state period
  double silence_s = 2.7;     // the silence that means lost on a clean link
  double false_alarm = 1e-3;  // chance of a live teammate presumed lost, per silence
  double max_factor = 4.0;    // the silence never stretches beyond this many times silence_s
  double decay = 0.98;        // per arrival: the estimate follows the last ~50 periods
  double min_expected = 10;   // periods seen before the estimate counts
};

class LinkLossEstimator {
 public:
  explicit LinkLossEstimator(LinkLossConfig cfg = {}) : cfg_(cfg) {}
  // A periodic message arrived at t_s.
  void arrived(double t_s);
  // The share of periodic messages lost (0 until enough have been seen).
  double loss() const;
  // The silence after which the sender is presumed lost.
  double silence_s() const;

 private:
  LinkLossConfig cfg_;
  double last_s_ = -1;
  double expected_ = 0, received_ = 0;
};

}  // namespace dvlc::onboard
