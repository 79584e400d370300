#include "sim/physics.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sim/yaml_reader.h"

namespace hphs {

namespace {

// Collision categories. Obstacles whose height range misses the robot's
// body are see-through for the robot but still hit by LiDAR rays, which
// query every fixture regardless of its filter.
constexpr uint16 kRobotBits = 0x0001;
constexpr uint16 kSolidBits = 0x0002;
constexpr uint16 kPassBits = 0x0004;

// Ear clipping of a simple counter-clockwise polygon into triangles, so
// that concave outlines and those with more vertices than Box2D's polygon
// limit become convex fixtures.
std::vector<std::array<Vec2, 3>> triangulate(std::vector<Vec2> poly) {
  std::vector<std::array<Vec2, 3>> tris;
  auto is_ear = [&](size_t i) {
    size_t n = poly.size();
    Vec2 a = poly[(i + n - 1) % n], b = poly[i], c = poly[(i + 1) % n];
    if (cross(b - a, c - b) <= 0.0) return false;
    for (size_t k = 0; k < n; ++k) {
      if (k == i || k == (i + 1) % n || k == (i + n - 1) % n) continue;
      Vec2 p = poly[k];
      if (cross(b - a, p - a) >= 0 && cross(c - b, p - b) >= 0 && cross(a - c, p - c) >= 0) {
        return false;
      }
    }
    return true;
  };
  while (poly.size() > 3) {
    size_t n = poly.size();
    size_t ear = n;
    for (size_t i = 0; i < n; ++i) {
      if (is_ear(i)) {
        ear = i;
        break;
      }
    }
    if (ear == n) ear = 0;  // numerically degenerate remainder: cut anyway
    tris.push_back({poly[(ear + n - 1) % n], poly[ear], poly[(ear + 1) % n]});
    poly.erase(poly.begin() + static_cast<long>(ear));
  }
  tris.push_back({poly[0], poly[1], poly[2]});
  return tris;
}

// Contact episodes (see Physics::collisions()). Box2D reports a begin and
// an end per fixture pair; the robot touches a wall made of several
// fixtures (a chain's segments, a triangulated polygon) with several at
// once, and one scrape can begin and end a pair many times. Counting
// episodes over all fixtures makes one brush one collision.
class ContactCounter : public b2ContactListener {
 public:
  static bool robot_solid(b2Contact* contact) {
    uint16 a = contact->GetFixtureA()->GetFilterData().categoryBits;
    uint16 b = contact->GetFixtureB()->GetFilterData().categoryBits;
    return (a | b) == (kRobotBits | kSolidBits);
  }
  void BeginContact(b2Contact* contact) override {
    if (!robot_solid(contact)) return;
    if (touching++ > 0) return;
    if (ended_step >= 0 && step - ended_step <= gap_steps) return;  // the last episode goes on
    ++count;
    b2WorldManifold wm;
    contact->GetWorldManifold(&wm);
    Vec2 p;
    if (contact->GetManifold()->pointCount > 0) {
      p = {wm.points[0].x, wm.points[0].y};
    } else {  // no manifold point yet: the robot's surface towards the other body
      const b2Fixture* robot = contact->GetFixtureA()->GetFilterData().categoryBits == kRobotBits
                                   ? contact->GetFixtureA()
                                   : contact->GetFixtureB();
      const b2Vec2 c = robot->GetBody()->GetPosition();
      p = {c.x, c.y};
    }
    begun.push_back(p);
  }
  void EndContact(b2Contact* contact) override {
    if (!robot_solid(contact) || touching == 0) return;
    if (--touching == 0) ended_step = step;
  }
  int count = 0;
  int touching = 0;         // robot-obstacle fixture pairs in contact now
  int64_t step = 0;         // the step being simulated
  int64_t ended_step = -1;  // the step in which the last episode's contacts all ended
  int64_t gap_steps = 0;
  std::vector<Vec2> begun;  // episode points of the current step
};

}  // namespace

struct Physics::Impl {
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* robot = nullptr;
  std::vector<Primitive> primitives;  // indexed by fixture user data
  ContactCounter contacts;
};

Physics::Physics(const World& world, const RobotOptions& robot, double dt_s)
    : impl_(std::make_unique<Impl>()), robot_(robot), dt_(dt_s) {
  impl_->primitives = world.primitives;
  impl_->world.SetContactListener(&impl_->contacts);
  impl_->contacts.gap_steps = static_cast<int64_t>(std::llround(kContactGapS / dt_s));
  b2BodyDef ground_def;
  b2Body* ground = impl_->world.CreateBody(&ground_def);
  for (size_t i = 0; i < world.primitives.size(); ++i) {
    const Primitive& p = world.primitives[i];
    b2FixtureDef fd;
    fd.userData.pointer = i;
    bool solid = p.overlaps_height(robot.ground_clearance_m, robot.height_m);
    fd.filter.categoryBits = solid ? kSolidBits : kPassBits;
    fd.filter.maskBits = solid ? kRobotBits : 0;
    fd.friction = 0.0f;
    if (p.type == PrimitiveType::kCylinder) {
      b2CircleShape circle;
      circle.m_p.Set(static_cast<float>(p.center.x), static_cast<float>(p.center.y));
      circle.m_radius = static_cast<float>(p.radius);
      fd.shape = &circle;
      ground->CreateFixture(&fd);
      continue;
    }
    if (p.type == PrimitiveType::kChain) {
      // Two-sided segments, one fixture each: Box2D 2.4's chain shapes
      // collide on one side only, and a loop's robot may be on either.
      // Corners Box2D would weld are dropped first.
      std::vector<b2Vec2> pts;
      for (Vec2 v : p.vertices) {
        b2Vec2 q(static_cast<float>(v.x), static_cast<float>(v.y));
        if (pts.empty() || b2DistanceSquared(pts.back(), q) > 4.0f * b2_linearSlop * b2_linearSlop) {
          pts.push_back(q);
        }
      }
      while (pts.size() > 1 &&
             b2DistanceSquared(pts.back(), pts.front()) <= 4.0f * b2_linearSlop * b2_linearSlop) {
        pts.pop_back();
      }
      if (pts.size() < 2) {
        throw InputError("primitive '" + p.name + "': chain with fewer than 2 distinct corners");
      }
      for (size_t k = 0; k < pts.size(); ++k) {
        b2EdgeShape edge;
        edge.SetTwoSided(pts[k], pts[(k + 1) % pts.size()]);
        fd.shape = &edge;
        ground->CreateFixture(&fd);
      }
      continue;
    }
    std::vector<Vec2> outline = p.outline();
    auto add_convex = [&](const Vec2* v, int n) {
      b2Vec2 pts[b2_maxPolygonVertices];
      for (int k = 0; k < n; ++k) pts[k].Set(static_cast<float>(v[k].x), static_cast<float>(v[k].y));
      // Box2D welds vertices closer than half its linear slop and replaces a
      // collapsed hull by a unit box; skip such slivers instead.
      for (int a = 0; a < n; ++a) {
        for (int c = a + 1; c < n; ++c) {
          if (b2DistanceSquared(pts[a], pts[c]) < 4.0f * b2_linearSlop * b2_linearSlop) return;
        }
      }
      b2PolygonShape shape;
      shape.Set(pts, n);
      fd.shape = &shape;
      ground->CreateFixture(&fd);
    };
    if (p.type == PrimitiveType::kBox) {
      if (std::min(p.size.x, p.size.y) < 2.0 * b2_linearSlop) {
        throw InputError("primitive '" + p.name + "': box side below " +
                         std::to_string(2.0 * b2_linearSlop) + " m, too thin to simulate");
      }
      add_convex(outline.data(), 4);
    } else {
      for (const auto& t : triangulate(outline)) {
        if (std::fabs(cross(t[1] - t[0], t[2] - t[0])) < 1e-6) continue;
        add_convex(t.data(), 3);
      }
    }
  }

  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position.Set(static_cast<float>(world.start.x), static_cast<float>(world.start.y));
  bd.angle = static_cast<float>(world.start.yaw);
  bd.fixedRotation = false;
  bd.bullet = true;
  impl_->robot = impl_->world.CreateBody(&bd);
  b2CircleShape body;
  body.m_radius = static_cast<float>(robot.radius_m);
  b2FixtureDef fd;
  fd.shape = &body;
  fd.density = 1.0f;
  fd.friction = 0.0f;
  fd.filter.categoryBits = kRobotBits;
  fd.filter.maskBits = kSolidBits;
  impl_->robot->CreateFixture(&fd);
}

Physics::~Physics() = default;

void Physics::step(double v_cmd, double w_cmd) {
  const double v_max = robot_.max_speed_mps;
  const double w_max = deg_to_rad(robot_.max_yaw_rate_dps);
  v_cmd = std::clamp(v_cmd, -v_max, v_max);
  w_cmd = std::clamp(w_cmd, -w_max, w_max);
  const double dv = robot_.max_accel_mps2 * dt_;
  const double dw = deg_to_rad(robot_.max_yaw_accel_dps2) * dt_;
  v_ = std::clamp(v_cmd, v_ - dv, v_ + dv);
  w_ = std::clamp(w_cmd, w_ - dw, w_ + dw);

  b2Body* body = impl_->robot;
  float yaw = body->GetAngle();
  // Non-holonomic drive: the wheels impose the velocity along the heading
  // each step; contacts then correct it inside the solver.
  body->SetLinearVelocity(b2Vec2(static_cast<float>(v_ * std::cos(yaw)),
                                 static_cast<float>(v_ * std::sin(yaw))));
  body->SetAngularVelocity(static_cast<float>(w_));
  impl_->contacts.begun.clear();
  ++impl_->contacts.step;
  impl_->world.Step(static_cast<float>(dt_), 8, 3);
  // A wall pushes back: report the speed the body actually achieved along
  // its heading, so the acceleration limit starts from reality.
  b2Vec2 vel = body->GetLinearVelocity();
  double along = vel.x * std::cos(yaw) + vel.y * std::sin(yaw);
  if (std::fabs(along) < std::fabs(v_)) v_ = along;
}

Pose2 Physics::pose() const {
  const b2Vec2& p = impl_->robot->GetPosition();
  return {p.x, p.y, wrap_angle(impl_->robot->GetAngle())};
}

int Physics::collisions() const { return impl_->contacts.count; }

const std::vector<Vec2>& Physics::episodes_begun() const { return impl_->contacts.begun; }

namespace {

class AllHits : public b2RayCastCallback {
 public:
  AllHits(const std::vector<Primitive>& prims, b2Vec2 p1, b2Vec2 p2, double length,
          std::vector<RayHit>* out, const Physics::BeamFan* fan)
      : prims_(prims), p1_(p1), p2_(p2), length_(length), out_(out), fan_(fan) {}

  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (fixture->GetFilterData().categoryBits == kRobotBits) return -1.0f;
    add(fixture, fraction);
    if (fan_ != nullptr) {
      // A footprint that stops every beam at its entry clips the ray there
      // (Box2D then reports only closer fixtures); hits already collected
      // beyond it are harmless, the nearest surface wins per beam.
      const RayHit& h = out_->back();
      double lo = fan_->height_m + h.d_in * fan_->tan_min, hi = fan_->height_m + h.d_in * fan_->tan_max;
      if (h.z_min <= std::max(lo, 0.0) && h.z_max >= hi) return fraction;
    }
    return 1.0f;  // keep going: what lies behind may still be seen
  }

