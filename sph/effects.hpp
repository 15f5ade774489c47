#pragma once
// What the target simulates: the list of effects and the numerical parameters. Immutable during a
// run (the "model" half of model/state); the particle state lives in Particles<D>.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sph/constitutive/materials.hpp"
#include "sph/effect.hpp"
#include "sph/kernel.hpp"

namespace grit::sph {

// Each flag switches one effect; an effect that is off allocates no field and runs no code. Which
// effects exist, their names, what each needs and what it does are declared once, in kEffectTable.
struct Effects {
  bool elasticity = true;            // hypo-elastic deviatoric stress, Jaumann rate
  bool plasticity = false;           // J2 radial return with the flow-stress model
  bool thermal_softening = false;    // temperature field, adiabatic heating, thermal term of flow stress
  bool damage = false;               // Johnson-Cook cumulative damage and failure
  bool artificial_viscosity = true;  // Monaghan artificial viscosity
  bool artificial_stress = false;    // Monaghan/Gray artificial stress against tensile instability
  bool kernel_gradient_correction = false;
  bool mls_density = false;          // periodic MLS density re-initialisation
  bool xsph = false;
  std::optional<Eigen::Vector3d> gravity;  // m/s^2; the first D components are used

  // Whether the target simulates e (gravity: a vector is set; friction is the contact's: never here).
  bool on(Effect e) const;
  // The names of the active effects, in pipeline order.
  std::vector<std::string> active() const;
};


// One row per effect, index-aligned with Effect: everything that names an effect, checks its
// dependencies or documents it (Effects::active, TargetModel::validate, the scene loader and its
// schema, docs/scenes.md) reads it from here.
struct EffectInfo {
  Effect effect;
  std::string_view name;   // canonical: in Scene::effects, Effects::active and the outputs
  std::string_view alias;  // a short name a scene may write instead ("" for none)
  std::string_view needs;  // the effect it needs ("" for none) ...
  std::string_view why;    // ... and why
  std::string_view needs_key;  // a scene key it needs, for the docs ("" for none)
  std::string_view meaning;    // what it switches on, for the docs
  bool Effects::*flag;         // its flag, or nullptr (gravity, friction: see Effect)
};

inline constexpr EffectInfo kEffectTable[] = {
    {Effect::elasticity, "elasticity", "", "", "", "",
     "hypo-elastic deviatoric stress (Jaumann rate); without it the target is a fluid (EOS only)", &Effects::elasticity},
    {Effect::plasticity, "plasticity", "", "elasticity", "the flow stress caps the deviatoric stress", "",
     "J2 radial return onto the Johnson-Cook flow stress; rate law from the material", &Effects::plasticity},
    {Effect::thermal_softening, "thermal_softening", "", "plasticity", "heat comes from plastic work", "",
     "temperature field, adiabatic heating, the (1 - T*^m) term", &Effects::thermal_softening},
    {Effect::damage, "damage", "", "plasticity", "damage grows with plastic strain", "",
     "Johnson-Cook cumulative damage; failed particles carry no tension and no deviator", &Effects::damage},
    {Effect::artificial_viscosity, "artificial_viscosity", "", "", "", "",
     "Monaghan artificial viscosity (numerics.viscosity_alpha, viscosity_beta)", &Effects::artificial_viscosity},
    {Effect::artificial_stress, "artificial_stress", "", "", "", "",
     "Gray-Monaghan-Swift artificial stress against the tensile instability", &Effects::artificial_stress},
    {Effect::kernel_gradient_correction, "kernel_gradient_correction", "kgc", "", "", "", "kernel gradient correction",
     &Effects::kernel_gradient_correction},
    {Effect::mls_density, "mls_density", "mls", "", "", "",
     "MLS density re-initialisation every numerics.mls_interval steps", &Effects::mls_density},
    {Effect::xsph, "xsph", "", "", "", "", "XSPH velocity smoothing of the particle motion", &Effects::xsph},
    {Effect::gravity, "gravity", "", "", "", "", "gravity on the target and the impactors (top-level `gravity`)",
     nullptr},
    {Effect::friction, "friction", "", "", "", "contact.friction_coefficient > 0",
     "Coulomb friction with a tangential spring in the contact", nullptr},
};

constexpr const EffectInfo& info(Effect e) { return kEffectTable[static_cast<std::size_t>(e)]; }
// The row whose name or alias this is, or nullptr.
const EffectInfo* find_effect(std::string_view name);

// Where the artificial viscosity acts (docs/energy.md, "Low dissipation"). Each gives every particle
// a factor f_i in [0, 1] on alpha and beta; a pair uses (f_i + f_j)/2.
//   none             f = 1: Monaghan's viscosity in every approaching pair, shear flow included;
//   balsara          f = |div v| / (|div v| + sqrt(2) |L - div v I / D| + 1e-4 c / h) from the last step's
//                    velocity gradient (Balsara 1995, with the whole non-volumetric part of L in place of
//                    the curl, so that isochoric plastic flow, rotational or not, is let through);
//   morris_monaghan  df/dt = -(f - f_min)/tau + max(-div v, 0) (1 - f), tau = h / (l c)
//                    (Morris & Monaghan 1997): f rises in compression and decays behind it;
//   reconstruction   f = 1, but Pi_ij is formed from the velocities extrapolated from both particles
//                    to the pair's midpoint with their last velocity gradients, limited (van Leer):
//                    v_ij . x_ij - phi_ij x_ij . (L_i + L_j) x_ij / 2, phi_ij = 4 a b / (a + b)^2 for
//                    a = x_ij . L_i x_ij, b = x_ij . L_j x_ij of one sign, else 0, and never above
//                    the plain approach (Christensen 1990; Frontiere, Raskin & Owen 2017). A linear
//                    velocity field (uniform compression, shear, plastic flow) is not damped at all;
//                    what the gradients do not explain (a jump, odd-even noise) is.
enum class ViscositySwitch { none, balsara, morris_monaghan, reconstruction };
ViscositySwitch parse_viscosity_switch(const std::string& name);  // std::invalid_argument naming the accepted
const char* name_of(ViscositySwitch s);

// What KGC corrects at a free surface (sph/kernel_correction.hpp): every direction (full), or the
// directions along the surface only, the plain gradient along the support's missing side (tangential).
enum class KgcSurface { full, tangential };
KgcSurface parse_kgc_surface(const std::string& name);  // std::invalid_argument naming the accepted

// Where a density reset's EOS energy goes (sph/material_update.hpp). own: e is held, so each particle
// takes its own change of compression energy as heat, of either sign; a particle the filter compresses
// is cooled, and can end below zero (A1: -146 J/kg, docs/energy.md section 2b). released: each
// particle moves along its own isentrope (e takes its change of compression energy), and the net
// energy the reset released is heat in the particles that released it, in proportion; no particle is
// cooled while the net is positive, and the total heat is the same.
enum class MlsResetHeat { own, released };
MlsResetHeat parse_mls_reset_heat(const std::string& name);  // std::invalid_argument naming the accepted

// Where the artificial stress's pair work goes (sph/pair_terms.cpp). internal_energy: half of each
// pair's into each particle's e, so kinetic plus internal energy is conserved; where the repulsion
// pushes particles apart it pays their kinetic energy out of e, whatever e holds, and takes some
// below zero (docs/energy.md section 2b). apart: booked on its own ledger line and not into e, as
// the XSPH work is: e holds only what the stresses, the viscosity and the resets put there, and the
// energy the repulsion creates or takes is a numerical term of the balance.
enum class ArtificialStressWork { internal_energy, apart };
ArtificialStressWork parse_artificial_stress_work(const std::string& name);  // std::invalid_argument naming the accepted

struct Numerics {
  KernelType kernel = KernelType::cubic_spline;  // the paper's family
  double particle_spacing = 0.0;                 // dx, m (sets h and the artificial-stress reference)
  double smoothing_ratio = 1.3;                  // h / dx
  double cfl = 0.25;                             // dt <= cfl h / (c + |v|)
  double acceleration_factor = 0.25;             // dt <= factor sqrt(h / |a|)
  double viscosity_alpha = 1.0;                  // Monaghan alpha (linear term)
  double viscosity_beta = 1.0;                   // Monaghan beta (quadratic term)
  ViscositySwitch viscosity_switch = ViscositySwitch::balsara;  // docs/energy.md: the measured choice
  double viscosity_minimum = 0.1;  // f_min of morris_monaghan (alpha_min / alpha)
  double viscosity_decay = 0.2;    // l of morris_monaghan: f decays over h / (l c)
  // The low-dissipation limiter of the linear term (Zhang, Hu & Adams 2017's, on Monaghan's form):
  // alpha scaled by min(w / (M c), 1), w = -v_ij . x_ij / |x_ij| the pair's approach speed, M this
  // Mach number (their limiter is M = 1/3). A weak jump, w << c, is then damped as w^2, as the
  // quadratic term and a von Neumann-Richtmyer viscosity damp it, where the linear term damps it as
  // w c: the Taylor bars' smooth compression at the wall took most of their viscous heat through it
  // (docs/energy.md section 4j). 0: no limiter, the full linear term.
  double viscosity_limiter_mach = 0.0;
  double xsph_epsilon = 0.5;
  double artificial_stress_epsilon = 0.3;
  double artificial_stress_exponent = 4.0;
  ArtificialStressWork artificial_stress_work = ArtificialStressWork::internal_energy;
  int mls_interval = 20;  // steps between MLS re-initialisations
  MlsResetHeat mls_reset_heat = MlsResetHeat::own;
  // Verlet skin: neighbour lists are built out to 2h + skin and rebuilt only once a particle has
  // moved skin/2 since the last build, so no pair within 2h is ever missed.
  double neighbour_skin_ratio = 0.15;  // skin / h
  // Keep each step's pair gradient factors and pair forces for the passes that follow (sph/pair_cache.hpp):
  // faster, (D + 1) doubles more per neighbour; off, the same results bit for bit.
  bool pair_cache = true;
  // KGC falls back to the plain gradient where det(M)/(tr(M)/D)^D (1 on a full isotropic support)
  // is below this, or where tr(M)/D (1 on a full support) is below kgc_min_fill; and, in that
  // direction only, along each eigenvector of M whose eigenvalue is below kgc_min_direction_fill
  // (across a sheet one particle thick: sph/kernel_correction.cpp).
  double kgc_min_conditioning = 0.05;
  double kgc_min_fill = 0.2;
  double kgc_min_direction_fill = 0.0;  // off; 0.1 takes only sheets one particle thick
  KgcSurface kgc_surface = KgcSurface::full;

  double smoothing_length() const { return smoothing_ratio * particle_spacing; }
};

struct TargetModel {
  Material material;
  Effects effects;
  Numerics numerics;
  void validate() const;  // throws std::invalid_argument naming the bad parameter
};

}  // namespace grit::sph
