#pragma once
// The compute of one decision cycle as bench_decision_cycle counts it
// (issue 3): map fusion (the latest LiDAR sweep into the map, plus the
// teammates' map deltas fused since the previous cycle), candidates (room
// segmentation and descriptions, geometric and frontier candidates, fusion
// with the teammates', the coverage filter), the mini-map, and A* to the
// target taken. Never the reasoner's answer, nor the wait for it.
//
// Times are this thread's CPU time: a loaded machine or a preempted process
// does not inflate them. The agent's virtual clock is not involved, and
// nothing the agent decides reads them (they go to report.json only).
#include <vector>

namespace dvlc::onboard {

struct DecisionCycleSamples {  // one total per recorded cycle (ms)
  std::vector<double> samples_ms;
};

// CPU time consumed by the calling thread (ms).
double thread_cpu_ms();

class DecisionCycleMeter {
 public:
  enum class Part { Sweep, Deltas, Candidates, Minimap, Astar };
  struct Parts {
    double sweep = 0, deltas = 0, candidates = 0, minimap = 0, astar = 0;
    double total() const { return sweep + deltas + candidates + minimap + astar; }
  };

  // Adds the CPU time of its lifetime to a part.
  class Scope {
   public:
    Scope(DecisionCycleMeter& m, Part p) : m_(m), p_(p), t0_(thread_cpu_ms()) {}
    ~Scope() { m_.add(p_, thread_cpu_ms() - t0_); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    DecisionCycleMeter& m_;
    Part p_;
    double t0_;
  };

  // A sweep replaces the previous one (a cycle counts the latest); every
  // other part accumulates until the cycle is closed or discarded.
  void add(Part p, double ms);
  // Starts a cycle (an open one is closed first, without A*).
  void begin();
  // Ends the open cycle and records its total; nothing when none is open.
  void close();
  // Drops the open cycle (it offered no candidates): not a sample.
  void discard();
  bool open() const { return open_; }
  const Parts& last() const { return last_; }  // the parts of the last recorded cycle
  const DecisionCycleSamples& times() const { return times_; }

 private:
  void reset_cycle_parts();

  bool open_ = false;
  Parts cur_;
  Parts last_;
  DecisionCycleSamples times_;
};

}  // namespace dvlc::onboard
