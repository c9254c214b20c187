#include "sim/revolution.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sim {

Revolution revolution_about(const TriangleMesh& mesh, const Vec3& axis) {
  Revolution out;
  const auto& v = mesh.vertices();
  const double scale = std::max(mesh.bounding_radius(), 1e-300);
  // How far a vertex may sit off its ideal ring: a mesh read through assimp has single-precision
  // coordinates (6e-8 relative), so 1e-6 of the mesh's size; still far below any mesh's detail.
  const double key = 1e-6 * scale;
  const Vec3 a = axis.normalized();
  const Vec3 e1 = a.unitOrthogonal(), e2 = a.cross(e1);
  std::vector<double> phi(v.size(), 0.0), rho(v.size(), 0.0), height(v.size(), 0.0);
  std::vector<bool> on_axis(v.size(), false);
  std::vector<int> off_axis;
  double rho_max = 0;
  for (size_t k = 0; k < v.size(); ++k) {
    height[k] = v[k].dot(a);
    const Vec3 radial = v[k] - height[k] * a;
    rho[k] = radial.norm();
    if (rho[k] < key) {  // a vertex on the axis is fixed by any spin
      on_axis[k] = true;
      continue;
    }
    phi[k] = std::atan2(radial.dot(e2), radial.dot(e1));
    rho_max = std::max(rho_max, rho[k]);
    off_axis.push_back(static_cast<int>(k));
  }
  // rings: vertices whose height and radius agree within `key` (clustered, not binned, so that
  // a file's rounding of the coordinates cannot split a ring at a bin's edge)
  std::sort(off_axis.begin(), off_axis.end(), [&](int p, int q) { return height[p] < height[q]; });
  std::vector<std::vector<double>> rings;
  std::vector<double> ring_rho;
  for (size_t lo = 0; lo < off_axis.size();) {
    size_t hi = lo + 1;
    while (hi < off_axis.size() && height[off_axis[hi]] - height[off_axis[hi - 1]] < key) ++hi;
    std::vector<int> level(off_axis.begin() + lo, off_axis.begin() + hi);
    std::sort(level.begin(), level.end(), [&](int p, int q) { return rho[p] < rho[q]; });
    for (size_t r0 = 0; r0 < level.size();) {
      size_t r1 = r0 + 1;
      while (r1 < level.size() && rho[level[r1]] - rho[level[r1 - 1]] < key) ++r1;
      rings.emplace_back();
      ring_rho.push_back(rho[level[r0]]);
      for (size_t q = r0; q < r1; ++q) rings.back().push_back(phi[level[q]]);
      r0 = r1;
    }
    lo = hi;
  }
  if (rings.empty()) return out;
  const size_t n = rings.front().size();
  if (n < 3) return out;
  const double step = 2 * kPi / static_cast<double>(n);
  for (size_t r = 0; r < rings.size(); ++r) {
    auto& angles = rings[r];
    if (angles.size() != n) return out;
    const double angle_tol = 2 * key / ring_rho[r];  // the angle two vertices' noise can make
    if (angle_tol > 0.1 * step) return out;           // too close to the axis to tell
    std::sort(angles.begin(), angles.end());
    for (size_t k = 0; k < n; ++k) {
      const double next = k + 1 < n ? angles[k + 1] : angles[0] + 2 * kPi;
      if (std::abs(next - angles[k] - step) > angle_tol) return out;
    }
  }
  // the widest angle any triangle spans (between its off-axis vertices)
  double widest = 0;
  for (const auto& t : mesh.triangles()) {
    for (int p = 0; p < 3; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (on_axis[t[p]] || on_axis[t[q]]) continue;
        double d = std::abs(phi[t[p]] - phi[t[q]]);
        d = std::min(d, 2 * kPi - d);
        widest = std::max(widest, d);
      }
  }
  if (widest > 1.01 * step) return out;
  out.is_revolution = true;
  out.segments = static_cast<int>(n);
  // the facets' sagitta, twice (the mesh and its spun copy), and each vertex's distance off its ring
  out.tolerance = 2 * rho_max * (1 - std::cos(0.5 * widest)) + 2 * key;
  return out;
}

}  // namespace sim
