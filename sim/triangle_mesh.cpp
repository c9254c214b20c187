#include "sim/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <iomanip>
#include <fcl/narrowphase/collision.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/sphere.h>

namespace sim {

struct FclMeshData {
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh;
};

TriangleMesh::TriangleMesh(std::vector<Vec3> vertices, std::vector<std::array<int, 3>> triangles,
                           std::string source)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)), source_(std::move(source)) {
  if (vertices_.empty() || triangles_.empty())
    throw UserError("mesh '" + source_ + "' has no triangles");
  for (const auto& t : triangles_)
    for (int v : t)
      if (v < 0 || v >= static_cast<int>(vertices_.size()))
        throw UserError("mesh '" + source_ + "' has a triangle with a bad vertex index");
  for (const auto& v : vertices_) bounding_radius_ = std::max(bounding_radius_, v.norm());
  closed_ = open_edge_count(*this) == 0 && enclosed_volume(*this) > 0;
  if (closed_) {
    face_normal_.resize(triangles_.size());
    vertex_normal_.assign(vertices_.size(), Vec3::Zero());
    std::map<std::uint64_t, Vec3> edges;
    for (size_t t = 0; t < triangles_.size(); ++t) {
      const auto& f = triangles_[t];
      const Vec3 n = (vertices_[f[1]] - vertices_[f[0]]).cross(vertices_[f[2]] - vertices_[f[0]]).normalized();
      face_normal_[t] = n;
      for (int e = 0; e < 3; ++e) {
        const int a = f[e], b = f[(e + 1) % 3], c = f[(e + 2) % 3];
        const Vec3 u = (vertices_[b] - vertices_[a]).normalized(), w = (vertices_[c] - vertices_[a]).normalized();
        vertex_normal_[a] += std::acos(std::clamp(u.dot(w), -1.0, 1.0)) * n;
        const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
        auto it = edges.try_emplace(key, Vec3::Zero()).first;
        it->second += n;
      }
    }
    edge_normal_.assign(edges.begin(), edges.end());
  }
  fcl_ = std::make_unique<FclMeshData>();
  fcl_->bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> pts(vertices_.begin(), vertices_.end());
  std::vector<fcl::Triangle> tris;
  tris.reserve(triangles_.size());
  for (const auto& t : triangles_) tris.emplace_back(t[0], t[1], t[2]);
  fcl_->bvh->beginModel();
  fcl_->bvh->addSubModel(pts, tris);
  fcl_->bvh->endModel();
}

TriangleMesh::~TriangleMesh() = default;

void TriangleMesh::candidates(const Mat3& rot, const Vec3& trans, const Vec3& c, double r,
                              std::vector<int>& tris) const {
  fcl::Transform3d tm = fcl::Transform3d::Identity();
  tm.linear() = rot;
  tm.translation() = trans;
  fcl::Transform3d ts = fcl::Transform3d::Identity();
  ts.translation() = c;
  fcl::Sphered sphere(r);
  // Boolean triangle tests only (enable_contact = false); each hit carries the triangle id.
  fcl::CollisionRequestd req(4096, false);
  fcl::CollisionResultd res;
  fcl::collide(fcl_->bvh.get(), tm, &sphere, ts, req, res);
  tris.clear();
  for (size_t k = 0; k < res.numContacts(); ++k) tris.push_back(static_cast<int>(res.getContact(k).b1));
  std::sort(tris.begin(), tris.end());
  tris.erase(std::unique(tris.begin(), tris.end()), tris.end());
}

Vec3 TriangleMesh::pseudo_normal(const TriangleHit& h) const {
  switch (h.feature) {
    case Feature::face: return face_normal_[h.triangle];
    case Feature::vertex: return vertex_normal_[h.va];
    case Feature::edge: {
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(h.va, h.vb)) << 32) |
                                static_cast<std::uint32_t>(std::max(h.va, h.vb));
      const auto it = std::lower_bound(edge_normal_.begin(), edge_normal_.end(), key,
                                       [](const auto& e, std::uint64_t k) { return e.first < k; });
      return it != edge_normal_.end() && it->first == key ? it->second : face_normal_[h.triangle];
    }
  }
  return face_normal_[h.triangle];
}

