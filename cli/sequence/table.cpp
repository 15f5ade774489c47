#include "cli/sequence/table.hpp"

#include "cli/end_reason.hpp"

#include <functional>
#include <limits>
#include <stdexcept>

namespace grit::cli {

namespace {

using output::TableColumn;

}  // namespace

std::vector<TableColumn> sequence_columns(const std::vector<SequenceRow>& rows, int dimension) {
  std::vector<TableColumn> columns;
  const std::string mass = dimension == 2 ? "kg/m" : "kg";
  const std::string energy = dimension == 2 ? "J/m" : "J";
  auto real = [&](std::string name, std::string unit, std::string description,
                  const std::function<double(const SequenceRow&)>& get) {
    std::vector<double> values;
    for (const SequenceRow& r : rows) values.push_back(get(r));
    columns.push_back({std::move(name), std::move(unit), std::move(description), std::move(values)});
  };
  auto integer = [&](std::string name, std::string description, const std::function<std::int64_t(const SequenceRow&)>& get) {
    std::vector<std::int64_t> values;
    for (const SequenceRow& r : rows) values.push_back(get(r));
    columns.push_back({std::move(name), "1", std::move(description), std::move(values)});
  };
  integer("impact", "impact number, from 1", [](const SequenceRow& r) { return r.impact; });
  real("x", "m", "x of the impactor's centre of mass at launch", [](const SequenceRow& r) { return r.x; });
  if (dimension == 3) real("z", "m", "z of the impactor's centre of mass at launch", [](const SequenceRow& r) { return r.z; });
  if (dimension == 2) {
    real("theta_deg", "deg", "orientation: counter-clockwise about z from the shape file's pose",
         [](const SequenceRow& r) { return r.theta_deg; });
  } else {
    const char* parts[] = {"w", "x", "y", "z"};
    for (int c = 0; c < 4; ++c)
      real(std::string("orientation_") + parts[c], "1", std::string("orientation quaternion, component ") + parts[c],
           [c](const SequenceRow& r) { return r.orientation[static_cast<std::size_t>(c)]; });
  }
  real("speed", "m/s", "impact speed (NaN: the scene gives the velocity vector)", [](const SequenceRow& r) { return r.speed; });
  real("impact_angle_deg", "deg", "impact angle from the surface", [](const SequenceRow& r) { return r.impact_angle_deg; });
  real("launch_y", "m", "y of the centre of mass at launch: gap above the deformed surface under the impactor",
       [](const SequenceRow& r) { return r.launch_y; });
  real("surface_y", "m", "highest particle top under the impactor's footprint at launch",
       [](const SequenceRow& r) { return r.surface_y; });
  const char* axes = "xyz";
  for (int c = 0; c < 3; ++c)
    real(std::string("rebound_v") + axes[c], "m/s", std::string("rebound velocity ") + axes[c] + " (world frame, y up)",
         [c](const SequenceRow& r) { return r.rebound_velocity[static_cast<std::size_t>(c)]; });
  real("rebound_speed", "m/s", "rebound speed", [](const SequenceRow& r) { return r.rebound_speed; });
  real("rebound_angle_deg", "deg", "rebound angle from +x, counter-clockwise (> 90: backwards)",
       [](const SequenceRow& r) { return r.rebound_angle_deg; });
  for (int c = 0; c < 3; ++c)
    real(std::string("omega_") + axes[c], "rad/s",
         std::string("angular velocity ") + axes[c] + (c == 2 ? " at the end (< 0: forward rotation)" : " at the end"),
         [c](const SequenceRow& r) { return r.angular_velocity[static_cast<std::size_t>(c)]; });
  real("restitution", "1", "|rebound velocity| / |launch velocity|", [](const SequenceRow& r) { return r.restitution; });
  real("crater_depth", "m", "deepest point below the original surface after this impact",
       [](const SequenceRow& r) { return r.crater_depth; });
  real("crater_length", "m", "extent along x of the surface more than a quarter bin below the original",
       [](const SequenceRow& r) { return r.crater_length; });
  real("crater_lip_height", "m", "highest point above the original surface", [](const SequenceRow& r) { return r.crater_lip_height; });
  real("crater_area", "m^2", "cross-section below the original surface (the deepest section in 3D)",
       [](const SequenceRow& r) { return r.crater_area; });
  real("eroded_mass", mass, "mass detached from the bulk in this impact (then removed)",
       [](const SequenceRow& r) { return r.eroded_mass; });
  integer("eroded_particles", "particles detached in this impact", [](const SequenceRow& r) { return r.eroded_particles; });
  real("cumulative_eroded_mass", mass, "mass detached in impacts 1 to this one",
       [](const SequenceRow& r) { return r.cumulative_eroded_mass; });
  integer("cumulative_eroded_particles", "particles detached in impacts 1 to this one",
          [](const SequenceRow& r) { return r.cumulative_eroded_particles; });
  real("target_mass", mass, "target mass left after this impact", [](const SequenceRow& r) { return r.target_mass; });
  integer("target_particles", "target particles left after this impact", [](const SequenceRow& r) { return r.target_particles; });
  real("plastic_work", energy, "plastic work dissipated in this impact", [](const SequenceRow& r) { return r.plastic_work; });
  real("max_plastic_strain", "1", "largest equivalent plastic strain in the target after this impact",
       [](const SequenceRow& r) { return r.max_plastic_strain; });
  real("lowest_specific_internal_energy", "J/kg",
       "lowest specific internal energy of any particle in this impact (below zero: unphysical, docs/energy.md 2b)",
       [](const SequenceRow& r) { return r.lowest_specific_internal_energy; });
  integer("coolest_particle", "id of the particle that had it", [](const SequenceRow& r) { return r.coolest_particle; });
  real("coolest_time", "s", "when, on the sequence's clock", [](const SequenceRow& r) { return r.coolest_time; });
  std::vector<std::string> reasons;
  for (const SequenceRow& r : rows) reasons.emplace_back(name_of(end_reason_of_code(r.end_code)));
  columns.push_back({"end_reason", "", "why the impact ended: end.time, end.after_contact, end.max_time or error", reasons});
  integer("steps", "time steps of this impact", [](const SequenceRow& r) { return r.steps; });
  real("simulated_time", "s", "simulated time of this impact, from its launch", [](const SequenceRow& r) { return r.simulated_time; });
  real("end_time", "s", "time at its end on the sequence's clock (result.h5)", [](const SequenceRow& r) { return r.end_time; });
  real("wall_time", "s", "wall-clock time spent stepping this impact, across its restarts",
       [](const SequenceRow& r) { return r.wall_time; });
  return columns;
}

void write_sequence_table(const std::filesystem::path& directory, const std::vector<SequenceRow>& rows,
                          const SurfaceProfiles& profiles, int dimension,
                          const std::vector<output::TableAttribute>& attributes) {
  const auto columns = sequence_columns(rows, dimension);
  output::write_table_csv(directory / "sequence.csv", columns, true);
  const std::size_t bins = profiles.rows.empty() ? 0 : profiles.rows.front().size();
  output::TableArray x{"profiles/x", "m", "centre of each bin", bins, 0, {}};
  for (std::size_t j = 0; j < bins; ++j)
    x.values.push_back(profiles.x_min + (static_cast<double>(j) + 0.5) * profiles.bin_width);
  output::TableArray surface{"profiles/surface", "m",
                             "top of the attached target per x bin (3D: the lowest over z), row 0 before the first "
                             "impact, row k after impact k; NaN: no particle",
                             profiles.rows.size(), bins, {}};
  for (const auto& row : profiles.rows) surface.values.insert(surface.values.end(), row.begin(), row.end());
  std::vector<output::TableAttribute> all = attributes;
  all.emplace_back("original_surface_m", profiles.original_surface);
  all.emplace_back("profile_bin_width_m", profiles.bin_width);
  const output::TableArray arrays[] = {std::move(x), std::move(surface)};
  output::write_table_hdf5(directory / "sequence.h5", columns, all, arrays);
}

}  // namespace grit::cli
