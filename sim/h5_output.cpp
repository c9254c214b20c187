#include "sim/h5_output.hpp"

#include <hdf5.h>

#include <cstdio>
#include <fstream>

namespace sim {

namespace {

struct BreakRow {
  std::int64_t step;
  double time;
  std::int32_t bond;
  std::int64_t id_i, id_j;
  double x, y, z;
  std::uint8_t mode;
  double sigma, tau;
  std::uint8_t dominant;
  double tension_term, bending_term, shear_term, twist_term;
  std::int8_t side;
  double grain_angle;
};

void check(herr_t e, const std::string& what) {
  if (e < 0) throw UserError("HDF5 error while " + what);
}

hid_t make_extendible_2d(hid_t loc, const char* name, hsize_t ncol) {
  hsize_t dims[2] = {0, ncol}, maxd[2] = {H5S_UNLIMITED, ncol}, chunk[2] = {1024, ncol};
  hid_t space = H5Screate_simple(2, dims, maxd);
  hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(plist, 2, chunk);
  H5Pset_deflate(plist, 4);
  hid_t d = H5Dcreate2(loc, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, plist, H5P_DEFAULT);
  H5Pclose(plist);
  H5Sclose(space);
  return d;
}

void write_string_attr(hid_t obj, const std::string& name, const std::string& value) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 1);
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, value.c_str());
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

void write_double_attr(hid_t obj, const std::string& name, double v) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  H5Sclose(space);
}

template <class T>
void write_1d(hid_t loc, const char* name, hid_t type, const std::vector<T>& v, const char* unit) {
  hsize_t n = v.size();
  hid_t space = H5Screate_simple(1, &n, nullptr);
  hid_t d = H5Dcreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (n) H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  if (unit) write_string_attr(d, "unit", unit);
  H5Dclose(d);
  H5Sclose(space);
}

template <class T>
void write_2d(hid_t loc, const char* name, hid_t type, const std::vector<T>& v, hsize_t ncol,
              const char* unit) {
  hsize_t dims[2] = {v.size() / ncol, ncol};
  hid_t space = H5Screate_simple(2, dims, nullptr);
  hid_t d = H5Dcreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (!v.empty()) H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  if (unit) write_string_attr(d, "unit", unit);
  H5Dclose(d);
  H5Sclose(space);
}

std::string base_name(const std::string& p) {
  const auto s = p.find_last_of('/');
  return s == std::string::npos ? p : p.substr(s + 1);
}

}  // namespace

