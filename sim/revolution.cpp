#include "sim/revolution.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace sim {

Revolution revolution_about(const TriangleMesh& mesh, const Vec3& axis) {
  Revolution out;
  const auto& v = mesh.vertices();
  const double scale = std::max(mesh.bounding_radius(), 1e-300);
  const double key = 1e-9 * scale;  // rounding of (rho, z) into rings: far below any mesh's detail
  const Vec3 a = axis.normalized();
  const Vec3 e1 = a.unitOrthogonal(), e2 = a.cross(e1);
  std::vector<double> phi(v.size(), 0.0);
  std::vector<bool> on_axis(v.size(), false);
  std::map<std::pair<long long, long long>, std::vector<double>> rings;
  double rho_max = 0;
  for (size_t k = 0; k < v.size(); ++k) {
    const double z = v[k].dot(a);
    const Vec3 radial = v[k] - z * a;
    const double rho = radial.norm();
    if (rho < key) {  // a vertex on the axis is fixed by any spin
      on_axis[k] = true;
      continue;
    }
    phi[k] = std::atan2(radial.dot(e2), radial.dot(e1));
    rho_max = std::max(rho_max, rho);
    rings[{std::llround(rho / key), std::llround(z / key)}].push_back(phi[k]);
  }
  if (rings.empty()) return out;
  const size_t n = rings.begin()->second.size();
  if (n < 3) return out;
  const double step = 2 * kPi / static_cast<double>(n);
  const double angle_tol = 1e-6 * step;
  for (auto& [ring, angles] : rings) {
    if (angles.size() != n) return out;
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
  if (widest > step + angle_tol) return out;
  out.is_revolution = true;
  out.segments = static_cast<int>(n);
  out.tolerance = 2 * rho_max * (1 - std::cos(0.5 * widest));
  return out;
}

}  // namespace sim
