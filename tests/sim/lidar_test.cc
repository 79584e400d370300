#include "sim/truth/lidar.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "sim/truth/physics.h"
#include "sim/truth/world.h"
#include "test_util.h"

namespace hphs {
namespace {

// Channels of the default 16-beam sensor: -15, -13, ..., +15 degrees.
int channel_of(double elevation_deg) { return static_cast<int>(std::lround((elevation_deg + 15.0) / 2.0)); }

struct Fixture {
  explicit Fixture(World w) : world(std::move(w)), physics(world, RobotOptions{}, 0.02) {
    options.noise_sigma_m = 0.0;
  }
  Scan scan_from(Pose2 pose) {
    Lidar lidar(options, 1);
    Scan s;
    lidar.scan(physics, pose, &s);
    return s;
  }
  World world;
  Physics physics;
  LidarOptions options;
};

// Column whose azimuth is closest to 0 (straight ahead).
int ahead(const Scan& s) { return s.columns() / 2; }

TEST(Lidar, WallAheadIsHitByEveryChannelThatReachesIt) {
  World w;
  w.name = "wall";
  w.primitives = {test::box(5.0, -10.0, 5.2, 10.0)};
  Fixture f(w);
  Scan s = f.scan_from({0, 0, 0});
  ASSERT_EQ(s.channels(), 16);
  ASSERT_EQ(s.columns(), 360);
  int k = ahead(s);
  EXPECT_NEAR(s.azimuth_rad[k], 0.0, 1e-6);
  // -15 deg meets the floor at 0.75 / tan(15 deg) = 2.80 m planar.
  EXPECT_NEAR(s.range(channel_of(-15), k), 0.75 / std::tan(deg_to_rad(15)) / std::cos(deg_to_rad(15)), 1e-3);
  // -7 deg would meet the floor at 6.1 m, so it meets the wall at 5 m.
  for (double e : {-7.0, -1.0, 1.0, 15.0}) {
    EXPECT_NEAR(s.range(channel_of(e), k), 5.0 / std::cos(deg_to_rad(e)), 1e-3) << e;
  }
  EXPECT_NEAR(s.band_range_m[k], 5.0, 1e-3);
  // Behind the sensor nothing but the floor: no band return.
  EXPECT_EQ(s.band_range_m[0], Scan::kNoReturn);
  EXPECT_EQ(s.range(channel_of(1), 0), Scan::kNoReturn);
}

TEST(Lidar, LowBoxIsSeenOnlyByLowerChannels) {
  World w;
  w.name = "low";
  w.primitives = {test::box(3.0, -1.0, 4.0, 1.0, 0.0, 0.3), test::box(20, -1, 20.2, 1)};
  Fixture f(w);
  Scan s = f.scan_from({0, 0, 0});
  int k = ahead(s);
  const double c13 = std::cos(deg_to_rad(13)), c7 = std::cos(deg_to_rad(7));
  // -13 deg is at z = 0.057 m at 3 m: the side face.
  EXPECT_NEAR(s.range(channel_of(-13), k), 3.0 / c13, 1e-3);
  // -7 deg passes over the front edge (z = 0.38 m) and lands on the top face
  // where it descends to 0.3 m: (0.3 - 0.75) / tan(-7 deg) = 3.665 m.
  EXPECT_NEAR(s.range(channel_of(-7), k), (0.45 / std::tan(deg_to_rad(7))) / c7, 1e-3);
  // -5 deg clears the box (top crossing at 5.1 m, past its far side at 4 m)
  // and meets the floor at 8.57 m.
  EXPECT_NEAR(s.range(channel_of(-5), k) * std::cos(deg_to_rad(5)), 0.75 / std::tan(deg_to_rad(5)), 1e-3);
  // Upper channels pass over it and see the far wall at 20 m.
  EXPECT_NEAR(s.range(channel_of(1), k) * std::cos(deg_to_rad(1)), 20.0, 1e-3);
  // The band slice (0.1..0.8 m): -11 deg meets the side at z = 0.167 m.
  EXPECT_NEAR(s.band_range_m[k], 3.0, 1e-3);
}

TEST(Lidar, OverheadBarIsSeenOnlyByUpperChannelsAndNotInTheBand) {
  World w;
  w.name = "bar";
  w.primitives = {test::box(3.0, -1.0, 8.0, 1.0, 1.95, 2.25), test::box(-30, -30, -29.8, 30)};
  Fixture f(w);
  Scan s = f.scan_from({0, 0, 0});
  int k = ahead(s);
  // +13 deg rises into the bar's bottom face at (1.95 - 0.75) / tan 13 = 5.2 m.
  EXPECT_NEAR(s.range(channel_of(13), k) * std::cos(deg_to_rad(13)), 1.2 / std::tan(deg_to_rad(13)), 1e-3);
  // +15 deg is still below it at its front face (z = 1.55 m at 3 m).
  EXPECT_NEAR(s.range(channel_of(15), k) * std::cos(deg_to_rad(15)), 1.2 / std::tan(deg_to_rad(15)), 1e-3);
  // +7 deg reaches 1.95 m only at 9.8 m, past the bar: no return.
  EXPECT_EQ(s.range(channel_of(7), k), Scan::kNoReturn);
  EXPECT_EQ(s.range(channel_of(1), k), Scan::kNoReturn);
  // Nothing in the band straight ahead: the map will not hold the bar.
  EXPECT_EQ(s.band_range_m[k], Scan::kNoReturn);
}

TEST(Lidar, SensorUnderAnOverheadBarSeesItsBottomFace) {
  World w;
  w.name = "under";
  w.primitives = {test::box(-20.0, -20.0, 20.0, 20.0, 1.95, 2.25)};
  Fixture f(w);
  Scan s = f.scan_from({0, 0, 0});
  int k = ahead(s);
  EXPECT_NEAR(s.range(channel_of(15), k) * std::cos(deg_to_rad(15)), 1.2 / std::tan(deg_to_rad(15)), 1e-3);
  EXPECT_EQ(s.band_range_m[k], Scan::kNoReturn);
}

TEST(Lidar, RobotPassesUnderOverheadBarButNotThroughLowBox) {
  World w;
  w.name = "pass";
  w.primitives = {test::box(2.0, -1.0, 3.0, 1.0, 1.0, 2.0), test::box(6.0, -1.0, 7.0, 1.0, 0.05, 0.3)};
  Physics physics(w, RobotOptions{}, 0.02);
  for (int i = 0; i < 400; ++i) physics.step(1.0, 0.0);
  // Under the bar (1.0..2.0 m, above the 0.75 m body) and stopped by the
  // low box (reaches into the body's 0.1..0.75 m) at x = 6 - radius.
  EXPECT_NEAR(physics.pose().x, 6.0 - 0.3, 0.02);
  EXPECT_GE(physics.collisions(), 1);
}

TEST(Lidar, ChainLoopIsAThinWallSeenFromBothSidesAndHit) {
  // A square loop of wall segments around the origin (an imported map's
  // contour): seen from inside, and the robot stops at it.
  Primitive loop;
  loop.type = PrimitiveType::kChain;
  loop.name = "loop";
  loop.vertices = {{-4, -4}, {4, -4}, {4, 4}, {-4, 4}};
  loop.z_max = 2.0;
  World w;
  w.name = "loop";
  w.primitives = {loop};
  Fixture f(w);
  Scan s = f.scan_from({0, 0, 0});
  EXPECT_NEAR(s.band_range_m[ahead(s)], 4.0, 1e-3);
  EXPECT_NEAR(s.range(channel_of(1), ahead(s)), 4.0 / std::cos(deg_to_rad(1)), 1e-3);
  Scan out = f.scan_from({6, 0, M_PI});  // from outside, looking back at it
  EXPECT_NEAR(out.band_range_m[ahead(out)], 2.0, 1e-3);
  Physics physics(w, RobotOptions{}, 0.02);
  for (int i = 0; i < 400; ++i) physics.step(1.0, 0.0);
  EXPECT_NEAR(physics.pose().x, 4.0 - 0.3, 0.02);
}

TEST(Lidar, NoiseIsSeededAndReproducible) {
  World w;
  w.name = "wall";
  w.primitives = {test::box(5.0, -10.0, 5.2, 10.0)};
  Physics physics(w, RobotOptions{}, 0.02);
  LidarOptions o;
  Lidar a(o, 7), b(o, 7), c(o, 8);
  Scan sa, sb, sc;
  a.scan(physics, {0, 0, 0}, &sa);
  b.scan(physics, {0, 0, 0}, &sb);
  c.scan(physics, {0, 0, 0}, &sc);
  EXPECT_EQ(sa.range_m, sb.range_m);
  EXPECT_NE(sa.range_m, sc.range_m);
  // The noise is small: sigma 0.008 m.
  int k = ahead(sa);
  EXPECT_NEAR(sa.band_range_m[k], 5.0, 0.05);
}

}  // namespace
}  // namespace hphs

