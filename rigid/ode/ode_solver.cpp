#include "rigid/ode/ode_solver.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "rigid/ode/contact_clipping.hpp"

#ifndef dDOUBLE
#error "grit needs ODE built in double precision (dDOUBLE)"
#endif

namespace grit::rigid {

namespace {

// dInitODE2 / dCloseODE once per process, whatever the number of solvers.
struct OdeLibrary {
  OdeLibrary() {
    if (dInitODE2(0) == 0) throw std::runtime_error("ode solver: dInitODE2 failed");
  }
  ~OdeLibrary() { dCloseODE(); }
  OdeLibrary(const OdeLibrary&) = delete;
  OdeLibrary& operator=(const OdeLibrary&) = delete;
};

// Settings (docs/rigid.md): dWorldStep (the direct solver; no iterations, no
// warm start, so the state is just the bodies), no damping, no auto-disable,
// no angular speed cap, gravity only if asked, gyroscopic term on (explicit),
// finite-rotation mode (the exact turn of omega dt, as Bullet does). Each step:
// v += a dt, then x += v dt and the turn; ODE clears its accumulators after.
// Planar motion by constraining: the loads reach ODE projected onto the plane
// and z is a principal axis (rotated only about z), so the out-of-plane
// components stay exactly zero; a projection after each step guards that.
//
// Collisions on (docs/rigid.md section 11): every body and wall a dCreateConvex geom in one simple
// space (its pair order is the creation order: deterministic). Before each step dSpaceCollide
// finds the touching pairs and dCollide their contact; the contact is completed by clipping
// (contact_clipping.hpp: ODE's convex collider gives one point), and each point becomes a contact
// joint for this step only (the group is emptied after it, so contacts carry no state):
// dContactBounce with bounce = e at any speed (bounce_vel 0), so the joint targets a normal
// velocity -e v_n; soft ERP 0, no position correction (the default pushes apart at erp depth/dt,
// with depth ~ u dt at the first contact: 0.2 u of spurious velocity); soft CFM 0, a hard contact;
// Coulomb friction, a pyramid in 3D, as a fixed point over whole solves (advance()). In planar
// motion the points are moved to z = 0 and merged (the prism's two ends give the same point), the
// normal and the one friction direction lie in the plane: ODE has no angular factor, and a point
// at z = +-h would feel the slab's out-of-plane inertia.
class OdeSolver final : public Solver {
 public:
  explicit OdeSolver(const SolverOptions& options) : Solver("ode", options) {
    static const OdeLibrary library;
    world_ = dWorldCreate();
    dWorldSetGravity(world_, options.gravity.x(), options.gravity.y(), options.gravity.z());
    dWorldSetAutoDisableFlag(world_, 0);
    dWorldSetLinearDamping(world_, 0.0);
    dWorldSetAngularDamping(world_, 0.0);
    dWorldSetMaxAngularSpeed(world_, dInfinity);
    if (options.collisions.enabled) {
      space_ = dSimpleSpaceCreate(nullptr);
      contact_group_ = dJointGroupCreate(0);
    }
  }

  ~OdeSolver() override {
    if (contact_group_) dJointGroupDestroy(contact_group_);
    if (space_) dSpaceDestroy(space_);  // and its geoms
    dWorldDestroy(world_);
  }

 private:
  static constexpr std::size_t kWordsPerBody = 13;
  static constexpr int kMaxContacts = 64;  // per pair and step
  static constexpr int kMaxCoulombSolves = 50;
  // A face within 0.08 deg of ODE's normal is a face contact; otherwise (edge on edge) ODE's point is kept.
  static constexpr double kMinAlignment = 1.0 - 1e-6;

  // A collision solid: ODE keeps pointers into these arrays for the geom's life.
  struct Solid {
    ConvexPolyhedron hull;
    std::vector<dReal> planes, points;
    std::vector<unsigned int> polygons;
    dGeomID geom = nullptr;
    dBodyID body = nullptr;  // nullptr: a wall
  };

