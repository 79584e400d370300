#include "sim/core/noise.h"

#include <cmath>

namespace hphs {

namespace {

constexpr int kLayers = 128;
constexpr double kTailStart = 3.442619855899;         // R: where the tail begins
constexpr double kLayerArea = 9.91256303526217e-3;    // V: each layer's area under exp(-x^2 / 2)

struct ZigguratTables {
  double x[kLayers + 1];
  double ratio[kLayers];
  ZigguratTables() {
    double f = std::exp(-0.5 * kTailStart * kTailStart);
    x[0] = kLayerArea / f;  // the base strip with the tail, as a rectangle of area V
    x[1] = kTailStart;
    x[kLayers] = 0.0;
    for (int i = 2; i < kLayers; ++i) {
      x[i] = std::sqrt(-2.0 * std::log(kLayerArea / x[i - 1] + f));
      f = std::exp(-0.5 * x[i] * x[i]);
    }
    for (int i = 0; i < kLayers; ++i) ratio[i] = x[i + 1] / x[i];
  }
};

const ZigguratTables& ziggurat() {
  static const ZigguratTables t;
  return t;
}

uint64_t splitmix64(uint64_t* state) {
  uint64_t z = (*state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace

GaussianNoise::GaussianNoise(uint64_t seed) {
  // The state from splitmix64, as xoshiro's authors advise: never all zero.
  uint64_t sm = seed;
  for (uint64_t& w : s_) w = splitmix64(&sm);
  const ZigguratTables& t = ziggurat();
  x_ = t.x;
  ratio_ = t.ratio;
}

double GaussianNoise::slow(int i, double u) {
  for (;;) {
    if (i == 0) {
      // The tail beyond R (Marsaglia 1964): R + an exponential, accepted
      // with the normal's ratio to it.
      double x, y;
      do {
        x = std::log(uniform_open0()) / kTailStart;
        y = std::log(uniform_open0());
      } while (-2.0 * y < x * x);
      return u < 0.0 ? x - kTailStart : kTailStart - x;
    }
    // A wedge: accept under the curve, between the layer's two heights.
    const double x = u * x_[i];
    const double f0 = std::exp(-0.5 * (x_[i] * x_[i] - x * x));
    const double f1 = std::exp(-0.5 * (x_[i + 1] * x_[i + 1] - x * x));
    if (f1 + uniform_open0() * (f0 - f1) < 1.0) return x;
    const uint64_t b = next();
    i = static_cast<int>(b & 127);
    u = static_cast<double>(b >> 11) * 0x1.0p-52 - 1.0;
    if (std::fabs(u) < ratio_[i]) return u * x_[i];
  }
}

}  // namespace hphs
