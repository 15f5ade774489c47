#pragma once
// What `grit compare` needs of a run, read from its summary.json by cli::read_summary (docs/output.md section 7):
// the case parameters (shape, material, per impactor speed, impact angle, theta) and the measured
// quantities. Values written as null (NaN in the run) read as NaN.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace grit::compare {

struct ImpactorRecord {
  std::string name, shape;  // shape: the file as the scene gave it
  double speed = 0.0, impact_angle_deg = 0.0, theta_deg = 0.0;  // NaN when the scene gave a pose and velocity
  double omega_z = 0.0;            // rad/s
  double rebound_angle_deg = 0.0;  // deg
  double restitution = 0.0;        // 1
  double rebound_speed = 0.0;      // m/s
};

struct RunRecord {
  std::filesystem::path file;  // the summary.json read
  std::string label;           // the run folder as given on the command line (or the file)
  std::string scene, title, material, end_reason;
  int dimension = 2;
  double resolution = 0.0;  // m
  std::vector<ImpactorRecord> impactors;
  double crater_depth = 0.0, crater_length = 0.0, lip_height = 0.0;  // m
  double eroded_mass = 0.0;                                          // kg (3D) or kg/m (2D)
};

// path: a run folder (its summary.json is read) or a summary file. Throws CompareError naming the
// file and the key ("impactors[0].speed: expected a number or null, found a string").
RunRecord read_run_summary(const std::filesystem::path& path);

}  // namespace grit::compare