  void add(b2Fixture* fixture, float entry_fraction) {
    // The exit point is where the reversed ray enters the same fixture.
    const Primitive& p = prims_[fixture->GetUserData().pointer];
    double d_out = length_ * entry_fraction;  // a chain segment has no thickness
    if (p.type != PrimitiveType::kChain) {
      b2RayCastInput back{p2_, p1_, 1.0f};
      b2RayCastOutput out;
      d_out = length_;
      if (fixture->RayCast(&out, back, 0)) d_out = length_ * (1.0 - out.fraction);
    }
    out_->push_back({length_ * entry_fraction, d_out, p.z_min, p.z_max});
  }

 private:
  const std::vector<Primitive>& prims_;
  b2Vec2 p1_, p2_;
  double length_;
  std::vector<RayHit>* out_;
  const Physics::BeamFan* fan_;
};

class ContainsPoint : public b2QueryCallback {
 public:
  explicit ContainsPoint(b2Vec2 p) : p_(p) {}
  bool ReportFixture(b2Fixture* fixture) override {
    if (fixture->GetFilterData().categoryBits != kRobotBits && fixture->TestPoint(p_)) {
      found.push_back(fixture);
    }
    return true;
  }
  std::vector<b2Fixture*> found;

 private:
  b2Vec2 p_;
};

}  // namespace

