#include "sim/truth/sensor_faults.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hphs {
namespace {

// A 2-D scan of `n` columns, every return at 5 m.
Scan flat_scan(int n) {
  Scan s;
  s.elevation_rad = {0.0f};
  s.max_range_m = 10.0;
  for (int k = 0; k < n; ++k) s.azimuth_rad.push_back(static_cast<float>(-kPi + 2 * kPi * k / n));
  s.range_m.assign(n, 5.0f);
  s.band_range_m.assign(n, 5.0f);
  return s;
}

TEST(SensorFaults, OffLeavesTheScanAsItIs) {
  Scan a = flat_scan(360), b = a;
  SensorFaults f({}, 1);
  f.apply(&b);
  EXPECT_EQ(a.range_m, b.range_m);
  EXPECT_EQ(a.azimuth_rad, b.azimuth_rad);
  EXPECT_EQ(a.band_range_m, b.band_range_m);
}

TEST(SensorFaults, RatesAndSpreadAreThoseConfigured) {
  SensorFaultOptions o;
  o.angular_noise_deg = 0.5;
  o.dropout_fraction = 0.1;
  o.spurious_fraction = 0.05;
  SensorFaults f(o, 7);
  int dropped = 0, short_ = 0, n = 0;
  double sq = 0;
  for (int rep = 0; rep < 50; ++rep) {
    Scan s = flat_scan(720), ref = s;
    f.apply(&s);
    for (int k = 0; k < s.columns(); ++k, ++n) {
      if (s.band_range_m[k] == Scan::kNoReturn) ++dropped;
      else if (s.band_range_m[k] < 5.0f) {
        ++short_;
        EXPECT_GE(s.band_range_m[k], o.spurious_min_m);
      }
      const double d = wrap_angle(s.azimuth_rad[k] - ref.azimuth_rad[k]);
      sq += d * d;
    }
  }
  EXPECT_NEAR(static_cast<double>(dropped) / n, 0.1, 0.01);
  // Spurious returns among the columns not dropped.
  EXPECT_NEAR(static_cast<double>(short_) / n, 0.9 * 0.05, 0.008);
  EXPECT_NEAR(std::sqrt(sq / n), deg_to_rad(0.5), 0.1 * deg_to_rad(0.5));
}

TEST(SensorFaults, SeededSameSeedSameFaults) {
  SensorFaultOptions o;
  o.dropout_fraction = 0.2;
  o.spurious_fraction = 0.2;
  o.angular_noise_deg = 0.1;
  SensorFaults f1(o, 3), f2(o, 3), f3(o, 4);
  Scan a = flat_scan(360), b = a, c = a;
  f1.apply(&a);
  f2.apply(&b);
  f3.apply(&c);
  EXPECT_EQ(a.band_range_m, b.band_range_m);
  EXPECT_EQ(a.azimuth_rad, b.azimuth_rad);
  EXPECT_NE(a.band_range_m, c.band_range_m);
}

}  // namespace
}  // namespace hphs
