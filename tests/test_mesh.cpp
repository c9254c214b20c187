// Triangle-mesh contact through FCL: a flat mesh pushes like the analytic plane whatever its
// triangle count; a sphere at an edge or a vertex gets one contact with the right normal.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "helpers.hpp"
#include "sim/mesh_io.hpp"

namespace {
using sim::Vec3;

// Force of one wall on a sphere at x moving at v (first force evaluation, no history).
Vec3 wall_force(sim::Wall w, const Vec3& x, const Vec3& v) {
  sim::Simulation s;
  testing::two_materials(s, 0.5, 0.3, 0.0);
  testing::add_sphere(s, 0.5e-3, x);
  s.state.v[0] = v;
  s.settings.gravity.setZero();
  s.settings.dt = 1e-8;
  s.add_wall(std::move(w));
  s.prepare();
  return s.state.f[0];
}

sim::Wall mesh_wall(std::shared_ptr<sim::TriangleMesh> m) {
  sim::Wall w;
  w.kind = sim::WallKind::mesh;
  w.material = 1;
  w.mesh = std::move(m);
  return w;
}

// A closed box [-a, a]^3 of 12 triangles, outward winding.
std::shared_ptr<sim::TriangleMesh> box(double a) {
  std::vector<Vec3> v;
  for (int k = 0; k < 8; ++k) v.emplace_back(k & 1 ? a : -a, k & 2 ? a : -a, k & 4 ? a : -a);
  std::vector<std::array<int, 3>> t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                       {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return std::make_shared<sim::TriangleMesh>(v, t, "box");
}
}  // namespace

TEST_CASE("Mesh plane pushes like the analytic plane, 2 or 2,000 triangles (0.5 %)", "[mesh]") {
  const auto coarse = sim::make_rectangle_mesh(0.02, 0.02, 1, 1);      // 2 triangles
  const auto fine = sim::make_rectangle_mesh(0.02, 0.02, 40, 25);      // 2,000 triangles
  REQUIRE(coarse->triangles().size() == 2);
  REQUIRE(fine->triangles().size() == 2000);
  const double r = 0.5e-3, delta = 2e-6;
  const Vec3 v(0.01, -0.02, -0.05);
  // points in a face, on a shared edge, on a shared vertex of the fine mesh, and on the
  // diagonal of the coarse one
  const double hx = 0.02 / 40, hy = 0.02 / 25;
  for (const Vec3& p : {Vec3(0.1234e-3, 0.377e-3, 0), Vec3(3 * hx, 0.3e-3, 0), Vec3(-2 * hx, 4 * hy, 0), Vec3(1e-3, 1e-3, 0)}) {
    const Vec3 x = p + Vec3(0, 0, r - delta);
    const Vec3 f_plane = wall_force(testing::plane_wall({0, 0, 0}, {0, 0, 1}), x, v);
    const Vec3 f2 = wall_force(mesh_wall(coarse), x, v);
    const Vec3 f2000 = wall_force(mesh_wall(fine), x, v);
    INFO("at (" << p.x() << ", " << p.y() << "): plane " << f_plane.transpose() << ", 2 tri " << f2.transpose()
                << ", 2000 tri " << f2000.transpose());
    REQUIRE(f_plane.z() > 0);
    CHECK((f2 - f_plane).norm() < 0.005 * f_plane.norm());
    CHECK((f2000 - f_plane).norm() < 0.005 * f_plane.norm());
  }
}

TEST_CASE("Mesh edge and vertex contacts are counted once, with the right normal", "[mesh]") {
  const auto b = box(1e-3);
  const sim::Mat3 I = sim::Mat3::Identity();
  std::vector<sim::TriangleHit> hits;
  const double r = 0.5e-3, d = 0.45e-3;  // centre distance to the feature < r: overlap 0.05 mm
  // edge x = y = a (parallel to z), approached along the diagonal
  const Vec3 edge_n = Vec3(1, 1, 0).normalized();
  b->sphere_contacts(I, Vec3::Zero(), Vec3(1e-3, 1e-3, 0.2e-3) + d * edge_n, r, hits);
  REQUIRE(hits.size() == 1);
  CHECK(hits[0].feature == sim::Feature::edge);
  CHECK((hits[0].normal - edge_n).norm() < 1e-9);
  CHECK(r - hits[0].distance == Approx(0.05e-3));
  // vertex (a, a, a)
  const Vec3 vert_n = Vec3(1, 1, 1).normalized();
  b->sphere_contacts(I, Vec3::Zero(), Vec3(1e-3, 1e-3, 1e-3) + d * vert_n, r, hits);
  REQUIRE(hits.size() == 1);
  CHECK(hits[0].feature == sim::Feature::vertex);
  CHECK((hits[0].normal - vert_n).norm() < 1e-9);
  // a face point right on the diagonal shared by the two triangles of the top face
  b->sphere_contacts(I, Vec3::Zero(), Vec3(0.3e-3, 0.3e-3, 1e-3 + d), r, hits);
  REQUIRE(hits.size() == 1);
  CHECK((hits[0].normal - Vec3::UnitZ()).norm() < 1e-9);
  // the analytic force at an edge equals a plane's with that normal at that overlap
  const Vec3 x = Vec3(1e-3, 1e-3, 0.2e-3) + d * edge_n;
  const Vec3 f_edge = wall_force(mesh_wall(b), x, Vec3::Zero());
  const Vec3 f_plane = wall_force(testing::plane_wall(Vec3(1e-3, 1e-3, 0), edge_n), x, Vec3::Zero());
  CHECK((f_edge - f_plane).norm() < 1e-9 * f_plane.norm());
}

TEST_CASE("Mesh concave corner: two faces touched give two contacts", "[mesh]") {
  // floor z = 0 and wall x = 0 meeting at a right angle (an L of 4 triangles)
  std::vector<Vec3> v = {{0, -1e-2, 0}, {1e-2, -1e-2, 0}, {1e-2, 1e-2, 0}, {0, 1e-2, 0},
                         {0, -1e-2, 1e-2}, {0, 1e-2, 1e-2}};
  std::vector<std::array<int, 3>> t = {{0, 1, 2}, {0, 2, 3}, {0, 3, 5}, {0, 5, 4}};
  sim::TriangleMesh m(v, t, "corner");
  std::vector<sim::TriangleHit> hits;
  m.sphere_contacts(sim::Mat3::Identity(), Vec3::Zero(), Vec3(0.45e-3, 0, 0.48e-3), 0.5e-3, hits);
  REQUIRE(hits.size() == 2);
}

TEST_CASE("A sphere whose centre has crossed into a closed mesh is pushed back out, not drawn in", "[mesh]") {
  const auto b = box(1e-3);
  REQUIRE(b->closed_solid());
  const sim::Mat3 I = sim::Mat3::Identity();
  std::vector<sim::TriangleHit> hits;
  const double r = 0.5e-3;
  // centre 0.1 mm inside the top face (z = a): one contact, normal +z, overlap r + 0.1 mm
  b->sphere_contacts(I, Vec3::Zero(), Vec3(0.2e-3, -0.3e-3, 0.9e-3), r, hits);
  REQUIRE(hits.size() == 1);
  CHECK((hits[0].normal - Vec3::UnitZ()).norm() < 1e-12);
  CHECK(r - hits[0].distance == Approx(0.6e-3));
  // inside near an edge or a corner: pushed out through the nearest face
  b->sphere_contacts(I, Vec3::Zero(), Vec3(0.95e-3, 0.96e-3, 0), r, hits);
  REQUIRE(hits.size() == 1);
  CHECK((hits[0].normal - Vec3::UnitY()).norm() < 1e-12);
  CHECK(r - hits[0].distance == Approx(0.54e-3));
  b->sphere_contacts(I, Vec3::Zero(), Vec3(0.97e-3, 0.95e-3, 0.96e-3), r, hits);
  REQUIRE(hits.size() == 1);
  CHECK((hits[0].normal - Vec3::UnitX()).norm() < 1e-12);
  // outside the same edge: the edge's own contact, as before
  b->sphere_contacts(I, Vec3::Zero(), Vec3(1.2e-3, 1.2e-3, 0), r, hits);
  REQUIRE(hits.size() == 1);
  CHECK(hits[0].feature == sim::Feature::edge);
  // the force does push it out, and grows through the surface (no drop as the centre crosses)
  const Vec3 out_side = wall_force(mesh_wall(b), Vec3(0, 0, 1e-3 + 0.05e-3), Vec3::Zero());
  const Vec3 on_face = wall_force(mesh_wall(b), Vec3(0, 0, 1e-3 - 0.05e-3), Vec3::Zero());
  CHECK(out_side.z() > 0);
  CHECK(on_face.z() > out_side.z());
  // an open sheet has no inside: a sphere behind it is pushed to its back
  const auto sheet = sim::make_rectangle_mesh(0.02, 0.02, 2, 2);
  REQUIRE_FALSE(sheet->closed_solid());
  sheet->sphere_contacts(I, Vec3::Zero(), Vec3(0, 0, -0.1e-3), r, hits);
  REQUIRE(hits.size() == 1);
  CHECK((hits[0].normal + Vec3::UnitZ()).norm() < 1e-12);
}

TEST_CASE("Point in solid: ray parity on a closed mesh", "[mesh]") {
  const auto b = box(1e-3);
  CHECK(b->contains(Vec3(0, 0, 0)));
  CHECK(b->contains(Vec3(0.99e-3, -0.99e-3, 0.5e-3)));
  CHECK_FALSE(b->contains(Vec3(1.01e-3, 0, 0)));
  CHECK_FALSE(b->contains(Vec3(0, 0, -5e-3)));
  const auto c = sim::make_cylinder_mesh(2e-3, 4e-3, 48);  // about y
  CHECK(c->contains(Vec3(1.9e-3 * std::cos(0.3), 1.5e-3, 1.9e-3 * std::sin(0.3))));
  CHECK_FALSE(c->contains(Vec3(0, 2.1e-3, 0)));
}

TEST_CASE("Mesh files: missing, unreadable and empty files are clear errors naming the file", "[mesh][input]") {
  CHECK_THROWS_WITH(sim::load_mesh("no/such/file.stl", 1e-3), Catch::Contains("no/such/file.stl") && Catch::Contains("does not exist"));
  const std::string dir = std::filesystem::temp_directory_path().string();
  const std::string bad = dir + "/stemcut_mesh_garbage.stl";
  { std::ofstream(bad) << "this is not a mesh\n"; }
  CHECK_THROWS_WITH(sim::load_mesh(bad, 1e-3), Catch::Contains(bad));
  const std::string obj = dir + "/stemcut_mesh_square.obj";
  { std::ofstream(obj) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n"; }
  const auto m = sim::load_mesh(obj, 1e-3);
  CHECK(m->triangles().size() == 2);
  CHECK(m->vertices().size() == 4);
  CHECK(m->vertices()[2].x() == Approx(1e-3));
}

TEST_CASE("Mesh files that must be solids: open edges and inside-out winding are clear errors", "[mesh][input]") {
  const std::string dir = std::filesystem::temp_directory_path().string();
  const std::string open = dir + "/stemcut_mesh_open_square.obj";
  { std::ofstream(open) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n"; }
  CHECK_NOTHROW(sim::load_mesh(open, 1e-3));  // a surface is fine where a surface will do
  CHECK_THROWS_WITH(sim::load_mesh(open, 1e-3, true), Catch::Contains(open) && Catch::Contains("4 open"));
  // a tetrahedron, wound outward, then inside out
  const std::string tet = dir + "/stemcut_mesh_tet.obj", inv = dir + "/stemcut_mesh_tet_inverted.obj";
  { std::ofstream(tet) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n"; }
  { std::ofstream(inv) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 4 2\nf 2 4 3\nf 1 3 4\n"; }
  const auto m = sim::load_mesh(tet, 1.0, true);
  CHECK(sim::open_edge_count(*m) == 0);
  CHECK(sim::enclosed_volume(*m) == Approx(1.0 / 6.0));
  CHECK_THROWS_WITH(sim::load_mesh(inv, 1.0, true), Catch::Contains(inv) && Catch::Contains("inside out"));
}
