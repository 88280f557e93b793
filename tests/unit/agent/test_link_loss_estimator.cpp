#include <gtest/gtest.h>

#include <random>

#include "onboard/agent/link_loss_estimator.hpp"

using namespace dvlc::onboard;

TEST(LinkLossEstimator, CleanLinkKeepsTheConfiguredSilence) {
  LinkLossEstimator e;
  for (int k = 0; k < 200; ++k) e.arrived(0.5 * k);
  EXPECT_NEAR(e.loss(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(e.silence_s(), 2.7);
}

TEST(LinkLossEstimator, NoEstimateBeforeEnoughPeriods) {
  LinkLossEstimator e;
  e.arrived(0.0);
  e.arrived(2.0);  // three lost in a row, but one gap says little
  EXPECT_DOUBLE_EQ(e.loss(), 0.0);
  EXPECT_DOUBLE_EQ(e.silence_s(), 2.7);
}

TEST(LinkLossEstimator, LossyLinkStretchesTheSilenceToRareFalseAlarms) {
  for (double p : {0.1, 0.3, 0.5}) {
    LinkLossEstimator e;
    std::mt19937 rng(7);
    std::bernoulli_distribution lost(p);
    for (int k = 0; k < 2000; ++k)
      if (!lost(rng)) e.arrived(0.5 * k);
    EXPECT_NEAR(e.loss(), p, 0.12) << "loss " << p;
    const double s = e.silence_s();
    // A silence of s is ceil(s / 0.5) - 1 states lost in a row at least.
    const int in_a_row = static_cast<int>(std::ceil(s / 0.5 - 1e-9)) - 1;
    EXPECT_LT(std::pow(e.loss(), in_a_row), 2e-3) << "loss " << p << " silence " << s;
    EXPECT_GE(s, 2.7);
    EXPECT_LE(s, 4 * 2.7);
  }
  // At 50 % the silence is several seconds, at 10 % the configured one.
  LinkLossEstimator half, tenth;
  std::mt19937 rng(3);
  std::bernoulli_distribution l50(0.5), l10(0.1);
  for (int k = 0; k < 2000; ++k) {
    if (!l50(rng)) half.arrived(0.5 * k);
    if (!l10(rng)) tenth.arrived(0.5 * k);
  }
  EXPECT_GT(half.silence_s(), 4.0);
  EXPECT_DOUBLE_EQ(tenth.silence_s(), 2.7);
}

TEST(LinkLossEstimator, RecoversWhenTheLinkClearsUp) {
  LinkLossEstimator e;
  double t = 0;
  for (int k = 0; k < 400; ++k, t += 0.5)
    if (k % 2 == 0) e.arrived(t);  // every other one lost
  EXPECT_GT(e.silence_s(), 4.0);
  for (int k = 0; k < 400; ++k, t += 0.5) e.arrived(t);
  EXPECT_LT(e.loss(), 0.01);
  EXPECT_DOUBLE_EQ(e.silence_s(), 2.7);
}
