#include "sim/mass_properties.hpp"

namespace sim {

MassProperties mass_properties(const TriangleMesh& mesh) {
  MassProperties m;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  const auto& p = mesh.vertices();
  for (const auto& f : mesh.triangles()) {
    const Vec3 &a = p[f[0]], &b = p[f[1]], &c = p[f[2]];
    const double v = a.dot(b.cross(c)) / 6.0;
    const Vec3 s = a + b + c;
    m.volume += v;
    first += v * s / 4.0;  // the tetrahedron's centroid is s / 4
    second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (!(m.volume > 0)) throw UserError("mesh '" + mesh.source() + "' encloses no volume (open or inside out)");
  m.centroid = first / m.volume;
  const Mat3 C = second - m.volume * m.centroid * m.centroid.transpose();
  m.inertia = C.trace() * Mat3::Identity() - C;
  return m;
}

}  // namespace sim
