#include "sim/truth/physics.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sim/core/yaml_reader.h"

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

// The static fixtures binned on a uniform grid, for the LiDAR's rays.
// (Rejected: Box2D's dynamic tree, whose traversal with its AABB tests and
// callbacks cost more than the shape tests themselves; a BVH, more code for
// scenes whose fixtures are spread evenly.) Each fixture is listed in every
// cell its box, padded by kPad, overlaps: a ray that grazes a cell corner the
// walk steps past still meets the fixture in a neighbouring cell.
struct FixtureGrid {
  static constexpr double kCell = 1.0;   // m
  static constexpr double kPad = 0.01;   // m
  double x0 = 0.0, y0 = 0.0;
  int nx = 0, ny = 0;
  std::vector<uint32_t> first;  // per cell, CSR offsets into items (nx * ny + 1)
  std::vector<uint32_t> items;  // fixture numbers
  std::vector<b2Fixture*> fixtures;
  mutable std::vector<uint32_t> seen;  // per fixture: the ray that last tested it
  mutable uint32_t ray = 0;
  void build(b2Body* ground);
};

void FixtureGrid::build(b2Body* ground) {
  std::vector<b2AABB> boxes;
  for (b2Fixture* f = ground->GetFixtureList(); f != nullptr; f = f->GetNext()) {
    b2AABB box;
    f->GetShape()->ComputeAABB(&box, ground->GetTransform(), 0);
    fixtures.push_back(f);
    boxes.push_back(box);
  }
  // Box2D lists fixtures newest first; the order only fixes the item order.
  std::reverse(fixtures.begin(), fixtures.end());
  std::reverse(boxes.begin(), boxes.end());
  seen.assign(fixtures.size(), 0);
  if (fixtures.empty()) return;
  double x1 = -1e300, y1 = -1e300;
  x0 = y0 = 1e300;
  for (const b2AABB& b : boxes) {
    x0 = std::min(x0, static_cast<double>(b.lowerBound.x) - kPad);
    y0 = std::min(y0, static_cast<double>(b.lowerBound.y) - kPad);
    x1 = std::max(x1, static_cast<double>(b.upperBound.x) + kPad);
    y1 = std::max(y1, static_cast<double>(b.upperBound.y) + kPad);
  }
  nx = std::max(1, static_cast<int>(std::ceil((x1 - x0) / kCell)));
  ny = std::max(1, static_cast<int>(std::ceil((y1 - y0) / kCell)));
  auto span = [&](const b2AABB& b, int* ax, int* ay, int* bx, int* by) {
    *ax = std::clamp(static_cast<int>(std::floor((b.lowerBound.x - kPad - x0) / kCell)), 0, nx - 1);
    *ay = std::clamp(static_cast<int>(std::floor((b.lowerBound.y - kPad - y0) / kCell)), 0, ny - 1);
    *bx = std::clamp(static_cast<int>(std::floor((b.upperBound.x + kPad - x0) / kCell)), 0, nx - 1);
    *by = std::clamp(static_cast<int>(std::floor((b.upperBound.y + kPad - y0) / kCell)), 0, ny - 1);
  };
  first.assign(static_cast<size_t>(nx) * ny + 1, 0);
  for (const b2AABB& b : boxes) {
    int ax, ay, bx, by;
    span(b, &ax, &ay, &bx, &by);
    for (int y = ay; y <= by; ++y) {
      for (int x = ax; x <= bx; ++x) ++first[static_cast<size_t>(y) * nx + x + 1];
    }
  }
  for (size_t i = 1; i < first.size(); ++i) first[i] += first[i - 1];
  items.resize(first.back());
  std::vector<uint32_t> fill(first.begin(), first.end() - 1);
  for (size_t k = 0; k < boxes.size(); ++k) {
    int ax, ay, bx, by;
    span(boxes[k], &ax, &ay, &bx, &by);
    for (int y = ay; y <= by; ++y) {
      for (int x = ax; x <= bx; ++x) items[fill[static_cast<size_t>(y) * nx + x]++] = static_cast<uint32_t>(k);
    }
  }
}

struct Physics::Impl {
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* robot = nullptr;
  std::vector<Primitive> primitives;  // indexed by fixture user data
  ContactCounter contacts;
  FixtureGrid grid;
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

  impl_->grid.build(ground);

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

// The footprints that contain p. Box2D reports no ray entry for them (the
// sensor under an overhead bar); the casts add them with d_in = 0.
std::vector<b2Fixture*> fixtures_containing(const b2World& world, b2Vec2 p) {
  ContainsPoint q(p);
  b2AABB box;
  box.lowerBound = p - b2Vec2(1e-3f, 1e-3f);
  box.upperBound = p + b2Vec2(1e-3f, 1e-3f);
  world.QueryAABB(&q, box);
  return q.found;
}

}  // namespace

