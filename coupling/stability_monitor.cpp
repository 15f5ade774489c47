#include "coupling/stability_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "coupling/embed.hpp"

namespace grit::coupling {

void StabilityLimits::validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("stability limits: " + what); };
  if (!(min_density_ratio >= 0.0 && min_density_ratio < 1.0))
    fail("min_density_ratio = " + std::to_string(min_density_ratio) + ": accepted 0 <= min < 1");
  if (!(max_density_ratio > 1.0 && std::isfinite(max_density_ratio)))
    fail("max_density_ratio = " + std::to_string(max_density_ratio) + ": accepted 1 < max (finite)");
  if (!(max_energy_growth > 0.0 && std::isfinite(max_energy_growth)))
    fail("max_energy_growth = " + std::to_string(max_energy_growth) + ": accepted > 0 (finite)");
  if (!(max_unpaid_work > 0.0 && std::isfinite(max_unpaid_work)))
    fail("max_unpaid_work = " + std::to_string(max_unpaid_work) + ": accepted > 0 (finite)");
  if (!(min_time_step_ratio > 0.0 && min_time_step_ratio < 1.0))
    fail("min_time_step_ratio = " + std::to_string(min_time_step_ratio) + ": accepted 0 < ratio < 1");
  if (!(max_penetration_ratio > 0.0 && std::isfinite(max_penetration_ratio)))
    fail("max_penetration_ratio = " + std::to_string(max_penetration_ratio) + ": accepted > 0 (finite)");
  if (energy_interval < 1) fail("energy_interval = " + std::to_string(energy_interval) + ": accepted >= 1");
}

std::string StabilityViolation::message() const {
  std::ostringstream m;
  m.precision(6);
  m << "diverging at step " << step << ", t = " << time << " s: " << quantity;
  if (!quantity.starts_with("non-finite")) m << " " << value;
  if (quantity.starts_with("non-finite")) m << " (a value overflowed: an input far outside physics, or an instability)";
  else if (quantity == "density ratio") m << " outside the accepted range (bound " << bound << ")";
  else if (quantity == "time step") m << " of the first step's, below the bound " << bound;
  else m << " above the bound " << bound;
  if (particle >= 0) m << ", particle " << particle << " at (" << position.transpose() << ") m";
  if (quantity == "energy growth") m << " (of the initial energy plus the work of gravity: some force is creating energy)";
  if (quantity == "penetration") m << " (of dx, inside an impactor)";
  if (quantity == "unpaid work")
    m << " (of the initial energy plus the work of gravity: plastic work and stored energy that the deviatoric "
         "work did not pay for; the particle is the one with the largest deficit)";
  if (!cause.empty()) m << "; set by " << cause;
  return m.str();
}

template <int D>
StabilityMonitor<D>::StabilityMonitor(const World<D>& world, StabilityLimits limits)
    : limits_(limits),
      rho0_(world.target().model().material.elastic.density),
      dx_(world.target().model().numerics.particle_spacing) {
  limits_.validate();
  // Half the lattice sites within the support 2h of a particle in the bulk: pi (2h/dx)^2 in 2D,
  // 4/3 pi (2h/dx)^3 in 3D (21 and 74 at h/dx = 1.3).
  const double reach = 2.0 * world.target().model().numerics.smoothing_ratio;
  const double full = D == 2 ? std::numbers::pi * reach * reach : 4.0 / 3.0 * std::numbers::pi * reach * reach * reach;
  min_neighbours_ = static_cast<std::size_t>(0.5 * full);
}

