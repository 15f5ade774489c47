#pragma once
// The divergence detector: after each step it checks that the coupled world is still a physical
// state, and names the first thing that is not (step, time, particle, quantity, value, bound).
// Non-finite particle values are caught earlier, by the time-step estimate (sph/time_step.hpp);
// this catches a non-finite impactor state or energy (which that estimate never sees) and the
// slower ways a run goes wrong while staying finite (docs/stability.md):
//   density ratio    rho/rho0 of every free, intact particle with a well-filled kernel support
//                    (half the bulk's neighbours or more) within [min, max]: a metal under impact
//                    pressures of a few GPa compresses by a few per cent, so leaving [0.5, 2] means
//                    particles have interpenetrated or torn apart without the damage model;
//   energy growth    total energy (kinetic, internal, stored in contact springs, plus what rigid
//                    collisions dissipated) may not rise above its initial value plus the work of
//                    gravity by more than a fraction of that sum: every other term only dissipates;
//   unpaid work      the deviatoric work the energy equation booked pays for the plastic work, the
//                    stored elastic energy and the energy released at failure, up to a fraction of
//                    the initial energy plus the work of gravity (sph/energy_ledger.hpp): a deficit
//                    is plastic work no energy paid for, a thermodynamically inconsistent scheme;
//   time step        dt at least a fraction of the first step's: a collapsing dt is the symptom of
//                    an accelerating instability long before it overflows;
//   penetration      no particle deeper inside an impactor than a fraction of dx.
// It also keeps the extremes seen, for tests and summaries.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "coupling/world.hpp"

namespace grit::coupling {

struct StabilityLimits {
  double min_density_ratio = 0.5;
  double max_density_ratio = 2.0;
  double max_energy_growth = 0.05;     // of the initial energy plus the work of gravity
  double max_unpaid_work = 0.02;       // of the same
  double min_time_step_ratio = 1e-3;   // of the first step's dt
  double max_penetration_ratio = 1.0;  // of dx
  long energy_interval = 10;           // steps between energy checks (each sums every particle)

  void validate() const;  // std::invalid_argument naming the limit and its accepted range
};

struct StabilityViolation {
  std::string quantity;  // "density ratio", "energy growth", "unpaid work", "time step", "penetration",
                         // "non-finite ..." (an impactor's state, the energy)
  long step = 0;
  double time = 0.0;           // s
  long particle = -1;          // particle id, -1 when the quantity is global
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // of the particle, m
  double value = 0.0, bound = 0.0;
  std::string cause;  // what set the quantity, where known (the time step's limit)
  std::string message() const;  // one line: what, where, when, against which bound
};

// The extremes seen so far (ratios as defined above).
struct StabilityExtremes {
  double min_density_ratio = 1.0, max_density_ratio = 1.0;
  double max_energy_growth = 0.0;
  double max_unpaid_work = 0.0;
  double min_time_step_ratio = 1.0;
  double max_penetration_ratio = 0.0;
  long steps_checked = 0;
};

template <int D>
class StabilityMonitor {
 public:
  StabilityMonitor(const World<D>& world, StabilityLimits limits);

  // Checks the world after a step; the first violated limit, if any.
  std::optional<StabilityViolation> check(const World<D>& world);
  // check(), throwing std::runtime_error with the violation's message.
  void enforce(const World<D>& world);

  const StabilityExtremes& extremes() const { return extremes_; }
  const StabilityLimits& limits() const { return limits_; }

 private:
  StabilityLimits limits_;
  double rho0_, dx_;
  std::size_t min_neighbours_ = 0;  // density is judged only with at least this many neighbours
  double first_dt_ = 0.0;
  StabilityExtremes extremes_;
};

}  // namespace grit::coupling