bool TriangleMesh::contains(const Vec3& p) const {
  if (!closed_ || p.norm() > bounding_radius_) return false;
  // a ray in a direction unlikely to graze an edge of a generated mesh
  const Vec3 d = Vec3(0.5773, 0.5774, 0.5775).normalized();
  int crossings = 0;
  for (const auto& f : triangles_) {
    // Moeller-Trumbore
    const Vec3 e1 = vertices_[f[1]] - vertices_[f[0]], e2 = vertices_[f[2]] - vertices_[f[0]];
    const Vec3 pv = d.cross(e2);
    const double det = e1.dot(pv);
    if (std::abs(det) < 1e-30) continue;
    const Vec3 tv = p - vertices_[f[0]];
    const double u = tv.dot(pv) / det;
    if (u < 0 || u > 1) continue;
    const Vec3 qv = tv.cross(e1);
    const double v = d.dot(qv) / det;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(qv) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

bool TriangleMesh::near(const Mat3& rot, const Vec3& trans, const Vec3& c, double r,
                        double margin) const {
  if ((c - trans).norm() > bounding_radius_ + r + margin) return false;
  std::vector<int> t;
  candidates(rot, trans, c, r + margin, t);
  return !t.empty();
}

Feature closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                                  Vec3& q, int& e0, int& e1) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) { q = a; e0 = e1 = 0; return Feature::vertex; }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) { q = b; e0 = e1 = 1; return Feature::vertex; }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    q = a + d1 / (d1 - d3) * ab; e0 = 0; e1 = 1; return Feature::edge;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) { q = c; e0 = e1 = 2; return Feature::vertex; }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    q = a + d2 / (d2 - d6) * ac; e0 = 0; e1 = 2; return Feature::edge;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    q = b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b); e0 = 1; e1 = 2; return Feature::edge;
  }
  const double den = 1.0 / (va + vb + vc);
  q = a + ab * (vb * den) + ac * (vc * den);
  e0 = e1 = -1;
  return Feature::face;
}

void TriangleMesh::sphere_contacts(const Mat3& rot, const Vec3& trans, const Vec3& c, double r,
                                   std::vector<TriangleHit>& out) const {
  out.clear();
  if ((c - trans).norm() > bounding_radius_ + r) return;
  thread_local std::vector<int> tris;
  // A slightly larger query sphere so that FCL's tolerance never drops a grazing triangle.
  candidates(rot, trans, c, r * (1 + 1e-6), tris);
  if (tris.empty()) return;
  const Vec3 cl = rot.transpose() * (c - trans);  // the sphere centre in the mesh frame
  thread_local std::vector<TriangleHit> hits;
  hits.clear();
  for (int t : tris) {
    const auto& tri = triangles_[t];
    Vec3 q;
    int e0, e1;
    const Feature f = closest_point_on_triangle(cl, vertices_[tri[0]], vertices_[tri[1]],
                                                vertices_[tri[2]], q, e0, e1);
    const double dist = (cl - q).norm();
    if (dist >= r || dist == 0.0) continue;  // (a centre exactly on the surface has no normal)
    TriangleHit h;
    h.triangle = t;
    h.point = rot * q + trans;
    h.normal = rot * ((cl - q) / dist);
    h.distance = dist;
    h.feature = f;
    h.va = f == Feature::face ? -1 : tri[e0];
    h.vb = f == Feature::face ? -1 : tri[e1];
    hits.push_back(h);
  }
  std::sort(hits.begin(), hits.end(), [](const TriangleHit& a, const TriangleHit& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.triangle < b.triangle;
  });
  // Inside a solid: the nearest point's pseudo-normal faces away from the centre. Without this
  // the contact normal, from the surface to the centre, would pull the sphere further in, and
  // a sphere deeper than r would pass through the solid with no force at all.
  if (hits.empty()) return;
  if (closed_) {
    const TriangleHit& h0 = hits.front();
    const Vec3 n_local = pseudo_normal(h0);
    if ((rot.transpose() * h0.normal).dot(n_local) < 0) {
      TriangleHit in = h0;
      in.normal = -h0.normal;
      in.distance = -h0.distance;
      out.push_back(in);
      return;
    }
  }
  // One contact per touching feature. A candidate is dropped when an accepted contact already
  // accounts for it: (1) its edge or vertex belongs to the accepted contact's triangle; (2) its
  // point does not rise above the accepted contact's tangent plane (flat or convex mesh: the
  // same surface seen from a neighbour triangle); (3) its normal is within ~11 degrees of the
  // accepted one (a finely meshed concave surface). A real concave corner (two faces at an
  // angle, both touched) passes all three and gives two contacts.
  const double tol = 1e-9 * r;
  for (const auto& h : hits) {
    bool keep = true;
    for (const auto& a : out) {
      const auto& at = triangles_[a.triangle];
      auto in_tri = [&](int v) { return v == at[0] || v == at[1] || v == at[2]; };
      if (h.feature != Feature::face && in_tri(h.va) && in_tri(h.vb)) { keep = false; break; }
      if ((h.point - a.point).dot(a.normal) <= tol) { keep = false; break; }
      if (h.normal.dot(a.normal) > 0.98) { keep = false; break; }
    }
    if (keep) out.push_back(h);
  }
}

