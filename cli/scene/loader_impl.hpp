#pragma once
// The scene loader (load_scene), private to cli/scene/loader*.cpp: one Loader reads a checked TOML tree
// into a Scene, section by section; each section's reader lives in its own file (loader.cpp: the
// order of the steps, effects, presets and the hash; loader_numerics.cpp: numerics, contact,
// stability, rigid, collisions, end, output, gravity; loader_target.cpp: the target, its box, bodies
// and material; loader_impactors.cpp: the impactors; loader_sequence.cpp: [sequence]).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <random>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "bytes/fnv1a.hpp"
#include "cli/scene/presets.hpp"
#include "cli/scene/scene.hpp"
#include "cli/scene/toml_detail.hpp"
#include "cli/scene/uniform_draw.hpp"
#include "rigid/containment.hpp"
#include "rigid/convex_hull.hpp"
#include "rigid/shape_error.hpp"
#include "rigid/shape_files.hpp"
#include "sph/kernel.hpp"

namespace grit::scene::loader_detail {

using namespace detail;
namespace fs = std::filesystem;
inline constexpr double pi = 3.14159265358979323846;
inline constexpr double standard_gravity = 9.81;  // m/s^2, the default of effect gravity

// Helpers (loader.cpp).
std::string not_a_file(const fs::path& path);
bool read_bytes(const fs::path& path, std::string& bytes);
std::string number_text(double x);
std::string vector_text(const Eigen::Vector3d& v, int dimension);
bool is_bare_word(std::string_view s);
std::string trim(std::string_view s);
void merge_indexed(toml::array& into, toml::table& overlay, const std::string& path, const std::string& origin);
void merge(toml::table& into, toml::table& overlay, const std::string& path, const std::string& origin);
void apply_override(toml::table& root, const std::string& text);
std::string canonical_effect(const std::string& name);
std::vector<Eigen::Vector3d> rotated_vertices(const ImpactorSpec& imp);  // loader_impactors.cpp

class Loader {
 public:
  Loader(const fs::path& file, toml::table& root);
  Scene load(std::span<const std::string> overrides);
 private:
  Section section(std::string_view name) const;
  void problem(const toml::node* node, const std::string& message) { problems_.add(node, display_, message); }
  void warn(const std::string& location, const std::string& message) {
    scene_.warnings.push_back(location + ": " + message);
  }
  // Keys of an effect that is not listed do nothing: say so.
  void warn_inactive_keys(const Section& s, std::string_view prefix);
  void read_effects();
  // numerics.preset fills the keys the scene leaves out (explicit keys win), before anything reads
  // them; keys of an effect the scene does not list are left alone (no spurious warning).
  void apply_preset();
  void read_numerics();
  void read_contact();
  void read_stability();
  void read_rigid();
  // Whether two impactors can meet: two or more, at least one moving (two walls cannot).
  bool impactors_can_meet() const;
  // rigid.collisions: given, or on exactly when impactors can meet (docs/decisions.md).
  void read_collisions();
  void read_end();
  void read_output();
  void read_gravity();
  void read_target();
  // The box form: [lower, upper] on a lattice anchored at lower, with clamped faces.
  void read_box(const Section& t);
  // The bodies form: [[target.body]] tables on the lattice anchored at the origin.
  void read_bodies(const Section& t);
  void read_material(const Section& t);
  void read_impactors();
  // read_impactors' steps, per [[impactor]] (loader_impactors.cpp).
  void read_impactor_mass(const Section& s, const toml::node* node, ImpactorSpec& imp);
  bool read_impactor_shape(const Section& s, ImpactorSpec& imp);
  void read_impactor_orientation(const Section& s, ImpactorSpec& imp);
  void place_impactor(const Section& s, const toml::node* node, std::size_t i, ImpactorSpec& imp, double lowest);
  void read_impactor_velocity(const Section& s, const toml::node* node, std::size_t i, ImpactorSpec& imp);
  bool starts_outside_the_target(const Section& s, const toml::node* node, std::size_t i, const ImpactorSpec& imp,
                                 const std::vector<Eigen::Vector3d>& rotated);
  void warn_if_unreachable(const toml::node* node, const std::string& name, const ImpactorSpec& imp, double lowest);
  // Impactors may not overlap at t = 0: the rigid engine would push them apart with energy from
  // nowhere (two at one place flew as one body of double mass; half-overlapping ones left faster
  // than they came). Their depth is that of their convex hulls, the solids the engines collide.
  void refuse_overlapping_impactors();
  // [sequence]: the plan of the impacts, drawn values drawn here (so `grit check` and the run see the
  // same impacts), each checked against the target's extent.
  void read_sequence();
  // The first lattice particle of the target that lies inside the impactor at its initial pose, if
  // any; only the lattice sites in the impactor's bounding box (and the target's) are tested.
  std::optional<Eigen::Vector3d> particle_inside(const ImpactorSpec& imp,
                                                 const std::vector<Eigen::Vector3d>& rotated) const;
  // The effective tree: every default filled in, computed values added, the material resolved.
  void fill_defaults(toml::table& table, const std::string& prefix);
  static toml::array vector_array(const Eigen::Vector3d& v, int n);
  void normalise_and_hash();
  fs::path file_;
  std::string display_;
  fs::path folder_;
  toml::table& root_;
  int dimension_ = 0;
  Problems problems_;
  std::vector<const toml::node*> impactor_nodes_;  // the [[impactor]] table of each scene_.impactors entry
  Scene scene_;
  // numerics.smoothing_reach_exponent and its reference spacing (read_numerics), applied to h / dx
  // once the target's spacing is known (read_target: apply_smoothing_reach).
  double reach_exponent_ = 0.0;
  std::optional<double> reference_spacing_;
  const toml::node* reach_node_ = nullptr;
  void apply_smoothing_reach(const toml::node* resolution_node);
  MaterialsFile materials_;
  toml::table material_table_;
};

}  // namespace grit::scene::loader_detail
