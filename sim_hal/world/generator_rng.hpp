#pragma once
// Random numbers for the world generator that are the same on every standard
// library: std::mt19937_64 is fully specified, its distributions are not, so
// the mapping to ranges is done here.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace dvlc::sim {

class GeneratorRng {
 public:
  explicit GeneratorRng(uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1) with 53 random bits.
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  // Uniform integer in [lo, hi].
  int uniform_int(int lo, int hi) {
    if (hi <= lo) return lo;
    const uint64_t span = static_cast<uint64_t>(hi - lo) + 1;
    return lo + static_cast<int>(engine_() % span);
  }
  bool chance(double p) { return unit() < p; }
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[static_cast<size_t>(uniform_int(0, static_cast<int>(v.size()) - 1))];
  }
  template <class T>
  void shuffle(std::vector<T>& v) {
    for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[static_cast<size_t>(uniform_int(0, static_cast<int>(i) - 1))]);
  }

 private:
  std::mt19937_64 engine_;
};

// Rounds to a multiple of `step` (at least a centimetre) and returns the
// double nearest to that decimal, so that files show 3.05 and not 3.0500000001.
inline double snap_to(double v, double step) {
  const long long centi = std::llround(v / step) * std::llround(step * 100);
  return static_cast<double>(centi) / 100.0;
}

}  // namespace dvlc::sim