namespace hphs {
namespace {

// The ziggurat's samples have the standard normal's moments and tails.
TEST(GaussianNoise, MomentsAndTailsOfTheStandardNormal) {
  GaussianNoise noise(7);
  const int n = 2000000;
  double sum = 0, sum2 = 0, sum4 = 0;
  int beyond1 = 0, beyond3 = 0, beyond_r = 0;
  for (int i = 0; i < n; ++i) {
    const double x = noise.sample(1.0);
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    beyond1 += std::fabs(x) > 1.0;
    beyond3 += std::fabs(x) > 3.0;
    beyond_r += std::fabs(x) > 3.5;  // only the tail sampler reaches past R = 3.44
  }
  EXPECT_NEAR(sum / n, 0.0, 0.003);
  EXPECT_NEAR(sum2 / n, 1.0, 0.004);
  EXPECT_NEAR(sum4 / n, 3.0, 0.03);
  EXPECT_NEAR(static_cast<double>(beyond1) / n, 0.317311, 0.0015);
  EXPECT_NEAR(static_cast<double>(beyond3) / n, 0.0026998, 0.0002);
  EXPECT_NEAR(static_cast<double>(beyond_r) / n, 0.000465, 0.00006);
  EXPECT_EQ(noise.sample(0.0), 0.0);
}

// Seeded: the same seed gives the same sequence, another seed another one;
// the generator is xoshiro256++ seeded by splitmix64 (its reference output).
TEST(GaussianNoise, SeededAndReproducible) {
  GaussianNoise a(1), b(1), c(2);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.sample(0.01);
    EXPECT_EQ(x, b.sample(0.01));
    differs |= x != c.sample(0.01);
  }
  EXPECT_TRUE(differs);
  // splitmix64(0) gives xoshiro's state; its first output, computed by hand from the reference code.
  GaussianNoise z(0);
  EXPECT_EQ(z.next(), 0x53175d61490b23dfull);
}

}  // namespace
}  // namespace hphs

