#include "machine/bench_parts.hpp"

#include <algorithm>
#include <cmath>

namespace machine {

const std::vector<std::pair<std::string, Rides>>& bench_part_roles() {
  static const std::vector<std::pair<std::string, Rides>> r = {
      {"frame", Rides::frame},         {"rail_left", Rides::frame},        {"rail_right", Rides::frame},
      {"carriage", Rides::carriage},   {"clamp", Rides::carriage},         {"driven_pulley", Rides::cutter},
      {"driver_pulley", Rides::motor}, {"belt", Rides::frame}};
  return r;
}

namespace {

using sim::Vec3;
using Tri = std::array<int, 3>;

// Accumulates closed solids into one mesh.
struct Builder {
  std::vector<Vec3> v;
  std::vector<Tri> t;
  void box(const Vec3& lo, const Vec3& hi) {
    const auto b = sim::make_box_mesh(0.5 * (hi - lo));
    add(*b, sim::Mat3::Identity(), 0.5 * (lo + hi));
  }
  // a cylinder about x from x0 to x1
  void rod_x(const Vec3& centre_at_x0, double x1, double radius, int segments = 64) {
    const double len = x1 - centre_at_x0.x();
    const auto c = sim::make_cylinder_mesh(radius, len, segments);
    sim::Mat3 r;  // local y -> x
    r << 0, 1, 0, -1, 0, 0, 0, 0, 1;
    add(*c, r, centre_at_x0 + Vec3(0.5 * len, 0, 0));
  }
  void add(const sim::TriangleMesh& m, const sim::Mat3& rot, const Vec3& at) {
    const int base = static_cast<int>(v.size());
    for (const auto& p : m.vertices()) v.push_back(rot * p + at);
    for (const auto& f : m.triangles()) t.push_back({f[0] + base, f[1] + base, f[2] + base});
  }
  std::shared_ptr<sim::TriangleMesh> make(const std::string& name) {
    return std::make_shared<sim::TriangleMesh>(std::move(v), std::move(t), name);
  }
};

// An open belt round two pulleys in the plane x = x_mid: the band between the convex hull of
// the two circles and the same hull grown by its thickness, `width` wide along x. Sampling the
// hull by its outward normal gives inner and outer contours point for point.
void belt(Builder& b, double x_mid, const Vec3& c1, double r1, const Vec3& c2, double r2, double thickness,
          double width, int n = 256) {
  auto support = [&](double th, double grow) {
    const Vec3 nrm(0, std::cos(th), std::sin(th));
    const Vec3 p1 = c1 + (r1 + grow) * nrm, p2 = c2 + (r2 + grow) * nrm;
    return p1.dot(nrm) >= p2.dot(nrm) ? p1 : p2;
  };
  const int base = static_cast<int>(b.v.size());
  for (int k = 0; k < n; ++k) {
    const double th = 2 * sim::kPi * k / n;
    for (double grow : {0.0, thickness})
      for (double dx : {-0.5 * width, 0.5 * width}) {
        Vec3 p = support(th, grow);
        p.x() = x_mid + dx;
        b.v.push_back(p);
      }
  }
  // vertex (k, o, s): o = 0 inner, 1 outer; s = 0 at -x, 1 at +x
  auto id = [&](int k, int o, int s) { return base + 4 * (k % n) + 2 * o + s; };
  for (int k = 0; k < n; ++k) {
    const int k1 = k + 1;
    auto quad = [&](int a, int bb, int c, int d) {
      b.t.push_back({a, bb, c});
      b.t.push_back({a, c, d});
    };
    quad(id(k, 1, 0), id(k1, 1, 0), id(k1, 1, 1), id(k, 1, 1));  // outer
    quad(id(k, 0, 0), id(k, 0, 1), id(k1, 0, 1), id(k1, 0, 0));  // inner
    quad(id(k, 0, 0), id(k1, 0, 0), id(k1, 1, 0), id(k, 1, 0));  // -x side
    quad(id(k, 0, 1), id(k, 1, 1), id(k1, 1, 1), id(k1, 0, 1));  // +x side
  }
}

// Flips every triangle of a mesh wound inside out (the builders above fix winding by volume).
std::shared_ptr<sim::TriangleMesh> outward(std::shared_ptr<sim::TriangleMesh> m) {
  if (sim::enclosed_volume(*m) > 0) return m;
  auto t = m->triangles();
  for (auto& f : t) std::swap(f[1], f[2]);
  return std::make_shared<sim::TriangleMesh>(m->vertices(), std::move(t), m->source());
}

}  // namespace

std::vector<BenchPart> make_bench_parts(const BenchLayout& L) {
  const Vec3 cc = L.cutter_centre;
  const double rs = 0.5 * L.stem_diameter;
  const double x_pulley = cc.x() + L.pulley_offset;
  const Vec3 motor_at = cc + Vec3(0, L.centre_distance, 0);
  const double x_car0 = -0.115, x_car1 = -0.025;  // wholly on the stubble side of the disc
  const double z_car_top = -0.035;
  std::vector<BenchPart> parts;
  auto add = [&](const std::string& name, Builder& b) {
    Rides r = Rides::frame;
    for (const auto& [n, rr] : bench_part_roles())
      if (n == name) r = rr;
    parts.push_back({name, r, outward(b.make(name))});
  };
  {  // frame: the base plate below the disc, the bearing posts of the cutter and the motor
    Builder b;
    b.box(Vec3(-0.25, -0.35, -0.27), Vec3(0.25, 0.75, -0.25));
    b.box(Vec3(x_pulley + 0.03, cc.y() - 0.03, -0.25), Vec3(x_pulley + 0.06, cc.y() + 0.03, cc.z() - 0.012));
    b.box(Vec3(x_pulley + 0.03, motor_at.y() - 0.06, -0.25), Vec3(x_pulley + 0.15, motor_at.y() + 0.06, motor_at.z() - 0.06));
    add("frame", b);
  }
  for (const auto& [name, x] : {std::pair<std::string, double>{"rail_left", x_car0 + 0.015}, {"rail_right", x_car1 - 0.015}}) {
    Builder b;  // a guide rail along the feed, on posts down to the base
    b.box(Vec3(x - 0.01, -0.3, z_car_top - 0.08), Vec3(x + 0.01, 0.25, z_car_top - 0.06));
    b.box(Vec3(x - 0.005, -0.3, -0.25), Vec3(x + 0.005, -0.28, z_car_top - 0.08));
    b.box(Vec3(x - 0.005, 0.23, -0.25), Vec3(x + 0.005, 0.25, z_car_top - 0.08));
    add(name, b);
  }
  {  // carriage: a steel block on the rails
    Builder b;
    b.box(Vec3(x_car0, -0.1, z_car_top - 0.06), Vec3(x_car1, 0.1, z_car_top));
    add("carriage", b);
  }
  {  // clamp: two jaws round the stubble end, the lower one on the carriage
    Builder b;
    const double x0 = L.stem_end, x1 = L.stem_end + L.clamp_length;
    b.box(Vec3(x0, -0.012, z_car_top), Vec3(x1, 0.012, -rs - 1e-4));
    b.box(Vec3(x0, -0.012, rs + 1e-4), Vec3(x1, 0.012, rs + 0.012));
    add("clamp", b);
  }
  {  // the cutter's shaft (through the disc's bore) with the driven pulley
    Builder b;
    b.rod_x(Vec3(cc.x() - 0.01, cc.y(), cc.z()), x_pulley - 0.012, 0.012);  // (pieces that touch, never overlap:
    b.rod_x(Vec3(x_pulley - 0.012, cc.y(), cc.z()), x_pulley + 0.012, 0.5 * L.driven_diameter, 128);  // the volume is their sum)
    b.rod_x(Vec3(x_pulley + 0.012, cc.y(), cc.z()), x_pulley + 0.06, 0.012);
    add("driven_pulley", b);
  }
  {  // the motor's shaft with the driver pulley
    Builder b;
    b.rod_x(Vec3(x_pulley + 0.012, motor_at.y(), motor_at.z()), x_pulley + 0.15, 0.012);
    b.rod_x(Vec3(x_pulley - 0.012, motor_at.y(), motor_at.z()), x_pulley + 0.012, 0.5 * L.driver_diameter, 96);
    add("driver_pulley", b);
  }
  {
    Builder b;
    belt(b, x_pulley, cc, 0.5 * L.driven_diameter, motor_at, 0.5 * L.driver_diameter, 0.005, 0.02);
    add("belt", b);
  }
  return parts;
}

}  // namespace machine
