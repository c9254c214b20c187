#include "sim/walls.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

double PrescribedMotion::factor(double t) const {
  const double s = t - start_time;
  if (s <= 0) return 0.0;
  if (ramp_time <= 0 || s >= ramp_time) return 1.0;
  return 0.5 * (1 - std::cos(kPi * s / ramp_time));
}

namespace {
// How far the wall's surface reaches from its origin (a rotation by an angle moves it by at most
// the angle times this), m.
double reach_of(const Wall& w) {
  return w.kind == WallKind::mesh ? w.mesh->bounding_radius() : w.kind == WallKind::cylinder ? w.radius + w.half_length : 0.0;
}
// Its axis of revolution (local; zero: none) and how far a spin about it moves the surface at most.
struct Revolution {
  Vec3 axis_local;
  double tolerance;
};
Revolution revolution_of(const Wall& w) {
  if (w.kind == WallKind::cylinder) return {w.axis_local, 0.0};
  return {w.spin_axis_local, w.spin_tolerance};
}
}  // namespace

// The rotation since the build split into a twist about the wall's axis of revolution (its axis
// at the build) and a swing of that axis: the twist moves the surface by at most
// spin_tolerance, the swing by its angle times the reach.
double Wall::moved_since_build() const {
  auto angle = [](const Quat& q) {
    return 2.0 * std::abs(std::asin(std::min(1.0, q.vec().norm())));
  };
  const double reach = reach_of(*this);
  const Quat q = state.orientation * state.orientation_at_build.inverse();
  const Revolution rev = revolution_of(*this);
  double rotation = angle(q) * reach;
  if (rev.axis_local.squaredNorm() > 0) {
    const Vec3 a = (state.orientation_at_build * rev.axis_local).normalized();
    const Vec3 along = q.vec().dot(a) * a;
    Quat twist(q.w(), along.x(), along.y(), along.z());
    twist = twist.norm() > 0 ? twist.normalized() : Quat::Identity();  // a half turn across the axis: no twist
    const Quat swing = q * twist.inverse();
    rotation = angle(swing) * reach + std::min(angle(twist) * reach, rev.tolerance);
  }
  return (state.origin - state.origin_at_build).norm() + rotation;
}

// The same bound over the next `span` seconds from the velocities now (the prescribed ones where
// larger): the spin about the axis of revolution moves the surface by at most its tolerance.
double Wall::travel_bound(double span) const {
  const double reach = reach_of(*this);
  const double speed = std::max(state.velocity.norm(), external_motion ? 0.0 : motion.velocity.norm());
  Vec3 omega = state.angular_velocity;
  if (!external_motion && motion.angular.norm() > omega.norm()) omega = motion.angular;
  const Revolution rev = revolution_of(*this);
  double rotation = omega.norm() * span * reach;
  if (rev.axis_local.squaredNorm() > 0) {
    const Vec3 a = (state.orientation * rev.axis_local).normalized();
    const double spin = omega.dot(a);
    const double swing = (omega - spin * a).norm();
    rotation = swing * span * reach + std::min(std::abs(spin) * span * reach, rev.tolerance);
  }
  return speed * span + rotation;
}

// Analytic cylinder (rod or tube) of finite length; the end caps are not contact surfaces.
static int cylinder_hit(const Wall& w, const Vec3& c, double r, double extra_length,
                        WallHit* out) {
  const Vec3 a = w.state.orientation * w.axis_local;
  const Vec3 rel = c - w.state.origin;
  const double s = rel.dot(a);
  if (std::abs(s) > w.half_length + extra_length) return 0;
  const Vec3 radial = rel - s * a;
  const double rho = radial.norm();
  if (rho == 0.0) return 0;
  const Vec3 u = radial / rho;
  const double gap = w.inside ? w.radius - rho : rho - w.radius;  // centre to surface
  const double overlap = r - gap;
  if (overlap <= 0 || gap <= -r) return 0;
  out[0] = {w.state.origin + s * a + w.radius * u, w.inside ? Vec3(-u) : u, overlap};
  return 1;
}

int wall_hits(const Wall& w, const Vec3& c, double r, WallHit* out) {
  switch (w.kind) {
    case WallKind::plane: {
      const Vec3 n = w.state.orientation * w.normal_local;
      const double dist = (c - w.state.origin).dot(n);
      if (dist >= r || dist <= -r) return 0;
      out[0] = {c - dist * n, n, r - dist};
      return 1;
    }
    case WallKind::cylinder:
      return cylinder_hit(w, c, r, 0.0, out);
    case WallKind::mesh: {
      thread_local std::vector<TriangleHit> hits;
      w.mesh->sphere_contacts(w.state.orientation.toRotationMatrix(), w.state.origin, c, r, hits);
      int n = 0;
      for (const auto& h : hits) {
        if (n == 4) break;
        out[n++] = {h.point, h.normal, r - h.distance};
      }
      return n;
    }
  }
  return 0;
}

bool wall_near(const Wall& w, const Vec3& c, double r, double margin) {
  switch (w.kind) {
    case WallKind::plane: {
      const double dist = (c - w.state.origin).dot(w.state.orientation * w.normal_local);
      return dist < r + margin && dist > -r;
    }
    case WallKind::cylinder: {
      WallHit h[1];
      return cylinder_hit(w, c, r + margin, margin, h) > 0;
    }
    case WallKind::mesh:
      return w.mesh->near(w.state.orientation.toRotationMatrix(), w.state.origin, c, r, margin);
  }
  return false;
}

}  // namespace sim