void Physics::cast_fan_broadphase(Vec2 origin, const std::vector<double>& angles, double max_range_m,
                                  std::vector<std::vector<RayHit>>* hits, const BeamFan* fan) const {
  hits->resize(angles.size());
  b2Vec2 p1(static_cast<float>(origin.x), static_cast<float>(origin.y));
  const std::vector<b2Fixture*> inside = fixtures_containing(impl_->world, p1);
  for (size_t i = 0; i < angles.size(); ++i) {
    std::vector<RayHit>& out = (*hits)[i];
    out.clear();
    b2Vec2 p2(static_cast<float>(origin.x + max_range_m * std::cos(angles[i])),
              static_cast<float>(origin.y + max_range_m * std::sin(angles[i])));
    AllHits cb(impl_->primitives, p1, p2, max_range_m, &out, fan);
    impl_->world.RayCast(&cb, p1, p2);
    for (b2Fixture* f : inside) cb.add(f, 0.0f);
  }
}

void Physics::cast_fan(Vec2 origin, const std::vector<double>& angles, double max_range_m,
                       std::vector<std::vector<RayHit>>* hits, const BeamFan* fan) const {
  hits->resize(angles.size());
  const FixtureGrid& g = impl_->grid;
  b2Vec2 p1(static_cast<float>(origin.x), static_cast<float>(origin.y));
  const std::vector<b2Fixture*> inside = fixtures_containing(impl_->world, p1);
  const double gx1 = g.x0 + g.nx * FixtureGrid::kCell, gy1 = g.y0 + g.ny * FixtureGrid::kCell;
  for (size_t i = 0; i < angles.size(); ++i) {
    std::vector<RayHit>& out = (*hits)[i];
    out.clear();
    b2Vec2 p2(static_cast<float>(origin.x + max_range_m * std::cos(angles[i])),
              static_cast<float>(origin.y + max_range_m * std::sin(angles[i])));
    AllHits cb(impl_->primitives, p1, p2, max_range_m, &out, fan);
    if (!g.fixtures.empty()) {
      // The segment p1 -> p2 in fractions t in [0, 1], clipped to the grid.
      const double ox = p1.x, oy = p1.y, dx = static_cast<double>(p2.x) - p1.x, dy = static_cast<double>(p2.y) - p1.y;
      double t0 = 0.0, t1 = 1.0;
      auto slab = [&](double o, double d, double lo, double hi) {
        if (std::fabs(d) < 1e-12) return o >= lo && o <= hi;
        double a = (lo - o) / d, b = (hi - o) / d;
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
        return t0 <= t1;
      };
      if (slab(ox, dx, g.x0, gx1) && slab(oy, dy, g.y0, gy1)) {
        const double inv = 1.0 / FixtureGrid::kCell;
        const double sx = ox + t0 * dx, sy = oy + t0 * dy;
        int ix = std::clamp(static_cast<int>(std::floor((sx - g.x0) * inv)), 0, g.nx - 1);
        int iy = std::clamp(static_cast<int>(std::floor((sy - g.y0) * inv)), 0, g.ny - 1);
        const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
        const double big = 1e300;
        // Amanatides and Woo: the fractions at which the walk crosses the
        // next vertical and horizontal cell boundary, and their spacing.
        double next_x = std::fabs(dx) < 1e-12 ? big : (g.x0 + (ix + (dx > 0)) * FixtureGrid::kCell - ox) / dx;
        double next_y = std::fabs(dy) < 1e-12 ? big : (g.y0 + (iy + (dy > 0)) * FixtureGrid::kCell - oy) / dy;
        const double delta_x = std::fabs(dx) < 1e-12 ? big : FixtureGrid::kCell / std::fabs(dx);
        const double delta_y = std::fabs(dy) < 1e-12 ? big : FixtureGrid::kCell / std::fabs(dy);
        const double pad_t = 2.0 * FixtureGrid::kPad / std::max(1e-9, max_range_m);
        const uint32_t ray = ++g.ray;
        if (ray == 0) std::fill(g.seen.begin(), g.seen.end(), 0);  // after 4 billion rays
        float max_fraction = 1.0f;
        double enter = t0;
        bool stop = false;
        while (!stop && enter <= std::min(t1, static_cast<double>(max_fraction) + pad_t)) {
          const size_t cell = static_cast<size_t>(iy) * g.nx + ix;
          for (uint32_t k = g.first[cell]; k < g.first[cell + 1] && !stop; ++k) {
            const uint32_t fi = g.items[k];
            if (g.seen[fi] == ray) continue;
            g.seen[fi] = ray;
            b2Fixture* f = g.fixtures[fi];
            // What b2World::RayCast does per candidate: the shape's own test
            // against the current maximum fraction, then the callback, whose
            // answer ends (0), clips (> 0) or ignores (< 0) as there.
            b2RayCastInput input{p1, p2, max_fraction};
            b2RayCastOutput hit;
            if (!f->RayCast(&hit, input, 0)) continue;
            const b2Vec2 point = (1.0f - hit.fraction) * p1 + hit.fraction * p2;
            const float v = cb.ReportFixture(f, point, hit.normal, hit.fraction);
            if (v == 0.0f) stop = true;
            else if (v > 0.0f) max_fraction = v;
          }
          if (next_x < next_y) {
            ix += step_x;
            enter = next_x;
            next_x += delta_x;
            if (ix < 0 || ix >= g.nx) break;
          } else {
            iy += step_y;
            enter = next_y;
            next_y += delta_y;
            if (iy < 0 || iy >= g.ny) break;
          }
        }
      }
    }
    for (b2Fixture* f : inside) cb.add(f, 0.0f);
  }
}

}  // namespace hphs
