// Impacts of a rigid square on an SPH target through the penalty contact: exact momentum
// exchange, the energy budget, determinism across thread counts, symmetry (no spurious torque,
// mirrored orientations rotate oppositely), the rotation sense the geometry dictates, bounded
// penetration of a fast corner, independence of the rigid backend, substeps and several
// impactors.
#include <gtest/gtest.h>

#include "tests/support/omp_threads.hpp"
#include <omp.h>

#include <cmath>
#include <numbers>

#include "coupling/world.hpp"
#include "impact_loop.hpp"
#include "rigid/body_kinematics.hpp"
#include "sph/constitutive/materials.hpp"
#include "sph/lattice.hpp"

using namespace grit;
using coupling::World;

namespace {

constexpr double dx = 100e-6;  // m
constexpr double side = 2e-3;  // m, the square impactor

struct Case {
  double speed = 20.0;         // m/s
  double angle_deg = 90.0;     // impact angle from the surface
  double theta_deg = 0.0;      // counter-clockwise orientation of the square
  double x_offset = 0.0;       // m, of the impactor from the target's centre line
  bool plastic = false;
  bool clamped = true;
  std::string backend = "reference";
  int sph_substeps = 1;
  int impactors = 1;
  long max_steps = 4000;
  bool expect_rebound = true;  // the impactor leaves the target within max_steps
  double friction = 0.0;       // Coulomb coefficient
  bool viscosity = true;
  bool kgc = true;
  bool elastic = true;
  int disc_sides = 0;          // > 0: a disc of diameter `side` as a regular polygon instead of the square
  bool artificial_stress = false;
  bool stress_work_apart = false;    // numerics.artificial_stress_work = "apart"
  double carried_stress_work = 0.0;  // J/kg already on each particle's artificial_stress_work (a sequence's)
};

struct Outcome {
  Eigen::Vector3d velocity, angular_velocity;  // of impactor 0 after contact
  double deepest = 0.0;                        // m, over the whole run
  double momentum_error = 0.0;                 // |P - P0 - clamp impulse| / |P0|
  double balance_error = 0.0, contact_error = 0.0, initial_energy = 0.0;
  long contact_steps = 0, steps = 0;
  double mean_dt = 0.0;
  double friction_loss = 0.0, damping_loss = 0.0;
  double angular_momentum_error = 0.0;  // |L - L0| / |L0| about the origin (free target)
  double peak_force = 0.0;              // N/m, largest |contact force| on impactor 0
  double stress_work_at_start = 0.0, stress_work_apart = 0.0;  // J/m, the target's artificial_stress_apart
};

std::vector<Eigen::Vector2d> square_vertices() {
  const double h = 0.5 * side;
  return {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
}

std::vector<Eigen::Vector2d> disc_vertices(int sides) {
  std::vector<Eigen::Vector2d> v;
  for (int k = 0; k < sides; ++k) {
    const double phi = 2 * std::numbers::pi * k / sides;
    v.emplace_back(0.5 * side * std::cos(phi), 0.5 * side * std::sin(phi));
  }
  return v;
}

Outcome run(const Case& c) {
  sph::TargetModel model;
  model.material = sph::al6061_t6();
  model.numerics.particle_spacing = dx;
  model.effects.elasticity = c.elastic;
  model.effects.plasticity = c.plastic;
  model.effects.artificial_viscosity = c.viscosity;
  model.effects.kernel_gradient_correction = c.kgc;
  model.effects.artificial_stress = c.artificial_stress;
  if (c.stress_work_apart) model.numerics.artificial_stress_work = sph::ArtificialStressWork::apart;
  const double half_width = 4e-3, depth = 3e-3;
  auto particles = sph::lattice_block<2>(sph::Vec<2>(-half_width, -depth), sph::Vec<2>(half_width, 0.0), dx,
                                         model.material.elastic.density, [&](const sph::Vec<2>& x) {
                                           const bool wall = x[1] < -depth + 3 * dx;
                                           return c.clamped && wall ? sph::Motion::clamped : sph::Motion::free;
                                         });
  std::vector<coupling::ImpactorSetup> imps;
  const auto outline = c.disc_sides > 0 ? disc_vertices(c.disc_sides) : square_vertices();
  const rigid::Shape square = rigid::Shape::polygon(outline);
  const double theta = c.theta_deg * std::numbers::pi / 180, alpha = c.angle_deg * std::numbers::pi / 180;
  // Lowest vertex just above the contact distance of the surface (the surface is at y = 0 and the
  // top particle layer at -dx/2).
  double lowest = 0.0;
  for (const auto& v : outline) lowest = std::min(lowest, std::sin(theta) * v.x() + std::cos(theta) * v.y());
  for (int k = 0; k < c.impactors; ++k) {
    coupling::ImpactorSetup s{"square", square, 7850.0, {}, {}, {}};
    const double x = c.x_offset + (c.impactors == 1 ? 0.0 : (k - 0.5) * 3.5e-3);
    s.pose.position = Eigen::Vector3d(x, -lowest + 0.1 * dx, 0.0);
    s.pose.orientation = rigid::planar_orientation(theta);
    s.velocity = c.speed * Eigen::Vector3d(std::cos(alpha), -std::sin(alpha), 0.0);
    imps.push_back(s);
  }
  coupling::CouplingOptions opt;
  opt.sph_substeps = c.sph_substeps;
  opt.contact.friction_coefficient = c.friction;
  if (c.carried_stress_work != 0.0) particles.artificial_stress_work.assign(particles.size(), c.carried_stress_work);
  World<2> world(model, std::move(particles), c.backend, imps, opt);
  const Eigen::Vector3d p0 = world.total_momentum();
  const Eigen::Vector3d l0 = world.total_angular_momentum();
  Outcome out;
  out.initial_energy = world.energy().initial_total;
  out.stress_work_at_start = world.energy().target.artificial_stress_apart;
  const coupling::testing::ImpactRun r = coupling::testing::run_until_rebound(world, c.max_steps, [&] {
    out.deepest = std::max(out.deepest, world.contact().deepest_penetration());
    out.peak_force = std::max(out.peak_force, world.contact().loads()[0].force.norm());
  });
  out.contact_steps = r.contact_steps;
  EXPECT_TRUE(r.touched);
  if (c.expect_rebound) {
    EXPECT_TRUE(r.rebounded) << "the impactor must have left the target within " << c.max_steps << " steps";
  }
  out.steps = world.steps();
  out.mean_dt = world.time() / static_cast<double>(out.steps);
  out.velocity = world.solver().linear_velocity(world.body(0));
  out.angular_velocity = world.solver().angular_velocity(world.body(0));
  const Eigen::Vector3d clamp(world.target().clamp_impulse().x(), world.target().clamp_impulse().y(), 0.0);
  out.momentum_error = (world.total_momentum() - p0 - clamp).norm() / p0.norm();
  const coupling::EnergyBudget e = world.energy();
  out.balance_error = e.balance_error();
  out.stress_work_apart = e.target.artificial_stress_apart;
  out.friction_loss = e.friction_loss;
  out.damping_loss = e.damping_loss;
  out.angular_momentum_error = (world.total_angular_momentum() - l0).norm() / l0.norm();
  out.contact_error = e.contact_error();
  return out;
}

}  // namespace

// The artificial stress booked apart from e (numerics.artificial_stress_work = "apart"): the budget
// still closes to round-off, counting only this world's share of the line when the target carries
// a ledger from impacts before (a sequence's), and the repulsion did work (the check is not vacuous).
TEST(Impact, EnergyBudgetClosesWithTheArtificialStressBookedApart) {
  Case c;
  c.theta_deg = 10.0;
  c.artificial_stress = c.stress_work_apart = true;
  c.carried_stress_work = 5.0;
  c.expect_rebound = false;  // the budget holds at every step: the first 600 take the impact
  c.max_steps = 600;
  const Outcome o = run(c);
  EXPECT_GT(o.stress_work_at_start, 0.0);
  EXPECT_GT(std::abs(o.stress_work_apart - o.stress_work_at_start), 1e-6 * o.initial_energy);
  EXPECT_LT(std::abs(o.balance_error), 1e-10 * o.initial_energy);
}

// The impulse the particles get is the impulse the impactor loses, step by step.
TEST(Impact, MomentumIsExchangedExactlyWithAFreeTarget) {
  Case c;
  c.clamped = false;  // the target is knocked away with the impactor: no rebound to wait for
  c.expect_rebound = false;
  c.max_steps = 800;
  c.angle_deg = 60.0;
  c.theta_deg = 10.0;
  const Outcome o = run(c);
  EXPECT_LT(o.momentum_error, 1e-12);
}

// With the reference integrator (exact planar rotation) the budget closes to round-off. The
// penalty springs' own bookkeeping (work done = spring energy + losses) closes to the leap-frog's
// energy error of a spring, (omega dt)^2 / 8 <= 0.5% of the energy passing through it at the
// contact limit omega dt <= 0.2: 1% of the impact energy bounds it.
TEST(Impact, EnergyBudgetCloses) {
  Case c;
  c.theta_deg = 10.0;
  const Outcome o = run(c);
  EXPECT_LT(std::abs(o.balance_error), 1e-10 * o.initial_energy);
  EXPECT_LT(std::abs(o.contact_error), 1e-2 * o.initial_energy);
}

TEST(Impact, OneAndTwoThreadsGiveIdenticalBits) {
  Case c;
  c.theta_deg = 25.0;
  c.plastic = true;
  c.max_steps = 400;  // well into the contact
  c.expect_rebound = false;
  const Outcome one = [&] {
    const grit::testing::ScopedThreads threads(1);
    return run(c);
  }();
  const Outcome two = [&] {
    const grit::testing::ScopedThreads threads(2);
    return run(c);
  }();
  EXPECT_EQ(one.velocity, two.velocity);
  EXPECT_EQ(one.angular_velocity, two.angular_velocity);
}

// A flat face landing flat on a target symmetric about the impact line feels no net moment.
TEST(Impact, FlatFaceWithoutFrictionGivesNoSpuriousTorque) {
  const Outcome o = run(Case{});
  EXPECT_GT(o.velocity.y(), 0.0) << "it rebounds";
  // Mirror symmetry leaves only summation-order round-off: omega a/2 << 1e-9 V.
  EXPECT_LT(std::abs(o.angular_velocity.z()) * 0.5 * side, 1e-9 * 20.0);
  EXPECT_LT(std::abs(o.velocity.x()), 1e-9 * 20.0);
}

// A square tilted counter-clockwise lands on its left corner: the upward contact force acts left
// of the centre of mass, so the square turns clockwise (omega_z < 0); the mirrored tilt turns it
// the other way by the same amount.
TEST(Impact, CornerFirstRotatesAsTheGeometryDictates) {
  Case ccw;
  ccw.theta_deg = 20.0;
  Case cw = ccw;
  cw.theta_deg = -20.0;
  const Outcome a = run(ccw), b = run(cw);
  EXPECT_LT(a.angular_velocity.z(), 0.0);
  EXPECT_GT(b.angular_velocity.z(), 0.0);
  EXPECT_NEAR(a.angular_velocity.z(), -b.angular_velocity.z(), 1e-9 * std::abs(a.angular_velocity.z()));
  EXPECT_NEAR(a.velocity.x(), -b.velocity.x(), 1e-9 * std::abs(a.velocity.y()));
}

// A sharp corner at 100 m/s into elastic-plastic Al6061-T6: the penalty keeps every particle
// centre within a quarter spacing of the surface (the contact distance is half a spacing).
TEST(Impact, CornerFirstAt100MsPenetratesLessThanAQuarterSpacing) {
  Case c;
  c.speed = 100.0;
  c.theta_deg = 45.0;
  c.plastic = true;
  c.max_steps = 6000;
  const Outcome o = run(c);
  EXPECT_LT(o.deepest, 0.25 * dx) << "deepest particle " << o.deepest / dx << " dx inside";
  EXPECT_LT(o.momentum_error, 1e-12);
}

// Bullet and ODE are first-order (semi-implicit Euler), the reference integrator second order: the
// rebound differs by O(dt / t_contact) between them, and not more.
TEST(Impact, ReboundDoesNotDependOnTheRigidBackend) {
  Case c;
  c.theta_deg = 15.0;
  c.angle_deg = 70.0;
  const Outcome ref = run(c);
  for (const char* backend : {"bullet", "ode"}) {
    c.backend = backend;
    const Outcome o = run(c);
    const double bound = 10.0 / static_cast<double>(ref.contact_steps);
    EXPECT_LT((o.velocity - ref.velocity).norm(), bound * ref.velocity.norm()) << backend;
    EXPECT_LT(std::abs(o.angular_velocity.z() - ref.angular_velocity.z()),
              bound * std::abs(ref.angular_velocity.z()))
        << backend;
  }
}

// Four SPH steps per rigid step: momentum is still exchanged exactly (the mean force carries
// the summed impulse), while the impactor's surface is moved kinematically in between, which
// changes the rebound by a small amount only.
TEST(Impact, SubstepsKeepMomentumExactAndChangeTheReboundSlightly) {
  Case c;
  c.theta_deg = 10.0;
  const Outcome one = run(c);
  c.sph_substeps = 4;
  const Outcome four = run(c);
  EXPECT_LT(four.momentum_error, 1e-12);
  const double change = (four.velocity - one.velocity).norm() / one.velocity.norm();
  EXPECT_GT(change, 0.0) << "substeps change the coupling, so the result must differ";
  EXPECT_LT(change, 0.02);
}

TEST(Impact, TwoImpactorsEachHaveTheirOwnBody) {
  Case c;
  c.impactors = 2;
  c.theta_deg = 10.0;
  const Outcome o = run(c);
  EXPECT_LT(o.momentum_error, 1e-12);
  EXPECT_GT(o.velocity.y(), 0.0);
}

// Coulomb friction on an oblique flat-face landing: the bottom face is dragged backwards below
// the centre of mass, so the square spins forward (clockwise, omega_z < 0), loses more of its
// tangential velocity than without friction, and the sliding work is a loss in the budget.
TEST(Impact, FrictionSpinsAnObliqueLandingForwardAndDissipates) {
  Case c;
  c.angle_deg = 30.0;
  c.speed = 20.0;
  const Outcome smooth = run(c);
  c.friction = 0.3;
  const Outcome rough = run(c);
  EXPECT_LT(rough.angular_velocity.z(), 0.0);
  EXPECT_GT(std::abs(rough.angular_velocity.z()), 10.0 * std::abs(smooth.angular_velocity.z()));
  EXPECT_LT(rough.velocity.x(), smooth.velocity.x());
  EXPECT_GT(rough.friction_loss, 0.0);
  EXPECT_EQ(smooth.friction_loss, 0.0);
  EXPECT_LT(std::abs(rough.balance_error), 1e-10 * rough.initial_energy);
  EXPECT_LT(std::abs(rough.contact_error), 1e-2 * rough.initial_energy);
}

// Angular momentum about a fixed point through the contact: with central pair forces in the
// target (pressure only: no strength, viscosity or KGC) and a symplectic-Euler rigid backend
// (Bullet), both halves conserve x^n x v^{n+1/2} exactly, and the contact's arm to the particle
// makes the exchange exact: what is left is round-off. (Strength and KGC make SPH's pair forces
// non-central; their angular momentum error is a property of the SPH scheme, not of the contact.)
TEST(Impact, AngularMomentumAboutAFixedPointIsExchangedExactly) {
  Case c;
  c.clamped = false;
  c.expect_rebound = false;
  c.max_steps = 2500;
  c.angle_deg = 50.0;
  c.theta_deg = 20.0;
  c.elastic = false;
  c.viscosity = false;
  c.kgc = false;
  c.backend = "bullet";
  const Outcome o = run(c);
  const Eigen::Vector3d v0 = 20.0 * Eigen::Vector3d(std::cos(50.0 * std::numbers::pi / 180), -std::sin(50.0 * std::numbers::pi / 180), 0);
  EXPECT_GT((o.velocity - v0).norm(), 0.01 * 20.0) << "the contact must have exchanged momentum";
  EXPECT_LT(o.angular_momentum_error, 1e-12);
}

// A slow elastic impact of a disc: without damping or friction almost all of the kinetic energy
// comes back (restitution close to 1: what is lost stays as elastic vibration of the target and
// viscous heat).
TEST(Impact, SlowElasticDiscReboundsWithRestitutionNearOne) {
  Case c;
  c.disc_sides = 64;
  c.speed = 2.0;
  c.max_steps = 8000;
  const Outcome o = run(c);
  const double restitution = o.velocity.norm() / c.speed;
  EXPECT_GT(restitution, 0.9);
  EXPECT_LT(restitution, 1.0 + 1e-9);
}