void Physics::cast_fan(Vec2 origin, const std::vector<double>& angles, double max_range_m,
                       std::vector<std::vector<RayHit>>* hits, const BeamFan* fan) const {
  hits->resize(angles.size());
  b2Vec2 p1(static_cast<float>(origin.x), static_cast<float>(origin.y));
  // Box2D reports no entry for a footprint that contains the origin (the
  // sensor under an overhead bar); those are added with d_in = 0.
  ContainsPoint q(p1);
  b2AABB box;
  box.lowerBound = p1 - b2Vec2(1e-3f, 1e-3f);
  box.upperBound = p1 + b2Vec2(1e-3f, 1e-3f);
  impl_->world.QueryAABB(&q, box);
  for (size_t i = 0; i < angles.size(); ++i) {
    std::vector<RayHit>& out = (*hits)[i];
    out.clear();
    b2Vec2 p2(static_cast<float>(origin.x + max_range_m * std::cos(angles[i])),
              static_cast<float>(origin.y + max_range_m * std::sin(angles[i])));
    AllHits cb(impl_->primitives, p1, p2, max_range_m, &out, fan);
    impl_->world.RayCast(&cb, p1, p2);
    for (b2Fixture* f : q.found) cb.add(f, 0.0f);
  }
}

}  // namespace hphs
