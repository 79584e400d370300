// Plain 2-D geometry types shared by every module. Units: metres, radians.
#pragma once

#include <cmath>

namespace hphs {

constexpr double kPi = 3.14159265358979323846;

inline double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

// Wraps an angle into (-pi, pi].
inline double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }
inline double distance(Vec2 a, Vec2 b) { return norm(a - b); }

// A planar pose: position and heading (yaw, counter-clockwise from +x).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  Vec2 position() const { return {x, y}; }
};

// An axis-aligned rectangle in metres.
struct Box2 {
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
  // Square metres; 0 for an empty or inverted box.
  double area() const { return (max_x > min_x ? max_x - min_x : 0.0) * (max_y > min_y ? max_y - min_y : 0.0); }
};

}  // namespace hphs
