#pragma once
// A rigid triangle mesh in its local frame, with an FCL bounding-volume hierarchy for
// sphere queries. FCL only finds the candidate triangles; the contact itself (closest point,
// feature, normal) is computed exactly here, so that a face, an edge or a vertex shared by
// several triangles yields one contact (see docs/contact.md).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "sim/types.hpp"

namespace sim {

enum class Feature : std::uint8_t { face, edge, vertex };

struct TriangleHit {
  int triangle;
  Vec3 point;        // closest point on the triangle, world frame
  Vec3 normal;       // unit, from the point to the sphere centre
  double distance;   // from the point to the sphere centre, m; negative: the centre is inside a closed mesh
  Feature feature;
  int va, vb;        // vertex ids of the feature (edge: both; vertex: va; face: -1)
};

struct FclMeshData;  // hides FCL from every other translation unit

class TriangleMesh {
 public:
  TriangleMesh(std::vector<Vec3> vertices, std::vector<std::array<int, 3>> triangles,
               std::string source);
  ~TriangleMesh();
  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
  const std::string& source() const { return source_; }
  double bounding_radius() const { return bounding_radius_; }  // about the local origin, m
  // A closed, outward-wound surface (every edge joins two triangles in opposite directions,
  // positive volume): a solid, whose inside is known.
  bool closed_solid() const { return closed_; }
  // Is the point (mesh frame) inside the solid? Ray parity; brute force over the triangles,
  // for checks, not for the contact loop. False for a mesh that is not a closed solid.
  bool contains(const Vec3& local_point) const;

  // Contacts of a sphere (centre c, radius r, world frame) with the mesh at pose (R, t):
  // one per distinct touching feature, deepest first. For a closed solid whose surface the
  // centre has crossed (closer than r inside), one contact that pushes it back out through the
  // nearest surface, with a negative distance (overlap r + depth).
  void sphere_contacts(const Mat3& rot, const Vec3& trans, const Vec3& c, double r,
                       std::vector<TriangleHit>& out) const;
  // True if the sphere lies within `margin` of the mesh surface.
  bool near(const Mat3& rot, const Vec3& trans, const Vec3& c, double r, double margin) const;

 private:
  void candidates(const Mat3& rot, const Vec3& trans, const Vec3& c, double r,
                  std::vector<int>& tris) const;
  std::vector<Vec3> vertices_;
  std::vector<std::array<int, 3>> triangles_;
  std::string source_;
  double bounding_radius_ = 0;
  bool closed_ = false;
  // Angle-weighted pseudo-normals (Baerentzen & Aanaes 2005): the sign of (p - q) . n at the
  // closest point q tells inside from outside on a face, an edge or a vertex alike.
  std::vector<Vec3> face_normal_, vertex_normal_;
  std::vector<std::pair<std::uint64_t, Vec3>> edge_normal_;  // sorted by key (a < b: a * 2^32 + b)
  Vec3 pseudo_normal(const TriangleHit& h) const;
  std::unique_ptr<FclMeshData> fcl_;
};

// Closest point on triangle (a, b, c) to p, with the feature it lies on
// (Ericson, Real-Time Collision Detection, 5.1.5). Returns the feature; `q` gets the point,
// `e0`, `e1` the local corner indices (0..2) of that feature.
Feature closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                                  Vec3& q, int& e0, int& e1);

// Builders for tests and fixtures: a flat rectangle z = 0 split into 2 n m triangles.
std::shared_ptr<TriangleMesh> make_rectangle_mesh(double sx, double sy, int nx, int ny);

}  // namespace sim

namespace sim {
// A closed cylinder about the local y axis, centred at the origin: `segments` facets round,
// with flat end caps (a rod for fixtures, or a test body). Outward-facing triangles.
// A closed box centred at the origin with the given half extents (m), 12 triangles, outward winding.
std::shared_ptr<TriangleMesh> make_box_mesh(const Vec3& half_extents);

std::shared_ptr<TriangleMesh> make_cylinder_mesh(double radius, double length, int segments);
// Edges that do not join exactly two triangles running along them in opposite directions:
// 0 for a closed, consistently wound surface (a solid); open or non-manifold edges count.
int open_edge_count(const TriangleMesh& mesh);
// The volume enclosed (divergence theorem), m^3: positive for outward winding.
double enclosed_volume(const TriangleMesh& mesh);

// Writes the mesh as Wavefront OBJ, coordinates divided by `length_unit` (1e-3: millimetres).
void write_obj(const TriangleMesh& mesh, const std::string& path, double length_unit,
               const std::string& comment);
}  // namespace sim