  Solid& make_solid(const ConvexPolyhedron& hull) {
    auto solid = std::make_unique<Solid>();
    solid->hull = hull;
    for (const auto& v : hull.vertices) solid->points.insert(solid->points.end(), {v.x(), v.y(), v.z()});
    for (const auto& f : hull.faces) {
      solid->planes.insert(solid->planes.end(), {f.normal.x(), f.normal.y(), f.normal.z(), f.offset});
      solid->polygons.push_back(static_cast<unsigned int>(f.loop.size()));
      solid->polygons.insert(solid->polygons.end(), f.loop.begin(), f.loop.end());
    }
    solid->geom = dCreateConvex(space_, solid->planes.data(), static_cast<unsigned int>(hull.faces.size()),
                                solid->points.data(), static_cast<unsigned int>(hull.vertices.size()),
                                solid->polygons.data());
    dGeomSetData(solid->geom, solid.get());
    clipper_.reserve(hull.largest_face());
    solids_.push_back(std::move(solid));
    return *solids_.back();
  }

  void create_wall(const ConvexPolyhedron& hull, const Eigen::Vector3d& position, const Eigen::Quaterniond& q) override {
    const Solid& solid = make_solid(hull);
    dGeomSetPosition(solid.geom, position.x(), position.y(), position.z());
    const dQuaternion wxyz = {q.w(), q.x(), q.y(), q.z()};
    dGeomSetQuaternion(solid.geom, wxyz);
  }

  std::size_t last_step_contacts() const override { return contacts_.size(); }

  static Eigen::Isometry3d geom_pose(dGeomID geom) {
    const dReal* x = dGeomGetPosition(geom);
    dQuaternion q;
    dGeomGetQuaternion(geom, q);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    pose.translation() = Eigen::Vector3d(x[0], x[1], x[2]);
    return pose;
  }

  static void near_callback(void* self, dGeomID g1, dGeomID g2) { static_cast<OdeSolver*>(self)->collide(g1, g2); }

  // One touching pair: its contact points into contacts_ (body-carrying geom first, so that a
  // joint's first body exists and its feedback f1 is that body's).
  //
  // dSpaceCollide hands over each pair in the order of the space's internal lists, which ODE
  // reorders as geoms move (dirty geoms first); so a world restored from a checkpoint could meet
  // the same pair as (b, a) instead of (a, b), and dCollide's points, and so the step, would round
  // differently. The pair is therefore put in an order of the scene alone: a body-carrying solid
  // first, and of two bodies the one created first; the space reports pairs in its own order too, so
  // the points are sorted by the pair's creation order afterwards (order_contacts).
  void collide(dGeomID g1, dGeomID g2) {
    const Solid* a = static_cast<const Solid*>(dGeomGetData(g1));
    const Solid* b = static_cast<const Solid*>(dGeomGetData(g2));
    if (!a->body || (b->body && creation_index(g2) < creation_index(g1))) std::swap(g1, g2);
    const Solid& s1 = *static_cast<const Solid*>(dGeomGetData(g1));
    const Solid& s2 = *static_cast<const Solid*>(dGeomGetData(g2));
    if (!s1.body) return;  // wall on wall
    int n = dCollide(g1, g2, kMaxContacts, &pair_[0].geom, sizeof(dContact));
    if (n <= 0) return;
    const Eigen::Vector3d ode_normal(pair_[0].geom.normal[0], pair_[0].geom.normal[1], pair_[0].geom.normal[2]);
    clipper_.clip(s1.hull, geom_pose(g1), s2.hull, geom_pose(g2), ode_normal, kMinAlignment);
    if (!clipper_.points.empty()) {
      n = 0;
      for (const ode_contact::Point& p : clipper_.points) {
        if (n == kMaxContacts) break;
        dContactGeom& g = pair_[n].geom;
        g.pos[0] = p.position.x(), g.pos[1] = p.position.y(), g.pos[2] = p.position.z();
        g.normal[0] = clipper_.contact_normal.x(), g.normal[1] = clipper_.contact_normal.y();
        g.normal[2] = clipper_.contact_normal.z();
        g.depth = p.depth;
        g.g1 = g1, g.g2 = g2;
        ++n;
      }
    }
    if (motion() == Motion::planar) n = flatten(n, std::max(s1.hull.radius(), s2.hull.radius()));
    for (int i = 0; i < n; ++i) {
      contacts_.push_back(pair_[i]);
      contact_bodies_.emplace_back(s1.body, s2.body);
    }
  }

