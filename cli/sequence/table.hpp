#pragma once
// The table of a sequence, one row per ended impact: DIR/sequence.csv (units in the header) and
// DIR/sequence.h5 (the same columns with units, and the surface profile after each impact under
// /profiles). Columns and layout: docs/campaigns.md, Sequential impacts.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/output/table_file.hpp"

namespace grit::cli {

// One impact, as measured when it ended; checkpoints store it member by member (for_each_field).
struct SequenceRow {
  std::int64_t impact = 0;  // 1, 2, ...
  double x = 0.0, z = 0.0;  // m, the centre of mass at launch
  double theta_deg = 0.0;   // 2D orientation (NaN in 3D)
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};  // w, x, y, z
  double speed = 0.0, impact_angle_deg = 0.0;  // as launched (NaN: the velocity form)
  double launch_y = 0.0;   // m, the centre of mass's height at launch
  double surface_y = 0.0;  // m, the highest particle top under the footprint at launch
  std::array<double, 3> rebound_velocity{}, angular_velocity{};  // m/s, rad/s, at the end
  double rebound_speed = 0.0, rebound_angle_deg = 0.0, restitution = 0.0;
  double crater_depth = 0.0, crater_length = 0.0, crater_lip_height = 0.0, crater_area = 0.0;  // m, m, m, m^2
  double eroded_mass = 0.0;  // kg (kg/m in 2D), detached in this impact
  std::int64_t eroded_particles = 0;
  double cumulative_eroded_mass = 0.0;
  std::int64_t cumulative_eroded_particles = 0;
  double target_mass = 0.0;  // after the detached material is removed
  std::int64_t target_particles = 0;
  double plastic_work = 0.0;  // J (J/m in 2D), dissipated in this impact
  double max_plastic_strain = 0.0;
  // The coolest particle of this impact (sph::Target::coolest): its e (J/kg), id and the time on the
  // sequence's clock.
  double lowest_specific_internal_energy = 0.0;
  std::int64_t coolest_particle = 0;
  double coolest_time = 0.0;
  std::int32_t end_code = 0;  // the EndReason's index (cli/end_reason.hpp)
  std::int64_t steps = 0;
  double simulated_time = 0.0;  // s, of this impact
  double end_time = 0.0;        // s, on the sequence's clock
  double wall_time = 0.0;       // s

  template <class Row, class F>
  static void for_each_field(Row& r, F&& f) {
    f("impact", r.impact);
    f("x", r.x);
    f("z", r.z);
    f("theta_deg", r.theta_deg);
    f("orientation", r.orientation);
    f("speed", r.speed);
    f("impact_angle_deg", r.impact_angle_deg);
    f("launch_y", r.launch_y);
    f("surface_y", r.surface_y);
    f("rebound_velocity", r.rebound_velocity);
    f("angular_velocity", r.angular_velocity);
    f("rebound_speed", r.rebound_speed);
    f("rebound_angle_deg", r.rebound_angle_deg);
    f("restitution", r.restitution);
    f("crater_depth", r.crater_depth);
    f("crater_length", r.crater_length);
    f("crater_lip_height", r.crater_lip_height);
    f("crater_area", r.crater_area);
    f("eroded_mass", r.eroded_mass);
    f("eroded_particles", r.eroded_particles);
    f("cumulative_eroded_mass", r.cumulative_eroded_mass);
    f("cumulative_eroded_particles", r.cumulative_eroded_particles);
    f("target_mass", r.target_mass);
    f("target_particles", r.target_particles);
    f("plastic_work", r.plastic_work);
    f("max_plastic_strain", r.max_plastic_strain);
    f("lowest_specific_internal_energy", r.lowest_specific_internal_energy);
    f("coolest_particle", r.coolest_particle);
    f("coolest_time", r.coolest_time);
    f("end_code", r.end_code);
    f("steps", r.steps);
    f("simulated_time", r.simulated_time);
    f("end_time", r.end_time);
    f("wall_time", r.wall_time);
  }
};

// The sequence's own progress, which its checkpoints carry (member by member, for_each_field).
struct SequenceClock {
  std::int64_t impact = 0;    // the impact in progress, from 0; the impact count once complete
  double time = 0.0;          // s, the sequence's clock at that impact's launch
  std::int64_t steps = 0;     // steps of the impacts before it
  std::int64_t resting_steps = 0;  // of those, with the target at rest before contact
  double initial_mass = 0.0;  // kg (kg/m in 2D), of the undeformed target
  std::int64_t initial_particles = 0;
  double eroded_mass = 0.0;  // detached and removed in the impacts ended
  std::int64_t eroded_particles = 0;
  double plastic_work = 0.0;               // J (J/m), dissipated in the impacts ended
  double launch_y = 0.0, surface_y = 0.0;  // m, of the impact in progress (launch.hpp)
  double launch_plastic_work = 0.0;        // J (J/m), the target's sum m w_p at that launch

  template <class Clock, class F>
  static void for_each_field(Clock& c, F&& f) {
    f("impact", c.impact);
    f("time", c.time);
    f("steps", c.steps);
    f("resting_steps", c.resting_steps);
    f("initial_mass", c.initial_mass);
    f("initial_particles", c.initial_particles);
    f("eroded_mass", c.eroded_mass);
    f("eroded_particles", c.eroded_particles);
    f("plastic_work", c.plastic_work);
    f("launch_y", c.launch_y);
    f("surface_y", c.surface_y);
    f("launch_plastic_work", c.launch_plastic_work);
  }
};


// The surface after each impact on the bins of the undeformed target: row 0 before the first
// impact, row k after impact k; NaN where a bin holds no attached particle.
struct SurfaceProfiles {
  double x_min = 0.0, bin_width = 0.0;  // m: bin j spans x_min + [j, j + 1) bin_width
  double original_surface = 0.0;        // m
  std::vector<std::vector<double>> rows;
};

std::vector<output::TableColumn> sequence_columns(const std::vector<SequenceRow>& rows, int dimension);
// Writes DIR/sequence.csv and DIR/sequence.h5 (both atomically).
void write_sequence_table(const std::filesystem::path& directory, const std::vector<SequenceRow>& rows,
                          const SurfaceProfiles& profiles, int dimension,
                          const std::vector<output::TableAttribute>& attributes);

}  // namespace grit::cli
