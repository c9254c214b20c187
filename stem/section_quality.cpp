#include "stem/section_quality.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace stem {

FaceQuality not_measured(int side) {
  FaceQuality q;
  q.side = side;
  q.mean_height = q.rq = q.peak_to_valley = q.damage_mean = q.damage_max = q.torn_fraction = NAN;
  return q;
}

FaceQuality face_quality(const SectionInput& in, int side) {
  const size_t n = in.position.size();
  if (in.radius.size() != n || in.side.size() != n || in.break_side.size() != in.breaks.size())
    throw sim::UserError("section quality: positions, radii and sides differ in size");
  if (side != -1 && side != 1) throw sim::UserError("section quality: side must be -1 (stubble) or +1 (free end)");
  const sim::Vec3 nrm = in.plane_normal.normalized();
  // u, v: any orthonormal pair in the plane
  const sim::Vec3 u_axis = (std::abs(nrm.x()) < 0.9 ? sim::Vec3::UnitX() : sim::Vec3::UnitY()).cross(nrm).normalized();
  const sim::Vec3 v_axis = nrm.cross(u_axis);
  double cell = in.cell;
  if (!(cell > 0)) {
    double sum = 0;
    for (double r : in.radius) sum += 2 * r;
    cell = n ? sum / static_cast<double>(n) : 1e-3;
  }
  FaceQuality q;
  q.side = side;
  std::map<std::pair<long, long>, double> top;  // column -> face height
  for (size_t p = 0; p < n; ++p) {
    if (in.side[p] != side) continue;
    const sim::Vec3 rel = in.position[p] - in.plane_point;
    const double a = rel.dot(u_axis), b = rel.dot(v_axis);
    if (in.section_radius > 0 && std::hypot(a, b) > in.section_radius) continue;
    const std::pair<long, long> key{static_cast<long>(std::floor(a / cell)), static_cast<long>(std::floor(b / cell))};
    const double h = rel.dot(nrm) + (side < 0 ? in.radius[p] : -in.radius[p]);  // stubble: a top; free end: a bottom
    auto it = top.find(key);
    if (it == top.end()) top.emplace(key, h);
    else it->second = side < 0 ? std::max(it->second, h) : std::min(it->second, h);
  }
  q.columns = static_cast<int>(top.size());
  if (q.columns > 0) {
    double sum = 0;
    double lo = 1e300, hi = -1e300;
    for (const auto& [key, h] : top) {
      sum += h;
      lo = std::min(lo, h);
      hi = std::max(hi, h);
      q.u.push_back((key.first + 0.5) * cell);
      q.v.push_back((key.second + 0.5) * cell);
      q.height.push_back(h);
    }
    q.mean_height = sum / q.columns;
    double ss = 0;
    for (double h : q.height) ss += (h - q.mean_height) * (h - q.mean_height);
    q.rq = std::sqrt(ss / q.columns);
    q.peak_to_valley = hi - lo;
    // torn: the face farther than a cell from the blade's face on this side
    const double blade_face = side * in.blade_half_thickness;
    int torn = 0;
    for (double h : q.height) torn += std::abs(h - blade_face) > cell ? 1 : 0;
    q.torn_fraction = static_cast<double>(torn) / q.columns;
  }
  double dsum = 0;
  for (size_t k = 0; k < in.breaks.size(); ++k) {
    if (in.break_side[k] != side) continue;
    const double d = std::abs((in.breaks[k] - in.plane_point).dot(nrm));
    ++q.broken_bonds;
    dsum += d;
    q.damage_max = std::max(q.damage_max, d);
  }
  if (q.broken_bonds) q.damage_mean = dsum / q.broken_bonds;
  return q;
}

}  // namespace stem
