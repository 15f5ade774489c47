#include "cli/compare/run_summary.hpp"

#include "cli/compare/error.hpp"
#include "cli/output/error.hpp"
#include "cli/summary.hpp"

namespace grit::compare {

RunRecord read_run_summary(const std::filesystem::path& path) {
  RunRecord run;
  run.label = path.string();
  run.file = std::filesystem::is_directory(path) ? path / "summary.json" : path;
  if (!std::filesystem::exists(run.file))
    throw CompareError(run.file.string() + ": no such file (give a run folder holding summary.json, or the file)");
  cli::Summary s;
  try {
    s = cli::read_summary(run.file);  // the one summary reader: errors name the file and the key
  } catch (const output::OutputError& e) {
    throw CompareError(e.what());
  }
  run.scene = s.scene;
  run.title = s.title;
  run.material = s.material;
  run.end_reason = s.end_reason;
  run.dimension = s.dimension;
  run.resolution = s.resolution;
  for (const cli::ImpactorSummary& m : s.impactors) {
    ImpactorRecord r;
    r.name = m.name;
    r.shape = m.shape_file;
    r.speed = m.speed;
    r.impact_angle_deg = m.impact_angle_deg;
    r.theta_deg = m.theta_deg;
    r.omega_z = m.angular_velocity.z();
    r.rebound_angle_deg = m.rebound_angle_deg;
    r.restitution = m.restitution;
    r.rebound_speed = m.rebound_speed;
    run.impactors.push_back(std::move(r));
  }
  run.crater_depth = s.crater.depth;
  run.crater_length = s.crater.length;
  run.lip_height = s.crater.lip_height;
  run.eroded_mass = s.eroded_mass;
  return run;
}

}  // namespace grit::compare
