#pragma once
// summary.json: what a run measured, for people and for `grit compare` (method.md section 7).
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "cli/scene/scene.hpp"
#include "coupling/world.hpp"
#include "sph/erosion.hpp"
#include "sph/target_extent.hpp"

namespace grit::cli {

struct ImpactorSummary {
  std::string name;
  Eigen::Vector3d initial_velocity, rebound_velocity, angular_velocity;  // m/s, m/s, rad/s
  double rebound_speed = 0.0;      // m/s
  double rebound_angle_deg = 0.0;  // from the surface (+x), counter-clockwise: > 90 means backwards
  double restitution = 0.0;        // |V_r| / |V|
  double kinetic_energy = 0.0;     // J (J/m in 2D), translational plus rotational, at the end
  // The scene's inputs, as given (NaN when the scene used the other form: pose and velocity).
  double speed = 0.0, impact_angle_deg = 0.0, theta_deg = 0.0;  // m/s, deg, deg
  double mass = 0.0;  // kg (kg/m in 2D); infinite for a fixed impactor
  bool fixed = false;
  std::string shape_file;
};

// The totals of a sequence (a scene with [sequence], docs/campaigns.md). The rest of its summary
// describes the sequence as a whole: eroded_mass and eroded_particles are cumulative, crater is
// the surface after the last impact, impactors the last impact's, steps and simulated_time sums.
struct SequenceTotals {
  std::size_t impacts_planned = 0, impacts_done = 0;
  double initial_target_mass = 0.0, target_mass = 0.0;  // kg (kg/m in 2D): target_mass + eroded = initial
  std::size_t initial_particles = 0, target_particles = 0;
  double eroded_mass = 0.0;  // over the impacts done (and, when it stopped inside one, what that one detached so far)
  std::size_t eroded_particles = 0;
  double plastic_work = 0.0;  // J (J/m in 2D), dissipated over the impacts
};

struct Summary {
  std::string scene, scene_hash, title, rigid_backend, end_reason, failure;
  int dimension = 2;
  std::vector<std::string> active_effects;
  std::string material;
  double resolution = 0.0;  // target particle spacing dx, m
  std::vector<std::string> overrides;  // the --set strings, in order
  std::size_t particles = 0;
  long steps = 0;
  long resting_steps = 0;  // of steps: the target at rest before its first contact, no SPH work
  double simulated_time = 0.0, wall_time = 0.0;
  std::vector<ImpactorSummary> impactors;
  // What applies to the scene (printed and written only then): the crater and the erosion where a
  // moving impactor hits the target; the target's extent (length, foot) where the target moves
  // (a rod on a wall, colliding bodies).
  bool target_hit = true, target_moves = false;
  sph::CraterProfile crater;
  double eroded_mass = 0.0;
  std::size_t eroded_particles = 0;
  // The attached target's outline (its end face: the one the target moves towards, or the top
  // face of a target at rest), and the motion of each body (the bodies form only).
  sph::TargetExtent extent;
  std::vector<sph::BodyMotion> bodies;
  coupling::EnergyBudget energy;
  std::optional<sph::CoolestParticle> coolest;  // over the run (sph::Target::coolest); none in older files
  std::vector<std::pair<std::string, double>> stage_seconds;
  std::optional<SequenceTotals> sequence;
};

// Particle-steps per second of the steps that stepped the target (a resting step does no SPH work).
inline double particle_steps_per_second(const Summary& s) {
  return s.wall_time > 0 ? static_cast<double>(s.particles) * static_cast<double>(s.steps - s.resting_steps) / s.wall_time
                         : 0.0;
}

template <int D>
Summary summarise(const scene::Scene& sc, const coupling::World<D>& world,
                  const std::vector<Eigen::Vector3d>& initial_velocity, const sph::Erosion& erosion,
                  const sph::CraterProfile& crater, double wall_time, const std::string& end_reason,
                  const std::string& failure);

void write_summary(const std::filesystem::path& path, const Summary& s);
// The summary as write_summary wrote it (numbers bit-identical; null reads as NaN). Throws
// output::OutputError naming the file and the missing or malformed member.
Summary read_summary(const std::filesystem::path& path);
// The same from the text of a summary.json; `origin` names it in messages.
Summary parse_summary(std::string_view json, const std::string& origin);
void print_summary(std::ostream& out, const Summary& s);

}  // namespace grit::cli