  std::size_t creation_index(dGeomID g) const {
    for (std::size_t k = 0; k < solids_.size(); ++k)
      if (solids_[k]->geom == g) return k;
    return solids_.size();
  }

  // This step's points, pair by pair in the solids' creation order (collide() above); within a pair
  // dCollide's own order, which depends on the state only.
  void order_contacts() {
    order_.resize(contacts_.size());
    for (std::size_t i = 0; i < order_.size(); ++i)
      order_[i] = {creation_index(contacts_[i].geom.g1), creation_index(contacts_[i].geom.g2), i};
    std::sort(order_.begin(), order_.end());
    sorted_contacts_.resize(contacts_.size());
    sorted_bodies_.resize(contacts_.size());
    for (std::size_t i = 0; i < order_.size(); ++i) {
      sorted_contacts_[i] = contacts_[order_[i][2]];
      sorted_bodies_[i] = contact_bodies_[order_[i][2]];
    }
    contacts_.swap(sorted_contacts_);
    contact_bodies_.swap(sorted_bodies_);
  }

  // This step's contact joints. limit: nullptr, ODE's own friction pyramid (dContactApprox1);
  // otherwise a friction force bound per point (N), for the Coulomb iteration in advance().
  void create_contact_joints(const double* limit) {
    const CollisionOptions& c = collisions();
    const bool planar = motion() == Motion::planar;
    for (std::size_t i = 0; i < contacts_.size(); ++i) {
      dContact& contact = contacts_[i];
      dSurfaceParameters& surface = contact.surface;
      surface = dSurfaceParameters{};
      surface.mode = dContactBounce | dContactSoftERP | dContactSoftCFM;
      surface.bounce = c.restitution;
      surface.bounce_vel = 0.0;
      surface.soft_erp = 0.0;
      surface.soft_cfm = 0.0;
      if (limit) {
        surface.mu = limit[i];  // Approx0: a force bound
      } else {
        surface.mu = c.friction;
        if (c.friction > 0.0) surface.mode |= dContactApprox1;
      }
      surface.mu2 = surface.mu;
      if (planar) {
        // One friction direction, in the plane: z x n; none out of it.
        const dReal* m = contact.geom.normal;
        contact.fdir1[0] = -m[1], contact.fdir1[1] = m[0], contact.fdir1[2] = 0.0;
        surface.mode |= dContactFDir1 | dContactMu2;
        surface.mu2 = 0.0;
      }
      const dJointID joint = dJointCreateContact(world_, contact_group_, &contact);
      dJointAttach(joint, contact_bodies_[i].first, contact_bodies_[i].second);
      dJointSetFeedback(joint, &feedback_[i]);
    }
  }

  // Planar motion: points to z = 0, normals into the plane, and a point already listed (the
  // prism's other end) dropped. Returns the new count.
  int flatten(int n, double radius) {
    int kept = 0;
    for (int i = 0; i < n; ++i) {
      dContactGeom g = pair_[i].geom;
      g.pos[2] = 0.0;
      const double norm = std::hypot(g.normal[0], g.normal[1]);
      if (!(norm > 0.0)) continue;  // a normal along z carries nothing in the plane
      g.normal[0] /= norm, g.normal[1] /= norm, g.normal[2] = 0.0;
      bool seen = false;
      for (int j = 0; j < kept && !seen; ++j)
        seen = std::hypot(pair_[j].geom.pos[0] - g.pos[0], pair_[j].geom.pos[1] - g.pos[1]) <= 1e-9 * radius;
      if (!seen) pair_[kept++].geom = g;
    }
    return kept;
  }

