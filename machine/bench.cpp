#include "machine/bench.hpp"

#include <btBulletDynamicsCommon.h>

#include <cmath>

namespace machine {

namespace {
btVector3 bt(const sim::Vec3& v) { return {v.x(), v.y(), v.z()}; }
sim::Vec3 ei(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion arc(const sim::Vec3& from, const sim::Vec3& to) {
  const sim::Quat q = sim::Quat::FromTwoVectors(from, to);
  return {q.x(), q.y(), q.z(), q.w()};
}
}  // namespace

struct Bench::World {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::unique_ptr<btCylinderShapeZ> cutter_shape;
  btCylinderShapeZ rotor_shape{btVector3(0.05, 0.05, 0.05)};
  btBoxShape carriage_shape{btVector3(0.1, 0.1, 0.05)};
  std::unique_ptr<btRigidBody> cutter, rotor, carriage;
  std::unique_ptr<btHingeConstraint> cutter_hinge, rotor_hinge;
  std::unique_ptr<btSliderConstraint> rails;
  btVector3 axis, feed;
  ~World() {
    world.removeConstraint(rails.get());
    world.removeConstraint(rotor_hinge.get());
    world.removeConstraint(cutter_hinge.get());
    world.removeRigidBody(carriage.get());
    world.removeRigidBody(rotor.get());
    world.removeRigidBody(cutter.get());
  }
};

namespace {
std::unique_ptr<btRigidBody> make_body(btCollisionShape* shape, double mass, const btVector3& inertia,
                                       const btTransform& pose) {
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, inertia);
  info.m_startWorldTransform = pose;
  info.m_linearDamping = 0;
  info.m_angularDamping = 0;
  auto b = std::make_unique<btRigidBody>(info);
  b->setActivationState(DISABLE_DEACTIVATION);  // a bench never sleeps
  return b;
}
}  // namespace

Bench::Bench(const BenchSpec& s) : spec_(s), motor_(s.motor), belt_(s.belt), w_(std::make_unique<World>()) {
  if (!(s.cutter_mass > 0) || !(s.cutter_inertia > 0)) throw sim::UserError("bench: cutter mass and inertia must be > 0");
  if (!(s.carriage_mass > 0)) throw sim::UserError("bench: carriage mass must be > 0");
  if (!(s.sensor_stiffness > 0) || !(s.sensor_damping >= 0))
    throw sim::UserError("bench: sensor stiffness must be > 0 and its damping >= 0");
  if (!(s.step > 0) || !(s.feed_ramp >= 0)) throw sim::UserError("bench: step must be > 0 and feed_ramp >= 0");
  if (!(s.cutter_axis.norm() > 0) || !(s.feed_direction.norm() > 0))
    throw sim::UserError("bench: cutter_axis and feed_direction must be non-zero");
  World& w = *w_;
  w.world.setGravity(btVector3(0, 0, 0));
  w.world.getSolverInfo().m_numIterations = 50;
  w.axis = bt(s.cutter_axis.normalized());
  w.feed = bt(s.feed_direction.normalized());
  w.cutter_shape = std::make_unique<btCylinderShapeZ>(btVector3(s.cutter_radius, s.cutter_radius, 0.0015));
  // the cutter: its local z is the spin axis; inertia about it as given, a thin disk's across
  const btQuaternion q_axis = arc(sim::Vec3::UnitZ(), s.cutter_axis.normalized());
  const double I = s.cutter_inertia;
  w.cutter = make_body(w.cutter_shape.get(), s.cutter_mass, btVector3(0.5 * I, 0.5 * I, I),
                       btTransform(q_axis, bt(s.cutter_centre)));
  // the motor's rotor, parallel to the cutter, 0.5 m away (where it sits does not matter: the
  // belt couples the two through their speeds)
  const double J = s.motor.rotor_inertia;
  const btVector3 rotor_at = bt(s.cutter_centre) + quatRotate(q_axis, btVector3(0.5, 0, 0));
  w.rotor = make_body(&w.rotor_shape, 5.0, btVector3(0.5 * J, 0.5 * J, J), btTransform(q_axis, rotor_at));
  // the carriage: its frame's x along the feed
  const btQuaternion q_feed = arc(sim::Vec3::UnitX(), s.feed_direction.normalized());
  w.carriage = make_body(&w.carriage_shape, s.carriage_mass, btVector3(1, 1, 1), btTransform(q_feed, bt(s.carriage_start)));
  // bodies touch nothing in Bullet (group 0, mask 0): the stem's contact is the DEM's
  w.world.addRigidBody(w.cutter.get(), 0, 0);
  w.world.addRigidBody(w.rotor.get(), 0, 0);
  w.world.addRigidBody(w.carriage.get(), 0, 0);
  w.cutter_hinge = std::make_unique<btHingeConstraint>(*w.cutter, btVector3(0, 0, 0), btVector3(0, 0, 1));
  w.rotor_hinge = std::make_unique<btHingeConstraint>(*w.rotor, btVector3(0, 0, 0), btVector3(0, 0, 1));
  w.rails = std::make_unique<btSliderConstraint>(*w.carriage, btTransform::getIdentity(), true);
  w.rails->setLowerLinLimit(1.0);  // lower > upper: free along the rails
  w.rails->setUpperLinLimit(0.0);
  w.rails->setLowerAngLimit(0.0);  // no turning about them
  w.rails->setUpperAngLimit(0.0);
  w.world.addConstraint(w.cutter_hinge.get(), true);
  w.world.addConstraint(w.rotor_hinge.get(), true);
  w.world.addConstraint(w.rails.get(), true);
}

Bench::~Bench() = default;

void Bench::set_cutter_speed(double omega) {
  w_->cutter->setAngularVelocity(w_->axis * omega);
  w_->rotor->setAngularVelocity(w_->axis * (omega * belt_.ratio()));
  sig_.cutter_omega = omega;
  sig_.motor_omega = omega * belt_.ratio();
}

void Bench::set_carriage_speed(double v) {
  w_->carriage->setLinearVelocity(w_->feed * v);
  sig_.carriage_speed = v;
}

void Bench::step(const BodyLoad& on_cutter, const BodyLoad& on_carriage) {
  World& w = *w_;
  const double dt = spec_.step;
  const double wc = w.cutter->getAngularVelocity().dot(w.axis), wm = w.rotor->getAngularVelocity().dot(w.axis);
  // the drive train: motor torque at the rotor's speed, the belt's span force on both pulleys
  const double Tm = motor_.torque(wm);
  const double F = belt_.update(wm, wc, dt);
  const double r1 = 0.5 * spec_.belt.driver_diameter, r2 = 0.5 * spec_.belt.driven_diameter;
  w.rotor->applyTorque(w.axis * (Tm - F * r1));
  w.cutter->applyTorque(w.axis * (F * r2 - spec_.bearing_damping * wc) + bt(on_cutter.torque));
  w.cutter->applyCentralForce(bt(on_cutter.force));  // carried by the bearing (the hinge)
  // the traction drive holds its speed (half-cosine ramp from rest); the sensor between it and
  // the carriage pulls the carriage along
  const double t_mid = sig_.time + 0.5 * dt;
  const double vd = spec_.feed_ramp > 0 && t_mid < spec_.feed_ramp
                        ? spec_.feed_speed * 0.5 * (1 - std::cos(sim::kPi * t_mid / spec_.feed_ramp))
                        : spec_.feed_speed;
  // the sensor's stretch at the start of the step (drive and carriage alike), then the drive moves on
  const double xc = (w.carriage->getCenterOfMassPosition() - bt(spec_.carriage_start)).dot(w.feed);
  const double vc = w.carriage->getLinearVelocity().dot(w.feed);
  const double Fs = spec_.sensor_stiffness * (drive_position_ - xc) + spec_.sensor_damping * (vd - vc);
  drive_position_ += vd * dt;
  w.carriage->applyCentralForce(w.feed * Fs + bt(on_carriage.force));
  w.carriage->applyTorque(bt(on_carriage.torque));  // carried by the rails
  w.world.stepSimulation(dt, 0);  // one step of exactly dt (no internal sub-stepping)
  sig_.time += dt;
  sig_.cutter_omega = w.cutter->getAngularVelocity().dot(w.axis);
  sig_.motor_omega = w.rotor->getAngularVelocity().dot(w.axis);
  sig_.motor_torque = Tm;
  sig_.belt_force = F;
  sig_.belt_slipping = belt_.slipping();
  sig_.carriage_position = (w.carriage->getCenterOfMassPosition() - bt(spec_.carriage_start)).dot(w.feed);
  sig_.carriage_speed = w.carriage->getLinearVelocity().dot(w.feed);
  sig_.drive_speed = vd;
  sig_.sensor_force = Fs;
}

namespace {
BodyState state_of(const btRigidBody& b) {
  BodyState s;
  const btTransform& t = b.getCenterOfMassTransform();
  s.origin = ei(t.getOrigin());
  const btQuaternion q = t.getRotation();
  s.orientation = sim::Quat(q.w(), q.x(), q.y(), q.z());
  s.velocity = ei(b.getLinearVelocity());
  s.angular_velocity = ei(b.getAngularVelocity());
  return s;
}
}  // namespace

BodyState Bench::cutter() const { return state_of(*w_->cutter); }
BodyState Bench::carriage() const { return state_of(*w_->carriage); }
BodyState Bench::rotor() const { return state_of(*w_->rotor); }

}  // namespace machine