template <int D>
std::optional<StabilityViolation> StabilityMonitor<D>::check(const World<D>& world) {
  const auto& p = world.target().particles();
  StabilityViolation v;
  v.step = world.steps();
  v.time = world.time();
  ++extremes_.steps_checked;

  // Rigid state: the time-step estimate sees only the particles, so a non-finite impactor (an
  // absurd density or inertia overflowing the rigid engine) is caught here, before it reaches a
  // summary.
  for (std::size_t k = 0; k < world.impactor_count(); ++k) {
    const rigid::Pose pose = world.pose(k);
    const std::pair<const char*, bool> state[] = {
        {"position", pose.position.allFinite()},
        {"orientation", pose.orientation.coeffs().allFinite()},
        {"velocity", world.linear_velocity(k).allFinite()},
        {"angular velocity", world.angular_velocity(k).allFinite()}};
    for (const auto& [what, finite] : state)
      if (!finite) {
        v.quantity = "non-finite " + std::string(what) + " of impactor " + std::to_string(k) + " (" +
                     world.impactor(k).name + ")";
        v.value = std::numeric_limits<double>::quiet_NaN();
        return v;
      }
  }

  // Density: the particle furthest outside [min, max]. Only particles with a well-filled kernel
  // support are judged: a lone particle thrown off (ejecta, a lip's tip) has no continuum density,
  // and MLS or a kernel sum gives it a small one that means nothing.
  const std::size_t n = p.size();
  const auto& grid = world.target().grid();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::size_t i_lo = n, i_hi = n;
#pragma omp parallel
  {
    double t_lo = lo, t_hi = hi;
    std::size_t t_ilo = n, t_ihi = n;
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      if (p.motion[i] != sph::Motion::free || p.failed(i) || grid.neighbours(i).size() < min_neighbours_) continue;
      const double r = p.density[i] / rho0_;
      if (r < t_lo) t_lo = r, t_ilo = i;
      if (r > t_hi) t_hi = r, t_ihi = i;
    }
#pragma omp critical
    {
      if (t_lo < lo || (t_lo == lo && t_ilo < i_lo)) lo = t_lo, i_lo = t_ilo;
      if (t_hi > hi || (t_hi == hi && t_ihi < i_hi)) hi = t_hi, i_hi = t_ihi;
    }
  }
  auto at_particle = [&](std::size_t i) {
    v.particle = static_cast<long>(p.id[i]);
    v.position = to3<D>(p.position[i]);
  };
  if (i_lo < n) extremes_.min_density_ratio = std::min(extremes_.min_density_ratio, lo);
  if (i_hi < n) extremes_.max_density_ratio = std::max(extremes_.max_density_ratio, hi);
  if (i_lo < n && lo < limits_.min_density_ratio) {
    v.quantity = "density ratio", v.value = lo, v.bound = limits_.min_density_ratio;
    at_particle(i_lo);
    return v;
  }
  if (i_hi < n && hi > limits_.max_density_ratio) {
    v.quantity = "density ratio", v.value = hi, v.bound = limits_.max_density_ratio;
    at_particle(i_hi);
    return v;
  }

  // Time step: relative to the first step this monitor saw.
  const double dt = world.last_time_step();
  if (first_dt_ == 0.0) first_dt_ = dt;
  if (first_dt_ > 0.0) {
    const double ratio = dt / first_dt_;
    extremes_.min_time_step_ratio = std::min(extremes_.min_time_step_ratio, ratio);
    if (ratio < limits_.min_time_step_ratio) {
      v.quantity = "time step", v.value = ratio, v.bound = limits_.min_time_step_ratio;
      v.cause = world.time_step_limit();
      return v;
    }
  }

  // Penetration: the deepest particle inside any impactor at the last contact evaluation.
  const auto& contact = world.contact();
  const double depth = contact.deepest_penetration() / dx_;
  extremes_.max_penetration_ratio = std::max(extremes_.max_penetration_ratio, depth);
  if (depth > limits_.max_penetration_ratio) {
    v.quantity = "penetration", v.value = depth, v.bound = limits_.max_penetration_ratio;
    const sph::Index id = contact.deepest_particle();
    for (std::size_t i = 0; i < n; ++i)
      if (p.id[i] == id) at_particle(i);
    return v;
  }

  // Energy: the budget sums every particle, so only every energy_interval steps.
  if (world.steps() % limits_.energy_interval == 0) {
    const EnergyBudget e = world.energy();
    if (!std::isfinite(e.mechanical()) || !std::isfinite(e.initial_total)) {
      v.quantity = "non-finite energy", v.value = e.mechanical();
      return v;
    }
    // The energy that legitimately entered: the initial energy and what gravity has done. (Not the
    // current energy: growth would then enlarge its own yardstick.)
    const double scale = e.initial_total + std::max(0.0, e.gravity_work);
    if (scale > 0.0) {
      // What the rigid collisions dissipated counts as spent: otherwise it could hide energy created
      // elsewhere (and energy they created shows as a negative loss, and grows this).
      // The artificial stress booked apart counts as in e would (its line holds what e would have taken).
      const double created = e.mechanical() + e.artificial_stress_apart_here() + e.contact_spring + e.collision_loss -
                             e.initial_total - e.gravity_work;
      const double growth = created / scale;
      extremes_.max_energy_growth = std::max(extremes_.max_energy_growth, growth);
      if (growth > limits_.max_energy_growth) {
        v.quantity = "energy growth", v.value = growth, v.bound = limits_.max_energy_growth;
        return v;
      }
      const double unpaid = std::max(0.0, -e.target.constitutive_residual()) / scale;
      extremes_.max_unpaid_work = std::max(extremes_.max_unpaid_work, unpaid);
      if (unpaid > limits_.max_unpaid_work) {
        v.quantity = "unpaid work", v.value = unpaid, v.bound = limits_.max_unpaid_work;
        // The particle whose booked deviatoric work falls furthest short of what it holds and dissipated.
        const double G = world.target().model().material.elastic.shear_modulus();
        double worst = 0.0;
        std::size_t at = n;
        for (std::size_t i = 0; i < n && !p.deviatoric_work.empty(); ++i) {
          const double held = sph::stored_deviatoric_energy(p, i, G) + (p.plastic_work.empty() ? 0.0 : p.plastic_work[i]) +
                              (p.fracture_energy.empty() ? 0.0 : p.fracture_energy[i]);
          const double deficit = p.mass[i] * (held - p.deviatoric_work[i]);
          if (deficit > worst) worst = deficit, at = i;
        }
        if (at < n) at_particle(at);
        return v;
      }
    }
  }
  return std::nullopt;
}

template <int D>
void StabilityMonitor<D>::enforce(const World<D>& world) {
  if (const auto v = check(world)) throw std::runtime_error(v->message());
}

template class StabilityMonitor<2>;
template class StabilityMonitor<3>;

}  // namespace grit::coupling
