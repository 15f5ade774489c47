#include "cli/sweep/table.hpp"

#include <charconv>
#include <cmath>
#include <functional>
#include <limits>

#include "cli/scene/schema.hpp"

namespace grit::sweep {

namespace {

using output::TableColumn;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// A TOML number's value; nothing for strings, booleans, arrays.
bool toml_number(const std::string& text, double& value) {
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data() + (text.starts_with('+') ? 1 : 0), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

}  // namespace

std::string key_unit(const std::string& key) {
  // "impactor.0.speed" -> schema path "impactor[].speed"; "target.material.flow.A" -> "material.flow.A".
  std::string path;
  std::size_t start = 0;
  std::string previous;
  while (start <= key.size()) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const bool index = !part.empty() && std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (index && previous == "impactor") path += "[]";
    else path += (path.empty() ? "" : ".") + part;
    previous = part;
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (path.rfind("target.material.", 0) == 0) path = path.substr(std::string("target.").size());
  const scene::KeySpec* spec = scene::find_key(path);
  if (!spec || spec->unit.empty()) return "";
  return spec->unit == "-" ? "1" : spec->unit;
}

std::vector<TableColumn> sweep_columns(const Plan& plan, const std::vector<SweepRow>& rows) {
  std::vector<TableColumn> columns;

  std::vector<std::int64_t> run_ids, samples;
  for (const SweepRow& r : rows) {
    run_ids.push_back(static_cast<std::int64_t>(r.run));
    samples.push_back(static_cast<std::int64_t>(plan.runs.at(r.run).sample));
  }
  columns.push_back({"run", "1", "run id: the folder runs/NNNN and the entry of sweep_plan.toml", run_ids});
  if (plan.request.samples > 0)
    columns.push_back({"sample", "1", "index of the random sample at its grid point", samples});

  // The varied values: numbers when every planned value of the key is a TOML number (so the
  // column's type does not change as the sweep fills up), else texts: a string as it is, other
  // values (arrays, booleans) as TOML.
  for (std::size_t k = 0; k < plan.keys.size(); ++k) {
    bool numeric = true;
    double x = 0.0;
    for (const PlannedRun& run : plan.runs) numeric = numeric && toml_number(run.values[k], x);
    const std::string description = "varied scene key (--vary)";
    if (numeric) {
      std::vector<double> values;
      for (const SweepRow& r : rows) {
        toml_number(plan.runs.at(r.run).values[k], x);
        values.push_back(x);
      }
      columns.push_back({plan.keys[k], key_unit(plan.keys[k]), description, values});
    } else {
      std::vector<std::string> values;
      for (const SweepRow& r : rows) values.push_back(value_label(plan.runs.at(r.run).values[k]));
      columns.push_back({plan.keys[k], "", description, values});
    }
  }

  int dimension = plan.dimension;
  if (dimension == 0 && !rows.empty()) dimension = rows.front().summary.dimension;
  const std::string mass_unit = dimension == 2 ? "kg/m" : dimension == 3 ? "kg" : "kg (3D) or kg/m (2D)";
  auto real = [&](std::string name, std::string unit, std::string description, const std::function<double(const Summary&)>& get) {
    std::vector<double> values;
    for (const SweepRow& r : rows) values.push_back(get(r.summary));
    columns.push_back({std::move(name), std::move(unit), std::move(description), std::move(values)});
  };

  std::size_t impactors = 0;
  for (const SweepRow& r : rows) impactors = std::max(impactors, r.summary.impactors.size());
  for (std::size_t k = 0; k < impactors; ++k) {
    const std::string p = k == 0 ? "" : "impactor" + std::to_string(k) + "_";
    const std::string who = k == 0 ? "of the impactor" : "of impactor " + std::to_string(k);
    using Get = std::function<double(const ImpactorSummary&)>;
    auto of = [&](const Get& get) {
      return [k, get](const Summary& s) { return k < s.impactors.size() ? get(s.impactors[k]) : nan; };
    };
    const char* axes = "xyz";
    for (int c = 0; c < 3; ++c)
      real(p + "rebound_v" + axes[c], "m/s", std::string("rebound velocity ") + axes[c] + " " + who + " (world frame, y up)",
           of([c](const ImpactorSummary& m) { return m.rebound_velocity[c]; }));
    real(p + "rebound_speed", "m/s", "rebound speed " + who, of([](const ImpactorSummary& m) { return m.rebound_speed; }));
    real(p + "rebound_angle_deg", "deg", "rebound angle " + who + " from +x, counter-clockwise (> 90: backwards)",
         of([](const ImpactorSummary& m) { return m.rebound_angle_deg; }));
    for (int c = 0; c < 3; ++c)
      real(p + "omega_" + axes[c], "rad/s",
           std::string("angular velocity ") + axes[c] + " " + who + (c == 2 ? " (< 0: forward rotation)" : ""),
           of([c](const ImpactorSummary& m) { return m.angular_velocity[c]; }));
    real(p + "restitution", "1", "|rebound velocity| / |initial velocity| " + who,
         of([](const ImpactorSummary& m) { return m.restitution; }));
    real(p + "impactor_mass", mass_unit, "mass " + who, of([](const ImpactorSummary& m) { return m.mass; }));
  }
  real("crater_depth", "m", "deepest point below the original surface", [](const Summary& s) { return s.crater.depth; });
  real("crater_length", "m", "extent along x of the surface more than a quarter bin below the original",
       [](const Summary& s) { return s.crater.length; });
  real("crater_lip_height", "m", "highest point above the original surface", [](const Summary& s) { return s.crater.lip_height; });
  real("eroded_mass", mass_unit, "mass of the target particles detached from the bulk", [](const Summary& s) { return s.eroded_mass; });
  std::vector<std::int64_t> eroded_particles, steps;
  std::vector<std::string> end_reasons;
  for (const SweepRow& r : rows) {
    eroded_particles.push_back(static_cast<std::int64_t>(r.summary.eroded_particles));
    steps.push_back(r.summary.steps);
    end_reasons.push_back(r.summary.end_reason);
  }
  columns.push_back({"eroded_particles", "1", "target particles detached from the bulk", eroded_particles});
  real("erosion_per_impactor_mass", "1", "eroded_mass / total impactor mass (kg/kg)", [](const Summary& s) {
    double mass = 0.0;
    for (const ImpactorSummary& m : s.impactors) mass += m.mass;
    return mass > 0 ? s.eroded_mass / mass : nan;
  });
  real("lowest_specific_internal_energy", "J/kg",
       "lowest specific internal energy any particle had in the run (below zero: unphysical, docs/energy.md 2b)",
       [](const Summary& s) { return s.coolest ? s.coolest->specific_internal_energy : nan; });
  columns.push_back({"end_reason", "", "why the run ended: end.time, end.after_contact, end.max_time or error", end_reasons});
  columns.push_back({"steps", "1", "time steps taken", steps});
  real("simulated_time", "s", "simulated time at the end", [](const Summary& s) { return s.simulated_time; });
  real("wall_time", "s", "wall-clock time spent stepping the run, across its restarts",
       [](const Summary& s) { return s.wall_time; });
  return columns;
}

std::vector<output::TableAttribute> sweep_attributes(const Plan& plan, std::size_t rows) {
  return {
      {"format", std::string("grit-sweep")},
      {"format_version", std::int64_t{1}},
      {"grit_version", std::string(GRIT_VERSION)},
      {"scene", plan.request.scene},
      {"set", plan.request.set},
      {"vary", plan.request.vary},
      {"keys", plan.keys},
      {"samples", static_cast<std::int64_t>(plan.request.samples)},
      {"seed", static_cast<std::int64_t>(plan.request.seed)},
      {"runs_planned", static_cast<std::int64_t>(plan.runs.size())},
      {"runs_in_table", static_cast<std::int64_t>(rows)},
  };
}

void write_sweep_table(const std::filesystem::path& directory, const Plan& plan, const std::vector<SweepRow>& rows) {
  const auto columns = sweep_columns(plan, rows);
  output::write_table_csv(directory / "sweep.csv", columns);
  output::write_table_hdf5(directory / "sweep.h5", columns, sweep_attributes(plan, rows.size()));
}

}  // namespace grit::sweep