namespace hphs {
namespace {

// The grid ray caster gives what Box2D's broadphase gives: without a fan the
// same hits (in some order), with one the same first surface for every beam.
TEST(Physics, GridRayCastMatchesTheBroadphase) {
  GaussianNoise rng(11);
  int rays = 0, with_hits = 0;
  for (const char* path : {"worlds/maze.yaml", "worlds/office.yaml", "worlds/indoor_1.yaml", "worlds/indoor_2.yaml"}) {
    World world = load_world(path);
    Physics physics(world, RobotOptions{}, 0.02);
    LidarOptions lo;
    std::vector<double> tan_elev;
    for (int c = 0; c < lo.channels; ++c) {
      tan_elev.push_back(std::tan(deg_to_rad(lo.min_elevation_deg + (lo.max_elevation_deg - lo.min_elevation_deg) *
                                                                        c / (lo.channels - 1))));
    }
    const Physics::BeamFan fan{lo.mount_height_m, tan_elev.front(), tan_elev.back()};
    std::vector<double> angles;
    for (int k = 0; k < 720; ++k) angles.push_back(-kPi + 2.0 * kPi * k / 720 + 0.001 * rng.sample(1.0));
    std::vector<std::vector<RayHit>> a, b;
    for (int n = 0; n < 12; ++n) {
      // Poses around the start, some inside obstacles (rays from within a footprint).
      const Vec2 o{world.start.x + 4.0 * rng.sample(1.0), world.start.y + 4.0 * rng.sample(1.0)};
      physics.cast_fan(o, angles, 30.0, &a);
      physics.cast_fan_broadphase(o, angles, 30.0, &b);
      auto key = [](const RayHit& h) { return std::make_tuple(h.d_in, h.d_out, h.z_min, h.z_max); };
      for (size_t i = 0; i < angles.size(); ++i) {
        auto sa = a[i], sb = b[i];
        auto less = [&](const RayHit& x, const RayHit& y) { return key(x) < key(y); };
        std::sort(sa.begin(), sa.end(), less);
        std::sort(sb.begin(), sb.end(), less);
        ASSERT_EQ(sa.size(), sb.size()) << path << " ray " << i;
        for (size_t k = 0; k < sa.size(); ++k) ASSERT_EQ(key(sa[k]), key(sb[k])) << path << " ray " << i;
        with_hits += !sa.empty();
      }
      physics.cast_fan(o, angles, 30.0, &a, &fan);
      physics.cast_fan_broadphase(o, angles, 30.0, &b, &fan);
      for (size_t i = 0; i < angles.size(); ++i, ++rays) {
        for (double t : tan_elev) {
          ASSERT_EQ(first_surface(lo.mount_height_m, t, a[i]), first_surface(lo.mount_height_m, t, b[i]))
              << path << " ray " << i;
        }
      }
    }
  }
  EXPECT_EQ(rays, 4 * 12 * 720);
  EXPECT_GT(with_hits, rays / 2);
}

}  // namespace
}  // namespace hphs
