// Distances between primitives.
#include "control/geometry.h"

#include <algorithm>
#include <cmath>

namespace qtree::control {

namespace {

Eigen::Vector3d SafeNormal(const Eigen::Vector3d& d, const Eigen::Vector3d& fallback) {
  const double n = d.norm();
  return n > 1e-12 ? Eigen::Vector3d(d / n) : fallback;
}

// Closest point of a box to a point (the point itself when inside), and whether it is inside.
Eigen::Vector3d ClosestOnBox(const sim::ObstacleShape& box, const Eigen::Vector3d& p, bool* inside) {
  const Eigen::Vector3d local = box.R_WB.transpose() * (p - box.a_W);
  Eigen::Vector3d clamped = local.cwiseMax(-box.half).cwiseMin(box.half);
  *inside = (clamped - local).norm() < 1e-12;
  return box.a_W + box.R_WB * clamped;
}

}  // namespace

void ClosestSegmentSegment(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                           const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, double* s,
                           double* t) {
  // the classic clamped solution of the 2x2 least-squares problem
  const Eigen::Vector3d d1 = a1 - a0, d2 = b1 - b0, r = a0 - b0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kEps = 1e-12;
  if (a <= kEps && e <= kEps) {
    *s = *t = 0.0;
    return;
  }
  if (a <= kEps) {
    *s = 0.0;
    *t = std::clamp(f / e, 0.0, 1.0);
    return;
  }
  const double c = d1.dot(r);
  if (e <= kEps) {
    *t = 0.0;
    *s = std::clamp(-c / a, 0.0, 1.0);
    return;
  }
  const double b = d1.dot(d2), denom = a * e - b * b;
  *s = denom > kEps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  *t = (b * *s + f) / e;
  if (*t < 0.0) {
    *t = 0.0;
    *s = std::clamp(-c / a, 0.0, 1.0);
  } else if (*t > 1.0) {
    *t = 1.0;
    *s = std::clamp((b - c) / a, 0.0, 1.0);
  }
}

Proximity CapsuleCapsule(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double ra,
                         const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, double rb) {
  double s, t;
  ClosestSegmentSegment(a0, a1, b0, b1, &s, &t);
  const Eigen::Vector3d pa = a0 + s * (a1 - a0), pb = b0 + t * (b1 - b0);
  Proximity p;
  p.normal = SafeNormal(pa - pb, Eigen::Vector3d::UnitZ());
  p.distance = (pa - pb).norm() - ra - rb;
  p.p1 = pa - ra * p.normal;
  p.p2 = pb + rb * p.normal;
  return p;
}

Proximity CapsuleObstacle(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double ra,
                          const sim::ObstacleShape& o) {
  using Kind = sim::ObstacleShape::Kind;
  if (o.kind == Kind::kCapsule) return CapsuleCapsule(a0, a1, ra, o.a_W, o.b_W, o.radius);
  Proximity p;
  if (o.kind == Kind::kPlane) {
    const Eigen::Vector3d& low = a0.z() < a1.z() ? a0 : a1;
    p.normal = Eigen::Vector3d::UnitZ();
    p.distance = low.z() - ra - o.height;
    p.p1 = low - ra * p.normal;
    p.p2 = Eigen::Vector3d(low.x(), low.y(), o.height);
    return p;
  }
  // box: the segment point closest to the box, by golden-section search on the convex
  // distance function, refined from the best of a few samples
  auto dist_at = [&](double s, Eigen::Vector3d* on_box, bool* inside) {
    const Eigen::Vector3d q = a0 + s * (a1 - a0);
    *on_box = ClosestOnBox(o, q, inside);
    return (q - *on_box).norm();
  };
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 24; ++it) {
    const double m1 = lo + (hi - lo) * 0.382, m2 = lo + (hi - lo) * 0.618;
    Eigen::Vector3d x;
    bool in;
    if (dist_at(m1, &x, &in) < dist_at(m2, &x, &in)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  const double s = 0.5 * (lo + hi);
  Eigen::Vector3d on_box;
  bool inside = false;
  const double d = dist_at(s, &on_box, &inside);
  const Eigen::Vector3d q = a0 + s * (a1 - a0);
  if (inside) {
    // the axis enters the box: report a penetration as deep as the capsule's radius
    p.normal = SafeNormal(q - o.a_W, Eigen::Vector3d::UnitZ());
    p.distance = -ra;
    p.p1 = q;
    p.p2 = q;
    return p;
  }
  p.normal = SafeNormal(q - on_box, Eigen::Vector3d::UnitZ());
  p.distance = d - ra;
  p.p1 = q - ra * p.normal;
  p.p2 = on_box;
  return p;
}

}  // namespace qtree::control
