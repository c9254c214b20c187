#include "machine/cutter_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace machine {

double bevel_width(const CutterSpec& s) {
  const double ground = s.double_bevel ? 0.5 * (s.thickness - s.edge_land) : s.thickness - s.edge_land;
  return ground / std::tan(s.bevel_angle * sim::kPi / 180.0);
}

std::shared_ptr<sim::TriangleMesh> make_cutter_mesh(const CutterSpec& s) {
  auto bad = [](const std::string& what) { throw sim::UserError("cutter mesh: " + what); };
  if (!(s.diameter > 0)) bad("diameter must be > 0");
  if (!(s.thickness > 0)) bad("thickness must be > 0");
  if (!(s.bevel_angle > 0 && s.bevel_angle < 90)) bad("bevel_angle must be between 0 and 90 degrees");
  if (!(s.edge_land >= 0 && s.edge_land < s.thickness)) bad("edge_land must be >= 0 and below the thickness");
  if (s.teeth < 0 || (s.teeth > 0 && !(s.tooth_depth > 0))) bad("teeth need a tooth_depth > 0");
  if (!(s.max_edge_length > 0)) bad("max_edge_length must be > 0");
  if (!(s.face_growth > 1)) bad("face_growth must be > 1");
  if (!(s.fine_depth >= 0)) bad("fine_depth must be >= 0");
  const double R = 0.5 * s.diameter, rb = 0.5 * s.bore_diameter, h = 0.5 * s.thickness;
  const double bw = bevel_width(s);
  if (!(rb > 0) || !(rb < R - bw - s.tooth_depth))
    bad("bore_diameter must be > 0 and leave the bevel and the teeth room: bevel width " + std::to_string(bw * 1e3) +
        " mm, tooth depth " + std::to_string(s.tooth_depth * 1e3) + " mm, radius " + std::to_string(R * 1e3) + " mm");
  // The edge profile (r, z), closed, counter-clockwise seen with r to the right and z up,
  // so that revolving it about z gives outward normals. `edge` marks the points that the
  // teeth move inward.
  struct P {
    double r, z;
    bool edge;
  };
  std::vector<P> prof;
  if (s.double_bevel) {
    prof = {{rb, -h, false}, {R - bw, -h, true}, {R, -0.5 * s.edge_land, true},
            {R, 0.5 * s.edge_land, true}, {R - bw, h, true}, {rb, h, false}};
  } else {
    prof = {{rb, -h, false}, {R, -h, true}, {R, -h + s.edge_land, true}, {R - bw, h, true}, {rb, h, false}};
  }
  // drop a zero land's repeated point
  for (size_t k = 0; k + 1 < prof.size();)
    if (std::abs(prof[k].r - prof[k + 1].r) < 1e-15 && std::abs(prof[k].z - prof[k + 1].z) < 1e-15)
      prof.erase(prof.begin() + static_cast<long>(k) + 1);
    else
      ++k;
  // Rings on the two faces, from where each face meets the edge in to `fine_depth`, the first
  // max_edge_length wide and each next one face_growth times wider: the triangles near the rim,
  // where the stem touches, are then compact. (A sliver from the bore to the rim has a bounding
  // box that every query near the rim overlaps; the slivers left, from the last ring to the
  // bore, have boxes that end inside that ring and so never meet a query near the rim.)
  auto rings = [&](double r_out) {
    std::vector<double> r;
    double w = s.max_edge_length, x = r_out - w;
    while (x > rb + 0.5 * w && r_out - x <= s.fine_depth) {
      r.push_back(x);
      w *= s.face_growth;
      x -= w;
    }
    return r;
  };
  {
    std::vector<P> fine;
    for (size_t k = 0; k < prof.size(); ++k) {
      const P a = prof[k], b = prof[(k + 1) % prof.size()];
      fine.push_back(a);
      const bool face = a.z == b.z && std::abs(a.z) == h && a.r != b.r;
      if (!face) continue;
      std::vector<double> r = rings(std::max(a.r, b.r));
      if (a.r < b.r) std::reverse(r.begin(), r.end());  // keep the profile's order
      for (double x : r) fine.push_back({x, a.z, false});
    }
    prof = fine;
  }
  int n = std::max(3, static_cast<int>(std::ceil(2 * sim::kPi * R / s.max_edge_length)));
  if (s.teeth > 0) n = (n + s.teeth - 1) / s.teeth * s.teeth;  // every tooth alike, its tip on a vertex
  const int np = static_cast<int>(prof.size());
  std::vector<sim::Vec3> v;
  v.reserve(static_cast<size_t>(n) * np);
  for (int k = 0; k < n; ++k) {
    const double a = 2 * sim::kPi * k / n;
    // sawtooth: from each tooth's tip (full radius) the rim falls back linearly by the tooth
    // depth, then rises sharply to the next tip
    double drop = 0;
    if (s.teeth > 0) {
      const int per = n / s.teeth;
      drop = s.tooth_depth * static_cast<double>(k % per) / per;
    }
    for (const auto& p : prof) {
      // the teeth move the edge in by `drop`, and the face rings by a share that falls to 0 at
      // the bore, so that every ring stays inside the next
      const double r_edge_in = R - bw;
      const double r = p.edge ? p.r - drop : p.r - drop * std::max(0.0, (p.r - rb) / (r_edge_in - rb));
      v.emplace_back(r * std::cos(a), r * std::sin(a), p.z);
    }
  }
  std::vector<std::array<int, 3>> t;
  t.reserve(static_cast<size_t>(2) * n * np);
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    for (int j = 0; j < np; ++j) {
      const int j1 = (j + 1) % np;
      const int a = k * np + j, b = k * np + j1, c = k1 * np + j1, d = k1 * np + j;
      // profile direction j -> j1 is counter-clockwise in (r, z); the angle grows with k
      t.push_back({a, d, c});
      t.push_back({a, c, b});
    }
  }
  return std::make_shared<sim::TriangleMesh>(std::move(v), std::move(t), "cutter");
}

}  // namespace machine
