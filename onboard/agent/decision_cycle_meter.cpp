#include "onboard/agent/decision_cycle_meter.hpp"

#include <ctime>

namespace dvlc::onboard {

namespace {
constexpr size_t kMaxSamples = 100000;
}

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

void DecisionCycleMeter::add(Part p, double ms) {
  switch (p) {
    case Part::Sweep: cur_.sweep = ms; break;
    case Part::Deltas: cur_.deltas += ms; break;
    case Part::Candidates: cur_.candidates += ms; break;
    case Part::Minimap: cur_.minimap += ms; break;
    case Part::Astar: cur_.astar += ms; break;
  }
}

void DecisionCycleMeter::reset_cycle_parts() {
  const double sweep = cur_.sweep;  // the latest sweep stays until a newer one
  cur_ = Parts{};
  cur_.sweep = sweep;
}

void DecisionCycleMeter::begin() {
  close();
  // What was measured between cycles (a door job's A*, say) is no part of this one.
  const double deltas = cur_.deltas;
  reset_cycle_parts();
  cur_.deltas = deltas;
  open_ = true;
}

void DecisionCycleMeter::close() {
  if (!open_) return;
  open_ = false;
  last_ = cur_;
  if (times_.samples_ms.size() < kMaxSamples) times_.samples_ms.push_back(cur_.total());
  reset_cycle_parts();
}

void DecisionCycleMeter::discard() {
  if (!open_) return;
  open_ = false;
  const double deltas = cur_.deltas;  // still unfused by any recorded cycle
  reset_cycle_parts();
  cur_.deltas = deltas;
}

}  // namespace dvlc::onboard
