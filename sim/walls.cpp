#include "sim/walls.hpp"

#include <cmath>

namespace sim {

double PrescribedMotion::factor(double t) const {
  const double s = t - start_time;
  if (s <= 0) return 0.0;
  if (ramp_time <= 0 || s >= ramp_time) return 1.0;
  return 0.5 * (1 - std::cos(kPi * s / ramp_time));
}

// The rotation since the build split into a twist about the wall's axis of revolution (its axis
// at the build) and a swing of that axis: the twist moves the surface by at most
// spin_tolerance, the swing by its angle times the reach.
double Wall::moved_since_build() const {
  auto angle = [](const Quat& q) {
    return 2.0 * std::abs(std::asin(std::min(1.0, q.vec().norm())));
  };
  const double reach = kind == WallKind::mesh ? mesh->bounding_radius()
                       : kind == WallKind::cylinder ? radius + half_length
                                                    : 0.0;
  const Quat q = state.orientation * state.orientation_at_build.inverse();
  const Vec3 axis_local = kind == WallKind::cylinder ? this->axis_local : spin_axis_local;
  double rotation = angle(q) * reach;
  if (axis_local.squaredNorm() > 0) {
    const double tolerance = kind == WallKind::cylinder ? 0.0 : spin_tolerance;
    const Vec3 a = (state.orientation_at_build * axis_local).normalized();
    const Vec3 along = q.vec().dot(a) * a;
    Quat twist(q.w(), along.x(), along.y(), along.z());
    twist = twist.norm() > 0 ? twist.normalized() : Quat::Identity();  // a half turn across the axis: no twist
    const Quat swing = q * twist.inverse();
    rotation = angle(swing) * reach + std::min(angle(twist) * reach, tolerance);
  }
  return (state.origin - state.origin_at_build).norm() + rotation;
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
