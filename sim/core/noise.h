// The project's one Gaussian noise source (LiDAR ranges, odometry drift,
// sensor faults), each use seeded explicitly.
#pragma once

#include <cmath>
#include <cstdint>

namespace hphs {

// Gaussian noise: seeded xoshiro256++ (Blackman and Vigna) through a
// 128-layer ziggurat (Marsaglia and Tsang 2000, in Doornik's ZIGNOR form).
// Only integer arithmetic and libm's exp and log, so the sequence is the
// same with every standard library (std::normal_distribution's is not).
// About 99 % of samples take one 64-bit draw, a compare and a multiply: the
// low 7 bits pick the layer, the top 53 the abscissa. (Rejected: the
// Mersenne twister through Marsaglia's polar method, 25 to 29 ns a sample
// with a log and a square root per pair, half of a noisy scan.)
class GaussianNoise {
 public:
  explicit GaussianNoise(uint64_t seed);
  double sample(double sigma) {
    if (sigma <= 0.0) return 0.0;
    const uint64_t b = next();
    const int i = static_cast<int>(b & 127);
    const double u = static_cast<double>(b >> 11) * 0x1.0p-52 - 1.0;  // uniform in [-1, 1)
    if (std::fabs(u) < ratio_[i]) return sigma * u * x_[i];
    return sigma * slow(i, u);
  }
  // The raw 64-bit stream (tests).
  uint64_t next() {
    const uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  // Uniform in (0, 1].
  double uniform_open0() { return static_cast<double>((next() >> 11) + 1) * 0x1.0p-53; }
  // The wedges and the tail: the rare samples outside a layer's core.
  double slow(int layer, double u);
  uint64_t s_[4];
  const double* x_;      // layer edges x_[0..128]; x_[0] the base strip's width
  const double* ratio_;  // x_[i + 1] / x_[i]
};

}  // namespace hphs
