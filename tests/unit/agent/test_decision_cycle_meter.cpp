// DecisionCycleMeter: which compute makes up one decision cycle's sample.
#include <gtest/gtest.h>

#include <cmath>

#include "onboard/agent/decision_cycle_meter.hpp"

using dvlc::onboard::DecisionCycleMeter;
using Part = DecisionCycleMeter::Part;

TEST(DecisionCycleMeter, OneSamplePerClosedCycleFromItsParts) {
  DecisionCycleMeter m;
  m.add(Part::Sweep, 5.0);
  m.add(Part::Sweep, 1.0);   // only the latest sweep counts
  m.add(Part::Deltas, 0.5);
  m.add(Part::Deltas, 0.25);  // all deltas since the previous cycle
  m.add(Part::Astar, 9.0);    // outside a cycle (a door job's route): not counted
  m.begin();
  m.add(Part::Candidates, 2.0);
  m.add(Part::Minimap, 0.5);
  m.add(Part::Astar, 0.75);
  m.close();
  ASSERT_EQ(m.times().samples_ms.size(), 1u);
  EXPECT_DOUBLE_EQ(m.times().samples_ms[0], 1.0 + 0.75 + 2.0 + 0.5 + 0.75);
  EXPECT_DOUBLE_EQ(m.last().candidates, 2.0);
  m.close();  // nothing open: no sample
  EXPECT_EQ(m.times().samples_ms.size(), 1u);

  // The next cycle: the same latest sweep, no deltas yet; a cycle that is
  // begun again before its A* is recorded without one.
  m.begin();
  m.add(Part::Candidates, 1.0);
  m.begin();
  ASSERT_EQ(m.times().samples_ms.size(), 2u);
  EXPECT_DOUBLE_EQ(m.times().samples_ms[1], 1.0 + 1.0);
  EXPECT_TRUE(m.open());
}

TEST(DecisionCycleMeter, DiscardedCycleLeavesNoSampleAndKeepsTheDeltas) {
  DecisionCycleMeter m;
  m.add(Part::Deltas, 0.5);
  m.begin();
  m.add(Part::Candidates, 3.0);
  m.discard();  // offered nothing
  EXPECT_TRUE(m.times().samples_ms.empty());
  m.begin();
  m.add(Part::Candidates, 1.0);
  m.close();
  ASSERT_EQ(m.times().samples_ms.size(), 1u);
  EXPECT_DOUBLE_EQ(m.times().samples_ms[0], 0.5 + 1.0);
}

TEST(DecisionCycleMeter, ScopeAddsThisThreadsCpuTime) {
  DecisionCycleMeter m;
  m.begin();
  volatile double sink = 0;
  {
    DecisionCycleMeter::Scope s(m, Part::Candidates);
    const double t0 = dvlc::onboard::thread_cpu_ms();
    while (dvlc::onboard::thread_cpu_ms() - t0 < 5.0) sink = sink + std::sqrt(sink + 2.0);
  }
  m.close();
  ASSERT_EQ(m.times().samples_ms.size(), 1u);
  EXPECT_GE(m.times().samples_ms[0], 5.0);
  EXPECT_LT(m.times().samples_ms[0], 500.0);
}
