#pragma once
// A small, fast, seedable random stream for sensor noise (splitmix64 state,
// Gaussian samples from a fixed table built once). The same seed gives the
// same stream on every machine.
#include <array>
#include <cmath>
#include <cstdint>

namespace dvlc::sim {

class SensorRng {
 public:
  explicit SensorRng(uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}

  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Standard normal (table lookup; two draws per 64-bit word).
  double gaussian() {
    if (spare_left_ == 0) {
      spare_ = next();
      spare_left_ = 4;
    }
    const uint32_t idx = static_cast<uint32_t>(spare_) & (kTable - 1);
    spare_ >>= 16;
    --spare_left_;
    return table()[idx];
  }
  // Mixes a seed with stream ids (robot, sensor) into an independent seed.
  static uint64_t derive(uint64_t seed, uint64_t a, uint64_t b = 0) {
    SensorRng r(seed ^ (a * 0xD1B54A32D192ED03ull) ^ (b * 0xABC98388FB8FAC03ull));
    return r.next();
  }

 private:
  static constexpr uint32_t kTable = 1u << 16;
  static const std::array<float, kTable>& table() {
    static const std::array<float, kTable> t = [] {
      std::array<float, kTable> v{};
      // Inverse CDF at the midpoints of kTable equal-probability bins.
      for (uint32_t i = 0; i < kTable; ++i) v[i] = static_cast<float>(inverse_normal_cdf((i + 0.5) / kTable));
      return v;
    }();
    return t;
  }
  // Acklam's rational approximation (relative error < 1.2e-9).
  static double inverse_normal_cdf(double p) {
    static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                               1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
    static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                               6.680131188771972e+01,  -1.328068155288572e+01};
    static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                               -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
    static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                               3.754408661907416e+00};
    const double pl = 0.02425;
    if (p < pl) {
      const double q = std::sqrt(-2 * std::log(p));
      return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
             ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    }
    if (p > 1 - pl) return -inverse_normal_cdf(1 - p);
    const double q = p - 0.5, r = q * q;
    return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
           (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }

  uint64_t state_;
  uint64_t spare_ = 0;
  int spare_left_ = 0;
};

}  // namespace dvlc::sim