  void create_body(double mass, const Eigen::Vector3d& principal_moments, const ConvexPolyhedron* hull) override {
    const dBodyID body = dBodyCreate(world_);
    dMass m;
    dMassSetZero(&m);
    dMassSetParameters(&m, mass, 0.0, 0.0, 0.0, principal_moments.x(), principal_moments.y(), principal_moments.z(), 0.0,
                       0.0, 0.0);
    dBodySetMass(body, &m);
    dBodySetAutoDisableFlag(body, 0);
    dBodySetFiniteRotationMode(body, 1);
    dBodySetFiniteRotationAxis(body, 0.0, 0.0, 0.0);  // full finite rotation
    dBodySetGyroscopicMode(body, 1);
    bodies_.push_back(body);
    written_quaternion_.push_back({1.0, 0.0, 0.0, 0.0});
    if (hull) {
      Solid& solid = make_solid(*hull);
      dGeomSetBody(solid.geom, body);
      solid.body = body;
    }
  }

  BodyMotion read_motion(BodyId id) const override {
    const dBodyID body = bodies_[id];
    const dReal* x = dBodyGetPosition(body);
    const dReal* q = dBodyGetQuaternion(body);  // (w, x, y, z)
    const dReal* v = dBodyGetLinearVel(body);
    const dReal* w = dBodyGetAngularVel(body);
    return BodyMotion{Eigen::Vector3d(x[0], x[1], x[2]), Eigen::Quaterniond(q[0], q[1], q[2], q[3]),
                      Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Vector3d(w[0], w[1], w[2])};
  }

  // dBodySetQuaternion normalises what it is given, and normalising twice need
  // not give the same bits. So the backend always sets the orientation itself
  // (after every step too) and saves the quaternion it passed, not the stored
  // one: a restore then repeats exactly the same call.
  void set_quaternion(BodyId id, const std::array<double, 4>& q) {
    written_quaternion_[id] = q;
    dBodySetQuaternion(bodies_[id], q.data());
  }

  void write_pose(BodyId id, const Eigen::Vector3d& position, const Eigen::Quaterniond& q) override {
    dBodySetPosition(bodies_[id], position.x(), position.y(), position.z());
    set_quaternion(id, {q.w(), q.x(), q.y(), q.z()});
  }

  void write_linear_velocity(BodyId id, const Eigen::Vector3d& v) override {
    dBodySetLinearVel(bodies_[id], v.x(), v.y(), v.z());
  }

  void write_angular_velocity(BodyId id, const Eigen::Vector3d& w) override {
    dBodySetAngularVel(bodies_[id], w.x(), w.y(), w.z());
  }

  void add_loads(std::span<const Eigen::Vector3d> force, std::span<const Eigen::Vector3d> torque) {
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      dBodyAddForce(bodies_[i], force[i].x(), force[i].y(), force[i].z());
      dBodyAddTorque(bodies_[i], torque[i].x(), torque[i].y(), torque[i].z());
    }
  }

  void world_step(double dt) {
    const int stepped = dWorldStep(world_, dt);
    if (contact_group_) dJointGroupEmpty(contact_group_);
    if (stepped == 0) throw std::runtime_error("ode solver: dWorldStep ran out of memory");
  }