H5Output::H5Output(const std::string& path, const std::vector<CurveColumn>& cols)
    : path_(path), ncol_(cols.size()) {
  xdmf_path_ = path_.substr(0, path_.size() - (path_.size() > 3 && path_.substr(path_.size() - 3) == ".h5" ? 3 : 0)) + ".xdmf";
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by us, once
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw UserError("cannot create output file '" + path + "'");
  write_string_attr(file_, "status", "running");
  write_string_attr(file_, "format", "stemcut-run 1 (docs/output.md)");
  curve_ = make_extendible_2d(file_, "curve", ncol_);
  std::string c, u;
  for (size_t k = 0; k < cols.size(); ++k) {
    c += (k ? "," : "") + cols[k].name;
    u += (k ? "," : "") + cols[k].unit;
  }
  write_string_attr(curve_, "columns", c);
  write_string_attr(curve_, "units", u);
  // bond_breaks: appendable compound table
  break_type_ = H5Tcreate(H5T_COMPOUND, sizeof(BreakRow));
  H5Tinsert(break_type_, "step", HOFFSET(BreakRow, step), H5T_NATIVE_INT64);
  H5Tinsert(break_type_, "time", HOFFSET(BreakRow, time), H5T_NATIVE_DOUBLE);
  H5Tinsert(break_type_, "bond", HOFFSET(BreakRow, bond), H5T_NATIVE_INT32);
  H5Tinsert(break_type_, "id_i", HOFFSET(BreakRow, id_i), H5T_NATIVE_INT64);
  H5Tinsert(break_type_, "id_j", HOFFSET(BreakRow, id_j), H5T_NATIVE_INT64);
  H5Tinsert(break_type_, "x", HOFFSET(BreakRow, x), H5T_NATIVE_DOUBLE);
  H5Tinsert(break_type_, "y", HOFFSET(BreakRow, y), H5T_NATIVE_DOUBLE);
  H5Tinsert(break_type_, "z", HOFFSET(BreakRow, z), H5T_NATIVE_DOUBLE);
  H5Tinsert(break_type_, "mode", HOFFSET(BreakRow, mode), H5T_NATIVE_UINT8);
  H5Tinsert(break_type_, "sigma", HOFFSET(BreakRow, sigma), H5T_NATIVE_DOUBLE);
  H5Tinsert(break_type_, "tau", HOFFSET(BreakRow, tau), H5T_NATIVE_DOUBLE);
  H5Tinsert(break_type_, "dominant", HOFFSET(BreakRow, dominant), H5T_NATIVE_UINT8);
  H5Tinsert(break_type_, "tension_term", HOFFSET(BreakRow, tension_term), H5T_NATIVE_DOUBLE);
  H5Tinsert(break_type_, "bending_term", HOFFSET(BreakRow, bending_term), H5T_NATIVE_DOUBLE);
  H5Tinsert(break_type_, "shear_term", HOFFSET(BreakRow, shear_term), H5T_NATIVE_DOUBLE);
  H5Tinsert(break_type_, "twist_term", HOFFSET(BreakRow, twist_term), H5T_NATIVE_DOUBLE);
  H5Tinsert(break_type_, "side", HOFFSET(BreakRow, side), H5T_NATIVE_INT8);
  H5Tinsert(break_type_, "grain_angle", HOFFSET(BreakRow, grain_angle), H5T_NATIVE_DOUBLE);
  hsize_t dims = 0, maxd = H5S_UNLIMITED, chunk = 512;
  hid_t space = H5Screate_simple(1, &dims, &maxd);
  hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(plist, 1, &chunk);
  H5Pset_deflate(plist, 4);
  breaks_ = H5Dcreate2(file_, "bond_breaks", break_type_, space, H5P_DEFAULT, plist, H5P_DEFAULT);
  H5Pclose(plist);
  H5Sclose(space);
  write_string_attr(breaks_, "units",
                    "step:-,time:s,bond:-,id_i:-,id_j:-,x:m,y:m,z:m,mode:1=sigma criterion 2=tau criterion 3=compressive criterion,sigma:Pa,tau:Pa,"
                    "dominant:1=tension 2=shear 3=bending 4=twist 5=axial push,tension_term:Pa,bending_term:Pa,shear_term:Pa,twist_term:Pa,"
                    "side:-1 below the reference plane 0 within it +1 above (0 without a plane),"
                    "grain_angle:rad (the bond's angle to the grain axis: 0 along, pi/2 across)");
  H5Gclose(H5Gcreate2(file_, "snapshots", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  flush();
}

H5Output::~H5Output() {
  if (file_ >= 0) {
    try { finish("interrupted"); } catch (...) {}
  }
}

void H5Output::set_attribute(const std::string& name, const std::string& value) {
  write_string_attr(file_, name, value);
}
void H5Output::set_attribute(const std::string& name, double value) {
  write_double_attr(file_, name, value);
}

void H5Output::write_static(const Simulation& s) {
  const auto& m = s.model;
  n_particles_ = m.size();
  hid_t g = H5Gcreate2(file_, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  write_1d(g, "id", H5T_NATIVE_INT64, m.id, nullptr);
  write_1d(g, "radius", H5T_NATIVE_DOUBLE, m.radius, "m");
  write_1d(g, "mass", H5T_NATIVE_DOUBLE, m.mass, "kg");
  write_1d(g, "material", H5T_NATIVE_INT32, m.material, nullptr);
  std::vector<std::int32_t> tag(m.tag.begin(), m.tag.end());
  write_1d(g, "tag", H5T_NATIVE_INT32, tag, nullptr);
  std::vector<std::int32_t> index(m.size());
  for (int p = 0; p < m.size(); ++p) index[p] = p;
  write_1d(g, "index", H5T_NATIVE_INT32, index, nullptr);  // XDMF point connectivity
  std::vector<double> x0;
  for (const auto& x : s.state.x) x0.insert(x0.end(), {x.x(), x.y(), x.z()});
  write_2d(g, "initial_position", H5T_NATIVE_DOUBLE, x0, 3, "m");
  H5Gclose(g);
  const auto& b = s.bond_model;
  g = H5Gcreate2(file_, "bonds", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  std::vector<std::int64_t> ids;
  std::vector<std::int32_t> idx;
  std::vector<double> len;
  for (int k = 0; k < b.size(); ++k) {
    ids.insert(ids.end(), {m.id[b.i[k]], m.id[b.j[k]]});
    idx.insert(idx.end(), {b.i[k], b.j[k]});
    len.push_back((s.state.x[b.j[k]] - s.state.x[b.i[k]]).norm());
  }
  write_2d(g, "particle_ids", H5T_NATIVE_INT64, ids, 2, nullptr);
  write_2d(g, "particle_index", H5T_NATIVE_INT32, idx, 2, nullptr);
  write_1d(g, "initial_length", H5T_NATIVE_DOUBLE, len, "m");
  write_1d(g, "radius", H5T_NATIVE_DOUBLE, b.radius, "m");
  write_1d(g, "normal_stiffness", H5T_NATIVE_DOUBLE, b.kn, "N/m^3");
  write_1d(g, "shear_stiffness", H5T_NATIVE_DOUBLE, b.ks, "N/m^3");
  write_1d(g, "normal_strength", H5T_NATIVE_DOUBLE, b.sigma_max, "Pa");
  write_1d(g, "shear_strength", H5T_NATIVE_DOUBLE, b.tau_max, "Pa");
  write_1d(g, "grain_angle", H5T_NATIVE_DOUBLE, b.grain_angle, "rad");
  H5Gclose(g);
  n_bonds_ = b.size();
  break_time_.assign(n_bonds_, -1.0f);
  flush();
}

void H5Output::append_curve(const std::vector<double>& row) {
  if (row.size() != ncol_) throw std::logic_error("curve row has the wrong number of columns");
  curve_buf_.insert(curve_buf_.end(), row.begin(), row.end());
  if (curve_buf_.size() >= 256 * ncol_) flush();
}

void H5Output::append_breaks(const std::vector<BondBreakEvent>& events) {
  if (events.empty()) return;
  std::vector<BreakRow> rows;
  for (const auto& e : events) {
    std::int8_t side = 0;
    if (has_plane_) {
      const double h = (e.midpoint - plane_point_).dot(plane_normal_);
      side = h > plane_half_ ? 1 : h < -plane_half_ ? -1 : 0;
    }
    rows.push_back({e.step, e.time, e.bond, e.id_i, e.id_j, e.midpoint.x(), e.midpoint.y(), e.midpoint.z(),
                    static_cast<std::uint8_t>(e.mode), e.sigma, e.tau, static_cast<std::uint8_t>(e.dominant),
                    e.tension_term, e.bending_term, e.shear_term, e.twist_term, side, e.grain_angle});
    if (e.bond >= 0 && e.bond < static_cast<int>(break_time_.size())) break_time_[e.bond] = static_cast<float>(e.time);
  }
  hsize_t n = break_rows_ + rows.size();
  check(H5Dset_extent(breaks_, &n), "extending bond_breaks");
  hid_t fs = H5Dget_space(breaks_);
  hsize_t start = break_rows_, count = rows.size();
  H5Sselect_hyperslab(fs, H5S_SELECT_SET, &start, nullptr, &count, nullptr);
  hid_t ms = H5Screate_simple(1, &count, nullptr);
  check(H5Dwrite(breaks_, break_type_, ms, fs, H5P_DEFAULT, rows.data()), "writing bond_breaks");
  H5Sclose(ms);
  H5Sclose(fs);
  break_rows_ = n;
}

void H5Output::flush() {
  if (!curve_buf_.empty()) {
    const hsize_t add = curve_buf_.size() / ncol_;
    hsize_t dims[2] = {curve_rows_ + add, ncol_};
    check(H5Dset_extent(curve_, dims), "extending curve");
    hid_t fs = H5Dget_space(curve_);
    hsize_t start[2] = {curve_rows_, 0}, count[2] = {add, ncol_};
    H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, nullptr, count, nullptr);
    hid_t ms = H5Screate_simple(2, count, nullptr);
    check(H5Dwrite(curve_, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, curve_buf_.data()), "writing curve");
    H5Sclose(ms);
    H5Sclose(fs);
    curve_rows_ += add;
    curve_buf_.clear();
  }
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
}

void H5Output::write_snapshot(const Simulation& s) {
  char name[32];
  std::snprintf(name, sizeof name, "snapshots/%06d", n_snap_);
  hid_t g = H5Gcreate2(file_, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  write_double_attr(g, "time", s.time);
  write_double_attr(g, "step", static_cast<double>(s.step_count));
  std::vector<double> x, v, w, f;
  for (int p = 0; p < s.model.size(); ++p) {
    x.insert(x.end(), {s.state.x[p].x(), s.state.x[p].y(), s.state.x[p].z()});
    v.insert(v.end(), {s.state.v[p].x(), s.state.v[p].y(), s.state.v[p].z()});
    w.insert(w.end(), {s.state.w[p].x(), s.state.w[p].y(), s.state.w[p].z()});
  }
  write_2d(g, "position", H5T_NATIVE_DOUBLE, x, 3, "m");
  write_2d(g, "velocity", H5T_NATIVE_DOUBLE, v, 3, "m/s");
  write_2d(g, "angular_velocity", H5T_NATIVE_DOUBLE, w, 3, "rad/s");
  std::vector<std::int32_t> bonds;
  std::vector<float> sigma;
  for (int k = 0; k < s.bond_model.size(); ++k)
    if (s.bonds.intact[k]) {
      bonds.insert(bonds.end(), {s.bond_model.i[k], s.bond_model.j[k]});
      sigma.push_back(static_cast<float>(bond_stress(s.bond_model, s.bonds, k).sigma));
    }
  write_2d(g, "intact_bonds", H5T_NATIVE_INT32, bonds, 2, nullptr);
  write_1d(g, "intact_bond_sigma", H5T_NATIVE_FLOAT, sigma, "Pa");
  // the cumulative state of every bond (for ParaView's colouring by state and by break time)
  std::vector<std::uint8_t> state(s.bond_model.size());
  for (int k = 0; k < s.bond_model.size(); ++k) state[k] = s.bonds.intact[k] ? 0 : 1;
  write_1d(g, "bond_broken", H5T_NATIVE_UINT8, state, nullptr);
  write_1d(g, "bond_break_time", H5T_NATIVE_FLOAT, break_time_, "s");
  if (!s.bonds.damage.empty()) {  // softening bonds (docs/physics.md, "Bond softening")
    std::vector<float> damage(s.bonds.damage.begin(), s.bonds.damage.end());
    for (int k = 0; k < s.bond_model.size(); ++k)
      if (!s.bonds.intact[k]) damage[k] = 1.0f;
    write_1d(g, "bond_damage", H5T_NATIVE_FLOAT, damage, nullptr);
    has_damage_ = true;
  }
  snap_wall_size_.push_back(write_walls(g, s));
  write_parts(g);
  H5Gclose(g);
  snap_time_.push_back(s.time);
  snap_bonds_.push_back(static_cast<int>(bonds.size() / 2));
  ++n_snap_;
  write_xdmf();
  flush();
}

void H5Output::write_group(const std::string& path, const std::vector<std::pair<std::string, double>>& attributes,
                           const std::vector<Column>& columns) {
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t g = H5Gcreate2(file_, path.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Pclose(lcpl);
  if (g < 0) throw UserError("HDF5 error while creating group " + path);
  for (const auto& [k, v] : attributes) write_double_attr(g, k, v);
  for (const auto& c : columns) write_1d(g, c.name.c_str(), H5T_NATIVE_DOUBLE, c.values, c.unit.empty() ? nullptr : c.unit.c_str());
  H5Gclose(g);
  flush();
}

void H5Output::add_part(const std::string& name, const TriangleMesh& mesh, bool moves) {
  if (H5Lexists(file_, "parts", H5P_DEFAULT) <= 0) H5Gclose(H5Gcreate2(file_, "parts", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  hid_t g = H5Gcreate2(file_, ("parts/" + name).c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  std::vector<float> xyz;
  for (const auto& p : mesh.vertices()) xyz.insert(xyz.end(), {float(p.x()), float(p.y()), float(p.z())});
  std::vector<std::int32_t> tri;
  for (const auto& t : mesh.triangles()) tri.insert(tri.end(), {t[0], t[1], t[2]});
  write_2d(g, "rest_vertices", H5T_NATIVE_FLOAT, xyz, 3, "m");
  write_2d(g, "triangles", H5T_NATIVE_INT32, tri, 3, nullptr);
  write_string_attr(g, "source", mesh.source());
  write_string_attr(g, "moves", moves ? "yes" : "no");
  H5Gclose(g);
  parts_.push_back({name, mesh.vertices(), static_cast<int>(mesh.triangles().size()), moves});
}

void H5Output::set_part_motion(int part, const Mat3& rotation, const Vec3& translation) {
  parts_.at(part).rot = rotation;
  parts_.at(part).trans = translation;
}

void H5Output::write_parts(long group) {
  if (parts_.empty()) return;
  hid_t pg = H5Gcreate2(group, "parts", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  for (const auto& p : parts_) {
    if (!p.moves) continue;
    hid_t g = H5Gcreate2(pg, p.name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    std::vector<float> xyz;
    for (const auto& v : p.rest) {
      const Vec3 w = p.rot * v + p.trans;
      xyz.insert(xyz.end(), {float(w.x()), float(w.y()), float(w.z())});
    }
    write_2d(g, "vertices", H5T_NATIVE_FLOAT, xyz, 3, "m");
    Eigen::Quaterniond q(p.rot);
    write_1d(g, "rotation_wxyz", H5T_NATIVE_DOUBLE, std::vector<double>{q.w(), q.x(), q.y(), q.z()}, nullptr);
    write_1d(g, "translation", H5T_NATIVE_DOUBLE, std::vector<double>{p.trans.x(), p.trans.y(), p.trans.z()}, "m");
    H5Gclose(g);
  }
  H5Gclose(pg);
}

std::vector<std::array<int, 2>> H5Output::write_walls(long group, const Simulation& s) {
  // the particles' bounding box, widened by the window
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& x : s.state.x) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  lo -= Vec3::Constant(wall_window);
  hi += Vec3::Constant(wall_window);
  std::vector<std::array<int, 2>> sizes;
  std::vector<std::string> names;
  hid_t walls = H5Gcreate2(group, "walls", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  for (const auto& w : s.walls) {
    if (w.kind != WallKind::mesh || !w.mesh) continue;
    names.push_back(w.name);
    hid_t g = H5Gcreate2(walls, w.name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    write_1d(g, "origin", H5T_NATIVE_DOUBLE, std::vector<double>{w.state.origin.x(), w.state.origin.y(), w.state.origin.z()}, "m");
    write_1d(g, "orientation_wxyz", H5T_NATIVE_DOUBLE,
             std::vector<double>{w.state.orientation.w(), w.state.orientation.x(), w.state.orientation.y(), w.state.orientation.z()}, nullptr);
    const Mat3 rot = w.state.orientation.toRotationMatrix();
    const auto& V = w.mesh->vertices();
    std::vector<Vec3> world(V.size());
    std::vector<int> keep(V.size(), -1);
    for (size_t k = 0; k < V.size(); ++k) world[k] = rot * V[k] + w.state.origin;
    auto inside = [&](const Vec3& p) { return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all(); };
    std::vector<float> xyz;
    std::vector<std::int32_t> tri;
    int nv = 0;
    for (const auto& t : w.mesh->triangles()) {
      if (!inside(world[t[0]]) && !inside(world[t[1]]) && !inside(world[t[2]])) continue;
      for (int v : t) {
        if (keep[v] < 0) {
          keep[v] = nv++;
          xyz.insert(xyz.end(), {float(world[v].x()), float(world[v].y()), float(world[v].z())});
        }
        tri.push_back(keep[v]);
      }
    }
    write_2d(g, "window_vertices", H5T_NATIVE_FLOAT, xyz, 3, "m");
    write_2d(g, "window_triangles", H5T_NATIVE_INT32, tri, 3, nullptr);
    H5Gclose(g);
    sizes.push_back({nv, static_cast<int>(tri.size() / 3)});
  }
  H5Gclose(walls);
  if (wall_names_.empty()) wall_names_ = names;
  return sizes;
}

void H5Output::write_xdmf() {
  // Two temporal collections (particles as points, intact bonds as lines) over the same
  // HDF5 datasets; ParaView's Xdmf3 reader opens both.
  const std::string h5 = base_name(path_);
  const int n = n_particles_;
  std::ofstream o(xdmf_path_ + ".tmp");
  o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n";
  for (int kind = 0; kind < 3; ++kind) {
    if (kind == 2 && n_bonds_ == 0) continue;
    o << "<Grid Name=\"" << (kind == 0 ? "particles" : kind == 1 ? "bonds" : "all_bonds")
      << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (int k = 0; k < n_snap_; ++k) {
      char g[32];
      std::snprintf(g, sizeof g, "/snapshots/%06d", k);
      o << " <Grid Name=\"t" << k << "\" GridType=\"Uniform\">\n  <Time Value=\"" << snap_time_[k] << "\"/>\n";
      if (kind == 0) {
        o << "  <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\">\n"
          << "   <DataItem Format=\"HDF\" NumberType=\"Int\" Precision=\"4\" Dimensions=\"" << n << " 1\">" << h5
          << ":/particles/index</DataItem>\n  </Topology>\n";
      } else if (kind == 2) {
        o << "  <Topology TopologyType=\"Polyline\" NodesPerElement=\"2\" NumberOfElements=\"" << n_bonds_ << "\">\n"
          << "   <DataItem Format=\"HDF\" NumberType=\"Int\" Precision=\"4\" Dimensions=\"" << n_bonds_ << " 2\">"
          << h5 << ":/bonds/particle_index</DataItem>\n  </Topology>\n";
      } else {
        o << "  <Topology TopologyType=\"Polyline\" NodesPerElement=\"2\" NumberOfElements=\"" << snap_bonds_[k] << "\">\n"
          << "   <DataItem Format=\"HDF\" NumberType=\"Int\" Precision=\"4\" Dimensions=\"" << snap_bonds_[k] << " 2\">"
          << h5 << ":" << g << "/intact_bonds</DataItem>\n  </Topology>\n";
      }
      o << "  <Geometry GeometryType=\"XYZ\">\n   <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" Dimensions=\""
        << n << " 3\">" << h5 << ":" << g << "/position</DataItem>\n  </Geometry>\n";
      if (kind == 0) {
        o << "  <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">\n   <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" Dimensions=\""
          << n << "\">" << h5 << ":/particles/radius</DataItem>\n  </Attribute>\n";
        o << "  <Attribute Name=\"tag\" AttributeType=\"Scalar\" Center=\"Node\">\n   <DataItem Format=\"HDF\" NumberType=\"Int\" Precision=\"4\" Dimensions=\""
          << n << "\">" << h5 << ":/particles/tag</DataItem>\n  </Attribute>\n";
        o << "  <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n   <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" Dimensions=\""
          << n << " 3\">" << h5 << ":" << g << "/velocity</DataItem>\n  </Attribute>\n";
      } else if (kind == 2) {
        o << "  <Attribute Name=\"broken\" AttributeType=\"Scalar\" Center=\"Cell\">\n   <DataItem Format=\"HDF\" NumberType=\"UInt\" Precision=\"1\" Dimensions=\""
          << n_bonds_ << "\">" << h5 << ":" << g << "/bond_broken</DataItem>\n  </Attribute>\n";
        o << "  <Attribute Name=\"break_time\" AttributeType=\"Scalar\" Center=\"Cell\">\n   <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"4\" Dimensions=\""
          << n_bonds_ << "\">" << h5 << ":" << g << "/bond_break_time</DataItem>\n  </Attribute>\n";
        if (has_damage_)
          o << "  <Attribute Name=\"damage\" AttributeType=\"Scalar\" Center=\"Cell\">\n   <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"4\" Dimensions=\""
            << n_bonds_ << "\">" << h5 << ":" << g << "/bond_damage</DataItem>\n  </Attribute>\n";
      } else {
        o << "  <Attribute Name=\"sigma\" AttributeType=\"Scalar\" Center=\"Cell\">\n   <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"4\" Dimensions=\""
          << snap_bonds_[k] << "\">" << h5 << ":" << g << "/intact_bond_sigma</DataItem>\n  </Attribute>\n";
      }
      o << " </Grid>\n";
    }
    o << "</Grid>\n";
  }
  // each mesh wall: the part of its surface near the particles, as it moves
  for (size_t wi = 0; wi < wall_names_.size(); ++wi) {
    o << "<Grid Name=\"" << wall_names_[wi] << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (int k = 0; k < n_snap_; ++k) {
      if (wi >= snap_wall_size_[k].size()) continue;
      const auto [nv, nt] = snap_wall_size_[k][wi];
      if (nt == 0) continue;  // nothing of it near the particles at that time
      char g[96];
      std::snprintf(g, sizeof g, "/snapshots/%06d/walls/%s", k, wall_names_[wi].c_str());
      o << " <Grid Name=\"t" << k << "\" GridType=\"Uniform\">\n  <Time Value=\"" << snap_time_[k] << "\"/>\n"
        << "  <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << nt << "\">\n"
        << "   <DataItem Format=\"HDF\" NumberType=\"Int\" Precision=\"4\" Dimensions=\"" << nt << " 3\">" << h5 << ":"
        << g << "/window_triangles</DataItem>\n  </Topology>\n"
        << "  <Geometry GeometryType=\"XYZ\">\n   <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"4\" Dimensions=\""
        << nv << " 3\">" << h5 << ":" << g << "/window_vertices</DataItem>\n  </Geometry>\n </Grid>\n";
    }
    o << "</Grid>\n";
  }
  // the machine's parts: the moving ones at each snapshot, the others where they stand
  for (const auto& p : parts_) {
    o << "<Grid Name=\"" << p.name << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (int k = 0; k < n_snap_; ++k) {
      char g[96];
      std::snprintf(g, sizeof g, "/snapshots/%06d/parts/%s/vertices", k, p.name.c_str());
      const std::string geom = p.moves ? std::string(g) : "/parts/" + p.name + "/rest_vertices";
      o << " <Grid Name=\"t" << k << "\" GridType=\"Uniform\">\n  <Time Value=\"" << snap_time_[k] << "\"/>\n"
        << "  <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << p.triangles << "\">\n"
        << "   <DataItem Format=\"HDF\" NumberType=\"Int\" Precision=\"4\" Dimensions=\"" << p.triangles << " 3\">" << h5
        << ":/parts/" << p.name << "/triangles</DataItem>\n  </Topology>\n"
        << "  <Geometry GeometryType=\"XYZ\">\n   <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"4\" Dimensions=\""
        << p.rest.size() << " 3\">" << h5 << ":" << geom << "</DataItem>\n  </Geometry>\n </Grid>\n";
    }
    o << "</Grid>\n";
  }
  o << "</Domain>\n</Xdmf>\n";
  o.close();
  std::rename((xdmf_path_ + ".tmp").c_str(), xdmf_path_.c_str());
}

void H5Output::finish(const std::string& status) {
  if (file_ < 0) return;
  flush();
  write_string_attr(file_, "status", status);
  H5Dclose(curve_);
  H5Dclose(breaks_);
  H5Tclose(break_type_);
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
  H5Fclose(file_);
  file_ = -1;
}

}  // namespace sim
