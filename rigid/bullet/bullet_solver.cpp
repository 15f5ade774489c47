#include "rigid/bullet/bullet_solver.hpp"

#include <BulletCollision/CollisionShapes/btEmptyShape.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#ifndef BT_USE_DOUBLE_PRECISION
#error "grit links the double-precision Bullet (pkg-config bullet-float64): float loses digits at 1e-9 s steps"
#endif

namespace grit::rigid {

namespace {

btVector3 to_bullet(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d from_bullet(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

// The constraint solver with collisions on: Bullet hands it the contact manifolds in the order of
// its pair cache, which depends on the history of the broadphase (pairs are appended as boxes
// meet and swapped out as they part), and sequential impulses depend on that order. So each call
// sorts them by the pair's body serials first: the order, and every bit of the result, is then a
// function of the poses alone, which save/restore needs. It also sets each point's restitution and
// friction to the solver's (Bullet would combine per-body values as a product: e = e1 e2).
class CanonicalContactSolver final : public btSequentialImpulseConstraintSolver {
 public:
  btScalar restitution = 0.0, friction = 0.0;
  std::size_t contacts = 0;  // points given to the solver since the last reset

  btScalar solveGroup(btCollisionObject** bodies, int body_count, btPersistentManifold** manifolds, int manifold_count,
                      btTypedConstraint** constraints, int constraint_count, const btContactSolverInfo& info,
                      btIDebugDraw* draw, btDispatcher* dispatcher) override {
    auto pair_key = [](const btPersistentManifold* m) {
      const int a = m->getBody0()->getUserIndex(), b = m->getBody1()->getUserIndex();
      return std::pair(std::min(a, b), std::max(a, b));
    };
    std::sort(manifolds, manifolds + manifold_count,
              [&](const btPersistentManifold* x, const btPersistentManifold* y) { return pair_key(x) < pair_key(y); });
    for (int i = 0; i < manifold_count; ++i) {
      btPersistentManifold& m = *manifolds[i];
      for (int j = 0; j < m.getNumContacts(); ++j) {
        btManifoldPoint& p = m.getContactPoint(j);
        p.m_combinedRestitution = restitution;
        p.m_combinedFriction = friction;
        if (p.getDistance() <= m.getContactProcessingThreshold()) ++contacts;
      }
    }
    return btSequentialImpulseConstraintSolver::solveGroup(bodies, body_count, manifolds, manifold_count, constraints,
                                                           constraint_count, info, draw, dispatcher);
  }
};

// Settings (docs/rigid.md): no damping, never deactivated, gravity only if
// asked, implicit gyroscopic term (Bullet's default), planar motion by linear
// factor (1,1,0) and angular factor (0,0,1). With collisions off the bodies
// carry no collision geometry and collide with nothing: contact is the
// coupling layer's job. With collisions on, see configure_contacts.
// Each step is one stepSimulation(dt, 0): a single internal step of exactly dt
// (semi-implicit Euler: v += a dt, then x += v dt and an exponential-map turn),
// after which Bullet clears its forces. The pose is read from the
// centre-of-mass transform, never from an interpolated motion state.
//
// Inertia is handed over scaled (see inertia_scale): Bullet's implicit
// gyroscopic step solves with btMatrix3x3::solve33, which treats |det| <= 2.2e-16
// as singular and then returns ~0, silently dropping the gyroscopic term for a
// mm grain in SI units (I ~ 1e-11 kg m^2, det ~ 1e-33).
// With collisions on the contact solver sees inertia too, so the mass (and the
// force) get the same scale, and every body the same one: exact powers of two
// again leave every acceleration, and every contact's velocity change (impulses
// scale with the masses), the same to the last bit, and mass ratios stay true.
// The shared scale is the smallest body's, raised as bodies are added (a body
// larger than the first only makes det(s I) larger, which solve33 accepts).
class BulletSolver final : public Solver {
 public:
  explicit BulletSolver(const SolverOptions& options) : Solver("bullet", options) {
    world_.setGravity(to_bullet(options.gravity));  // before bodies: addRigidBody copies it
    if (options.collisions.enabled) configure_contacts(options.collisions);
  }

  ~BulletSolver() override {
    for (auto& body : bodies_) world_.removeRigidBody(body.get());
    for (auto& wall : walls_) world_.removeRigidBody(wall.get());
  }

 private:
  static constexpr std::size_t kWordsPerBody = 18;
  static constexpr double kMarginRatio = 0.01;  // collision margin / the solid's radius

  // A power of two s with det(s I) ~ 1. Inertia and torque both scaled by an
  // exact power of two leave every angular acceleration (and the gyroscopic
  // Newton step, homogeneous in I) the same to the last bit.
  static double inertia_scale(const Eigen::Vector3d& moments) {
    const double log2_mean = std::log2(moments.prod()) / 3.0;
    return std::ldexp(1.0, -static_cast<int>(std::lround(log2_mean)));
  }

  // Collisions on (docs/rigid.md section 11), for clean contacts at steps of 1e-9..1e-7 s and a
  // state that is just the bodies:
  // - contact processing threshold 0 (per body): only touching points (distance <= 0) reach the
  //   solver. Bullet's default (1e18) also solves speculative points at a positive distance d with
  //   "close at most d this step", and restitution then bounces a body d/dt early and too slowly;
  // - no position correction: erp = erp2 = 0 and no split impulse. The default Baumgarte term adds
  //   erp depth/dt of velocity, and at the first contact depth ~ u dt, so it would add 0.2 u (split
  //   impulse is used only deeper than 4 cm). A collision starts within one step of approach
  //   (depth <= u dt, 1e-7 m at 100 m/s and 1e-9 s) and ends when the bodies part;
  // - no warm starting (it carries last step's impulses), and every manifold emptied before each
  //   step: all points are found afresh from the poses (polyhedral clipping finds a whole face
  //   contact in one call), so nothing about contacts outlives a step;
  // - the separating axis by SAT over the hulls' face normals and edge pairs (m_enableSatConvex),
  //   exact to rounding, instead of EPA on the margin-grown solids: EPA stops at 1e-12 m of depth,
  //   and its normal then tilted by up to 3e-8 rad on a face contact, which spins squares that
  //   meet face to face (measured: 3.5e-4 rad/s after a head-on hit at 20 m/s);
  // - restitution at every speed (threshold 0: Bullet's 0.2 m/s switches it off below), 2 friction
  //   directions (Coulomb pyramid in 3D), 50 iterations (Gauss-Seidel on a face contact of two
  //   squares contracts by (1/5)^2 per sweep).
  void configure_contacts(const CollisionOptions& c) {
    btContactSolverInfo& info = world_.getSolverInfo();
    info.m_solverMode = SOLVER_USE_2_FRICTION_DIRECTIONS;
    info.m_splitImpulse = 0;
    info.m_erp = 0.0;
    info.m_erp2 = 0.0;
    info.m_linearSlop = 0.0;
    info.m_restitutionVelocityThreshold = 0.0;
    info.m_numIterations = 50;
    world_.getDispatchInfo().m_enableSatConvex = true;
    constraint_solver_.restitution = c.restitution;
    constraint_solver_.friction = c.friction;
  }

  // The collision margin: Bullet's convex shapes are their hull grown by it, and its default,
  // 0.04 m, is ten grain sizes. Here it shapes no contact: with both solids polyhedral and SAT on,
  // the separating axis and the clipped points come from the hulls' own faces and vertices. It
  // only pads the bounding boxes of the broadphase, so 1% of the solid's radius keeps them tight
  // (a test checks that a gap of 1e-4 of the size stays open and a head-on contact starts in the
  // step where the hulls meet).
  btConvexHullShape* make_hull(const ConvexPolyhedron& solid) {
    auto shape = std::make_unique<btConvexHullShape>();
    for (const auto& v : solid.vertices) shape->addPoint(to_bullet(v), false);
    shape->setMargin(kMarginRatio * solid.radius());
    shape->recalcLocalAabb();
    shape->initializePolyhedralFeatures();
    shapes_.push_back(std::move(shape));
    return shapes_.back().get();
  }

  void create_wall(const ConvexPolyhedron& solid, const Eigen::Vector3d& position, const Eigen::Quaterniond& q) override {
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, make_hull(solid));
    auto wall = std::make_unique<btRigidBody>(info);
    wall->setCenterOfMassTransform(btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), to_bullet(position)));
    wall->setContactProcessingThreshold(0.0);
    wall->setUserIndex(serial_++);
    world_.addRigidBody(wall.get(), btBroadphaseProxy::StaticFilter,
                        btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    walls_.push_back(std::move(wall));
  }

  std::size_t last_step_contacts() const override { return constraint_solver_.contacts; }

  void create_body(double mass, const Eigen::Vector3d& principal_moments, const ConvexPolyhedron* solid) override {
    double scale = inertia_scale(principal_moments);
    if (collisions().enabled) {
      if (scale > shared_scale_) {
        shared_scale_ = scale;
        for (std::size_t i = 0; i < bodies_.size(); ++i) {
          bodies_[i]->setMassProps(scale * mass_[i], to_bullet(scale * moments_[i]));
          bodies_[i]->updateInertiaTensor();
          torque_scale_[i] = force_scale_[i] = scale;
        }
      }
      scale = shared_scale_;
    }
    const double mass_scale = collisions().enabled ? scale : 1.0;
    torque_scale_.push_back(scale);
    force_scale_.push_back(mass_scale);
    mass_.push_back(mass);
    moments_.push_back(principal_moments);
    btCollisionShape* shape = solid ? static_cast<btCollisionShape*>(make_hull(*solid)) : &no_geometry_;
    btRigidBody::btRigidBodyConstructionInfo info(mass_scale * mass, nullptr, shape, to_bullet(scale * principal_moments));
    info.m_linearDamping = 0.0;
    info.m_angularDamping = 0.0;
    info.m_additionalDamping = false;
    info.m_linearSleepingThreshold = 0.0;
    info.m_angularSleepingThreshold = 0.0;
    auto body = std::make_unique<btRigidBody>(info);
    body->setActivationState(DISABLE_DEACTIVATION);
    body->setFlags(BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
    if (motion() == Motion::planar) {
      body->setLinearFactor(btVector3(1.0, 1.0, 0.0));
      body->setAngularFactor(btVector3(0.0, 0.0, 1.0));
    }
    body->setUserIndex(serial_++);
    if (solid) {
      body->setContactProcessingThreshold(0.0);
      world_.addRigidBody(body.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    } else {
      body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_NO_CONTACT_RESPONSE);
      world_.addRigidBody(body.get(), btBroadphaseProxy::DefaultFilter, 0);  // mask 0: no pairs
    }
    bodies_.push_back(std::move(body));
  }

  BodyMotion read_motion(BodyId id) const override {
    const btRigidBody& body = *bodies_[id];
    const btTransform& t = body.getCenterOfMassTransform();
    const btQuaternion q = t.getRotation();
    return BodyMotion{from_bullet(t.getOrigin()), Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()),
                      from_bullet(body.getLinearVelocity()), from_bullet(body.getAngularVelocity())};
  }

  void write_pose(BodyId id, const Eigen::Vector3d& position, const Eigen::Quaterniond& q) override {
    bodies_[id]->setCenterOfMassTransform(btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), to_bullet(position)));
  }

