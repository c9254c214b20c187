#pragma once
// Walls: rigid boundaries a particle contacts through Hertz-Mindlin. Analytic planes and
// cylinders, and triangle meshes (FCL). A wall has a pose and a velocity (translation, and
// rotation about its origin) that are either prescribed (a fixture) or set from outside each
// step (a body of machine/, coupled through its mesh). Each wall sums the force and torque
// the particles exert on it: the virtual load cell.
#include <memory>
#include <string>
#include <vector>

#include "sim/triangle_mesh.hpp"
#include "sim/types.hpp"

namespace sim {

enum class WallKind : std::uint8_t { plane, cylinder, mesh };

// Prescribed motion: velocity ramps smoothly (half cosine) from 0 to `velocity` over
// `ramp_time`, then stays; it starts at `start_time`. A ramp avoids a shock at first touch.
struct PrescribedMotion {
  Vec3 velocity = Vec3::Zero();  // m/s
  Vec3 angular = Vec3::Zero();   // rad/s, about the wall origin
  double ramp_time = 0;          // s
  double start_time = 0;         // s
  double factor(double t) const;  // 0..1
};

struct WallContactSlot {
  int particle;
  int n_hist = 0;
  Vec3 normal[4];   // normals of the contacts last step, to carry tangential history over
  Vec3 hist[4];
  Vec3 roll[4];     // rolling spring torques on the particle, N m (sim/rolling_resistance.hpp)
};

// What a wall does while the run steps (the stages write it; a coupled body of machine/ sets
// its pose and velocity each step): apart from the wall's configuration, as a particle's
// ParticleState is apart from its ParticleModel (docs/engine.md, "Model and state").
struct WallState {
  // pose: origin and orientation; velocity: of the origin, and angular about it. A builder
  // sets the pose at the start.
  Vec3 origin = Vec3::Zero();
  Quat orientation = Quat::Identity();
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  // load cell: what the particles do to the wall in the last step (N, and N m about origin)
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();
  Vec3 displacement = Vec3::Zero();   // of the origin since the start, m
  // contact history and neighbour bookkeeping (rebuilt with the particle pair list)
  std::vector<WallContactSlot> slots;
  Vec3 origin_at_build = Vec3::Zero();
  Quat orientation_at_build = Quat::Identity();
};

struct Wall {
  // configuration: set by a builder, constant while stepping
  std::string name;
  WallKind kind = WallKind::plane;
  int material = 0;
  bool external_motion = false;  // pose and velocity set by a coupled body each step
  PrescribedMotion motion;
  // local geometry
  Vec3 normal_local = Vec3::UnitZ();  // plane: contact side
  Vec3 axis_local = Vec3::UnitY();    // cylinder: axis
  double radius = 0;                  // cylinder radius, m
  double half_length = 0;             // cylinder half length, m (contacts only within it)
  bool inside = false;                // cylinder: particles inside a tube rather than outside a rod
  // A body of revolution about spin_axis_local (through the origin; zero: none, or a cylinder's
  // own axis) whose surface a spin about that axis moves by at most spin_tolerance (m): such a
  // spin does not count towards the neighbour rebuild (sim/revolution.hpp finds both for a mesh).
  Vec3 spin_axis_local = Vec3::Zero();
  double spin_tolerance = 0;
  std::shared_ptr<TriangleMesh> mesh;

  WallState state;

  // The wall's travel since the last build, bounded from above (m).
  double moved_since_build() const;
  // How far its surface can move over the next `span` seconds, bounded from above (m): its
  // velocity now (or its prescribed one, if larger) and its rotation, a spin about its symmetry
  // axis counted at most spin_tolerance (as moved_since_build counts it).
  double travel_bound(double span) const;
  Vec3 point_velocity(const Vec3& p) const { return state.velocity + state.angular_velocity.cross(p - state.origin); }
};

// Geometric contacts of a sphere with a wall, up to 4 (analytic walls give at most 1).
struct WallHit {
  Vec3 point, normal;  // normal from the wall to the sphere centre
  double overlap;
};
int wall_hits(const Wall& w, const Vec3& c, double r, WallHit* out);
// True if the sphere surface is within `margin` of the wall (for candidate lists).
bool wall_near(const Wall& w, const Vec3& c, double r, double margin);

}  // namespace sim
