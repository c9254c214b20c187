#include "machine/cut_pieces.hpp"

#include <map>

#include "sim/bond_components.hpp"

namespace machine {

SeparationWatch::SeparationWatch(const sim::Simulation& s, const std::vector<int>& clamped, double beyond_x)
    : s_(s), clamped_(clamped) {
  for (int p = 0; p < s.model.size(); ++p)
    if (s.state.x[p].x() > beyond_x) free_.push_back(p);
}

bool SeparationWatch::separated() const {
  const std::vector<int> comp = sim::bond_components(s_);
  std::vector<char> held(s_.model.size(), 0);
  for (int p : clamped_) held[comp[p]] = 1;
  for (int p : free_)
    if (held[comp[p]]) return false;
  return true;
}

CutFaces measure_faces(const sim::Simulation& s, const std::vector<sim::Vec3>& x0, int clamped_particle,
                       const std::vector<int>& broken, double cut_x, const sim::Vec3& normal_to_free_end,
                       double half_thickness, double cell) {
  const std::vector<int> comp = sim::bond_components(s);
  const int stubble = comp[clamped_particle];
  std::map<int, int> beyond;
  for (int p = 0; p < s.model.size(); ++p)
    if (x0[p].x() > cut_x + half_thickness && comp[p] != stubble) ++beyond[comp[p]];
  int free_end = -1, most = 0;
  for (const auto& [c, count] : beyond)
    if (count > most) {
      most = count;
      free_end = c;
    }
  stem::SectionInput in;
  in.position = x0;
  in.radius = s.model.radius;
  in.plane_point = sim::Vec3(cut_x, 0, 0);
  in.plane_normal = normal_to_free_end;
  in.blade_half_thickness = half_thickness;
  in.cell = cell;
  for (int p = 0; p < s.model.size(); ++p) in.side.push_back(comp[p] == stubble ? -1 : comp[p] == free_end ? 1 : 0);
  for (int k : broken) {
    const int i = s.bond_model.i[k], j = s.bond_model.j[k];
    const sim::Vec3 mid = 0.5 * (x0[i] + x0[j]);
    in.breaks.push_back(mid);
    const int si = in.side[i], sj = in.side[j];
    // a bond between the two pieces counts for the side of the plane its midpoint is on
    in.break_side.push_back(si == sj   ? si
                            : si == 0  ? sj
                            : sj == 0  ? si
                            : (mid - in.plane_point).dot(in.plane_normal) < 0 ? -1
                                                                             : 1);
  }
  return {stem::face_quality(in, -1), stem::face_quality(in, +1)};
}

}  // namespace machine