  void write_linear_velocity(BodyId id, const Eigen::Vector3d& v) override { bodies_[id]->setLinearVelocity(to_bullet(v)); }

  void write_angular_velocity(BodyId id, const Eigen::Vector3d& w) override {
    bodies_[id]->setAngularVelocity(to_bullet(w));
  }

  void advance(double dt, std::span<const Eigen::Vector3d> force, std::span<const Eigen::Vector3d> torque) override {
    if (!(dt > SIMD_EPSILON)) {
      // stepSimulation treats |dt| < SIMD_EPSILON as zero and would silently not step.
      throw std::invalid_argument("bullet solver: dt must exceed 2.2e-16 s");
    }
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      btRigidBody& body = *bodies_[i];
      body.clearForces();
      body.applyCentralForce(to_bullet(force_scale_[i] * force[i]));
      body.applyTorque(to_bullet(torque_scale_[i] * torque[i]));
    }
    constraint_solver_.contacts = 0;
    for (int i = 0; i < dispatcher_.getNumManifolds(); ++i) dispatcher_.getManifoldByIndexInternal(i)->clearManifold();
    world_.stepSimulation(dt, 0);
  }

  // The centre-of-mass transform (basis and origin) and the velocities are the
  // whole dynamic state here; setCenterOfMassTransform recomputes the world
  // inverse inertia from the basis exactly as the step does. With collisions
  // on, contacts add none: manifolds are emptied before each step, nothing is
  // warm-started, and the solver's order depends on the poses alone.
  void save_words(std::vector<double>& words) const override {
    words.clear();
    words.reserve(kWordsPerBody * bodies_.size());
    for (const auto& body : bodies_) {
      const btTransform& t = body->getCenterOfMassTransform();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) words.push_back(t.getBasis()[r][c]);
      for (int k = 0; k < 3; ++k) words.push_back(t.getOrigin()[k]);
      for (int k = 0; k < 3; ++k) words.push_back(body->getLinearVelocity()[k]);
      for (int k = 0; k < 3; ++k) words.push_back(body->getAngularVelocity()[k]);
    }
  }

  void restore_words(std::span<const double> words) override {
    if (words.size() != kWordsPerBody * bodies_.size()) throw std::invalid_argument("bullet solver: state has the wrong size");
    const double* w = words.data();
    for (auto& body : bodies_) {
      const btMatrix3x3 basis(w[0], w[1], w[2], w[3], w[4], w[5], w[6], w[7], w[8]);
      body->setCenterOfMassTransform(btTransform(basis, btVector3(w[9], w[10], w[11])));
      body->setLinearVelocity(btVector3(w[12], w[13], w[14]));
      body->setAngularVelocity(btVector3(w[15], w[16], w[17]));
      body->clearForces();
      w += kWordsPerBody;
    }
  }

  // Members in construction order; the world is destroyed first.
  btDefaultCollisionConfiguration configuration_;
  btCollisionDispatcher dispatcher_{&configuration_};
  btDbvtBroadphase broadphase_;
  CanonicalContactSolver constraint_solver_;
  btEmptyShape no_geometry_;
  std::vector<std::unique_ptr<btConvexHullShape>> shapes_;  // outlive the bodies that use them
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<std::unique_ptr<btRigidBody>> walls_;
  int serial_ = 0;  // user index of bodies and walls, in creation order: the solver's sort key
  std::vector<double> torque_scale_;  // the inertia scale of each body (its torque gets the same)
  std::vector<double> force_scale_;   // its mass scale (its force gets the same): 1 without collisions
  std::vector<double> mass_;          // as given: kg (kg/m planar)
  std::vector<Eigen::Vector3d> moments_;  // as given, principal
  double shared_scale_ = 0.0;         // collisions on: every body's scale
  btDiscreteDynamicsWorld world_{&dispatcher_, &broadphase_, &constraint_solver_, &configuration_};
};

}  // namespace

std::unique_ptr<Solver> make_bullet_solver(const SolverOptions& options) {
  return std::make_unique<BulletSolver>(options);
}

}  // namespace grit::rigid