std::shared_ptr<TriangleMesh> make_rectangle_mesh(double sx, double sy, int nx, int ny) {
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> t;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) v.emplace_back(-sx / 2 + sx * i / nx, -sy / 2 + sy * j / ny, 0);
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      t.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return std::make_shared<TriangleMesh>(std::move(v), std::move(t), "rectangle");
}

std::shared_ptr<TriangleMesh> make_box_mesh(const Vec3& h) {
  if (!(h.minCoeff() > 0)) throw UserError("box mesh needs positive half extents");
  std::vector<Vec3> v;
  for (int k = 0; k < 8; ++k) v.emplace_back(k & 1 ? h.x() : -h.x(), k & 2 ? h.y() : -h.y(), k & 4 ? h.z() : -h.z());
  std::vector<std::array<int, 3>> t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                       {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return std::make_shared<TriangleMesh>(std::move(v), std::move(t), "box");
}

}  // namespace sim

namespace sim {

std::shared_ptr<TriangleMesh> make_cylinder_mesh(double radius, double length, int segments) {
  if (!(radius > 0) || !(length > 0) || segments < 3)
    throw UserError("cylinder mesh needs radius > 0, length > 0 and at least 3 segments");
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> t;
  const double h = 0.5 * length;
  for (int k = 0; k < segments; ++k) {
    const double a = 2 * kPi * k / segments;
    v.emplace_back(radius * std::cos(a), -h, radius * std::sin(a));
    v.emplace_back(radius * std::cos(a), h, radius * std::sin(a));
  }
  const int c0 = static_cast<int>(v.size());
  v.emplace_back(0, -h, 0);
  v.emplace_back(0, h, 0);
  for (int k = 0; k < segments; ++k) {
    const int a0 = 2 * k, a1 = 2 * k + 1, b0 = 2 * ((k + 1) % segments), b1 = b0 + 1;
    t.push_back({a0, b1, b0});  // side, outward normal
    t.push_back({a0, a1, b1});
    t.push_back({c0, a0, b0});  // cap at -h (normal -y)
    t.push_back({c0 + 1, b1, a1});  // cap at +h (normal +y)
  }
  return std::make_shared<TriangleMesh>(std::move(v), std::move(t), "cylinder");
}

int open_edge_count(const TriangleMesh& mesh) {
  // directed edge (a, b) -> how often; a closed, consistently wound surface has each once,
  // and its reverse once
  std::map<std::pair<int, int>, int> directed;
  for (const auto& f : mesh.triangles())
    for (int e = 0; e < 3; ++e) ++directed[{f[e], f[(e + 1) % 3]}];
  int open = 0;
  for (const auto& [ab, n] : directed) {
    const auto rev = directed.find({ab.second, ab.first});
    if (n != 1 || rev == directed.end() || rev->second != 1) ++open;
  }
  return open;
}

double enclosed_volume(const TriangleMesh& mesh) {
  double v = 0;
  const auto& p = mesh.vertices();
  for (const auto& f : mesh.triangles()) v += p[f[0]].dot(p[f[1]].cross(p[f[2]]));
  return v / 6.0;
}

void write_obj(const TriangleMesh& mesh, const std::string& path, double length_unit,
               const std::string& comment) {
  std::ofstream o(path);
  if (!o) throw UserError("cannot write mesh file '" + path + "'");
  o << "# " << comment << "\n" << std::setprecision(12);
  for (const auto& p : mesh.vertices()) o << "v " << p.x() / length_unit << " " << p.y() / length_unit << " " << p.z() / length_unit << "\n";
  for (const auto& f : mesh.triangles()) o << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
  if (!o) throw UserError("cannot write mesh file '" + path + "'");
}

}  // namespace sim