  // ODE's friction pyramid bounds each friction row by mu times the normal force as it stands
  // when the LCP first takes up that row, before friction has changed it, so a sliding impact
  // misses Coulomb's law (measured: 10% of the spin in SlidingTipOnFaceFollowsCoulomb). So with
  // friction the step is solved as a fixed point: from the same start, step with each point's
  // friction bounded by a force mu f_n, f_n the normal force of the previous solve (the first
  // solve: ODE's pyramid), until the bounds repeat to 1e-12; the last solve is the step. The
  // contraction is mu |n.K t| / (n.K n) < 1 (K: the contact's compliance); kMaxCoulombSolves caps it.
  void advance(double dt, std::span<const Eigen::Vector3d> force, std::span<const Eigen::Vector3d> torque) override {
    if (space_) {
      contacts_.clear();
      contact_bodies_.clear();
      dSpaceCollide(space_, this, &OdeSolver::near_callback);
      order_contacts();
      if (feedback_.size() < contacts_.size()) feedback_.resize(contacts_.size());
    }
    if (!space_ || contacts_.empty() || collisions().friction == 0.0) {
      add_loads(force, torque);
      if (space_) create_contact_joints(nullptr);
      world_step(dt);
    } else {
      save_words(start_);
      limits_.assign(contacts_.size(), 0.0);
      for (int solve = 0;; ++solve) {
        add_loads(force, torque);
        create_contact_joints(solve == 0 ? nullptr : limits_.data());
        world_step(dt);
        double change = 0.0, largest = 0.0;
        for (std::size_t i = 0; i < contacts_.size(); ++i) {
          const dReal* n = contacts_[i].geom.normal;
          const dReal* f = feedback_[i].f1;  // on the first body, whose side the normal points into
          const double bound = collisions().friction * std::max(0.0, f[0] * n[0] + f[1] * n[1] + f[2] * n[2]);
          change = std::max(change, std::abs(bound - limits_[i]));
          largest = std::max(largest, bound);
          limits_[i] = bound;
        }
        if ((solve > 0 && change <= 1e-12 * largest) || solve + 1 == kMaxCoulombSolves) break;
        restore_words(start_);
      }
    }
    const bool planar = motion() == Motion::planar;
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      const dBodyID body = bodies_[i];
      const dReal* q = dBodyGetQuaternion(body);
      std::array<double, 4> next = {q[0], q[1], q[2], q[3]};
      if (planar) {
        const dReal* x = dBodyGetPosition(body);
        const dReal* v = dBodyGetLinearVel(body);
        const dReal* w = dBodyGetAngularVel(body);
        dBodySetPosition(body, x[0], x[1], 0.0);
        dBodySetLinearVel(body, v[0], v[1], 0.0);
        dBodySetAngularVel(body, 0.0, 0.0, w[2]);
        next[1] = 0.0;
        next[2] = 0.0;
      }
      set_quaternion(i, next);
    }
  }

  void save_words(std::vector<double>& words) const override {
    words.clear();
    words.reserve(kWordsPerBody * bodies_.size());
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      const dReal* x = dBodyGetPosition(bodies_[i]);
      const dReal* v = dBodyGetLinearVel(bodies_[i]);
      const dReal* w = dBodyGetAngularVel(bodies_[i]);
      words.insert(words.end(), x, x + 3);
      words.insert(words.end(), written_quaternion_[i].begin(), written_quaternion_[i].end());
      words.insert(words.end(), v, v + 3);
      words.insert(words.end(), w, w + 3);
    }
  }

  void restore_words(std::span<const double> words) override {
    if (words.size() != kWordsPerBody * bodies_.size()) throw std::invalid_argument("ode solver: state has the wrong size");
    const double* w = words.data();
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      dBodySetPosition(bodies_[i], w[0], w[1], w[2]);
      set_quaternion(i, {w[3], w[4], w[5], w[6]});
      dBodySetLinearVel(bodies_[i], w[7], w[8], w[9]);
      dBodySetAngularVel(bodies_[i], w[10], w[11], w[12]);
      dBodySetForce(bodies_[i], 0.0, 0.0, 0.0);
      dBodySetTorque(bodies_[i], 0.0, 0.0, 0.0);
      w += kWordsPerBody;
    }
  }

  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;             // collisions only
  dJointGroupID contact_group_ = nullptr;  // this step's contact joints
  std::vector<std::unique_ptr<Solid>> solids_;
  std::array<dContact, kMaxContacts> pair_{};  // one pair's points
  std::vector<dContact> contacts_;             // this step's points, all pairs
  std::vector<std::pair<dBodyID, dBodyID>> contact_bodies_;
  std::vector<std::array<std::size_t, 3>> order_;  // order_contacts' scratch: pair, then place in the list
  std::vector<dContact> sorted_contacts_;
  std::vector<std::pair<dBodyID, dBodyID>> sorted_bodies_;
  std::vector<dJointFeedback> feedback_;
  std::vector<double> start_, limits_;         // the Coulomb iteration's start state and force bounds
  ode_contact::Clipper clipper_;
  std::vector<dBodyID> bodies_;
  std::vector<std::array<double, 4>> written_quaternion_;  // (w, x, y, z) last passed to dBodySetQuaternion
};

}  // namespace

std::unique_ptr<Solver> make_ode_solver(const SolverOptions& options) { return std::make_unique<OdeSolver>(options); }

}  // namespace grit::rigid
