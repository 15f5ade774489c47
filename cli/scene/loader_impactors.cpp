// The scene loader's readers of [[impactor]], step by step: mass, shape and units, orientation,
// placement, velocity, the start outside the target, reachability; and the overlap between impactors
// (cli/scene/loader_impl.hpp).
#include "cli/scene/loader_impl.hpp"

namespace grit::scene::loader_detail {

void Loader::read_impactors() {
  if (!root_.get("impactor")) {
    if (scene_.end.after_contact)
      problem(root_.get("end")->as_table()->get("after_contact"),
              "key 'end.after_contact' needs an impactor to be in contact with: a scene without [[impactor]] "
              "accepts end.time");
    return;
  }
  const toml::array& entries = *root_.get("impactor")->as_array();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const toml::node* node = entries.get(i);
    const std::string name = "impactor." + std::to_string(i);
    const Section s(node->as_table(), "impactor[]", name, node, display_);
    ImpactorSpec imp;
    imp.name = s.has("name") ? s.string("name") : "impactor " + std::to_string(i);
    read_impactor_mass(s, node, imp);
    if (!read_impactor_shape(s, imp)) continue;
    read_impactor_orientation(s, imp);
    const std::vector<Eigen::Vector3d> rotated = rotated_vertices(imp);
    double lowest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& v : rotated) lowest = std::min(lowest, v[1]);
    place_impactor(s, node, i, imp, lowest);
    read_impactor_velocity(s, node, i, imp);
    if (!problems_.empty()) continue;
    if (!starts_outside_the_target(s, node, i, imp, rotated)) continue;
    warn_if_unreachable(node, name, imp, lowest);
    if (scene_.contact.law == coupling::ContactLaw::kinematic && !imp.fixed)
      problem(node, "impactor '" + imp.name + "' moves, but key 'contact.law' = \"kinematic\" holds fixed "
                    "impactors only (a rigid wall, anvil or clamp): accepted fixed = true on every impactor, or "
                    "contact.law = \"penalty\"");
    scene_.impactors.push_back(std::move(imp));
    impactor_nodes_.push_back(node);
  }
  refuse_overlapping_impactors();
}

// fixed, or the density of a moving impactor.
void Loader::read_impactor_mass(const Section& s, const toml::node* node, ImpactorSpec& imp) {
  imp.fixed = s.boolean("fixed");
  if (imp.fixed) {
    // A wall: infinite mass, no motion. Keys that would give it mass or motion are errors.
    for (const char* key : {"density", "speed", "impact_angle_deg", "velocity", "angular_velocity"})
      if (s.has(key))
        problem(s.node(key), "key '" + s.name(key) + "' does not apply to a fixed impactor (" + s.name("fixed") +
                                 " = true: infinite mass, never moves): remove it, or set fixed = false");
  } else if (!s.has("density")) {
    problem(node, "missing key '" + s.name("density") + "' (float, kg/m^3): the density of a moving impactor "
                      "(only a fixed one, fixed = true, has none)");
  } else {
    imp.density = s.real("density");
  }

}

// The shape file, its length unit and the shape read from it; false (a problem said) if it cannot be used.
bool Loader::read_impactor_shape(const Section& s, ImpactorSpec& imp) {
  const int D = dimension_;
  const std::string shape_text = s.string("shape");
  imp.shape_file = (folder_ / shape_text).lexically_normal();
  std::string extension = imp.shape_file.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const int shape_dimension = extension == ".xy" ? 2 : (extension == ".obj" || extension == ".stl") ? 3 : 0;
  const std::string shape_key = "key '" + s.name("shape") + "' = \"" + shape_text + "\"";
  if (shape_dimension == 0) {
    problem(s.node("shape"), shape_key + ": unknown shape format '" + extension +
                                 "': accepted .xy (2D polygon), .obj or .stl (3D triangle mesh)");
    return false;
  }
  if (shape_dimension != D) {
    problem(s.node("shape"), shape_key + " is a " + std::to_string(shape_dimension) +
                                 "D shape, but target.dimension = " + std::to_string(D) + ": accepted " +
                                 (D == 2 ? ".xy polygons" : ".obj or .stl meshes"));
    return false;
  }
  if (const std::string why = not_a_file(imp.shape_file); !why.empty()) {
    problem(s.node("shape"), shape_key + ": " + why + " (" + imp.shape_file.string() +
                                 "; accepted a shape file, its path relative to the scene file's folder)");
    return false;
  }
  const toml::node* unit = s.node("length_unit");
  if (const auto* word = unit->as_string())
    imp.length_unit = word->get() == "m" ? 1.0 : word->get() == "mm" ? 1e-3 : 1e-6;
  else
    imp.length_unit = as_real(*unit);
  try {
    imp.shape = std::make_shared<const rigid::Shape>(rigid::read_shape_file(imp.shape_file, imp.length_unit));
  } catch (const rigid::ShapeError& error) {
    problem(s.node("shape"), shape_key + " is not a valid impactor: " + error.what());
    return false;
  } catch (const std::exception& error) {
    problem(s.node("shape"), shape_key + " cannot be read: " + error.what());
    return false;
  }

  return true;
}

// theta_deg (2D), or axis_angle or euler_zyx_deg (3D).
void Loader::read_impactor_orientation(const Section& s, ImpactorSpec& imp) {
  const int D = dimension_;
  if (D == 2) {
    imp.theta_deg = s.real("theta_deg");
    imp.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(*imp.theta_deg * pi / 180.0, Eigen::Vector3d::UnitZ()));
  } else if (s.has("axis_angle") && s.has("euler_zyx_deg")) {
    problem(s.node("euler_zyx_deg"), "keys '" + s.name("axis_angle") + "' and '" + s.name("euler_zyx_deg") +
                                         "' exclude each other: accepted one orientation");
  } else if (s.has("axis_angle")) {
    const std::vector<double> a = s.reals("axis_angle");
    const Eigen::Vector3d axis(a[0], a[1], a[2]);
    if (!(axis.norm() > 0)) {
      problem(s.node("axis_angle"), "key '" + s.name("axis_angle") + "' = " +
                                        format_value(*s.node("axis_angle")) +
                                        " has a zero axis: accepted [ax, ay, az, angle_deg] with a non-zero axis");
    } else {
      imp.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(a[3] * pi / 180.0, axis.normalized()));
    }
  } else if (s.has("euler_zyx_deg")) {
    const std::vector<double> e = s.reals("euler_zyx_deg");
    imp.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(e[0] * pi / 180.0, Eigen::Vector3d::UnitZ()) *
                                         Eigen::AngleAxisd(e[1] * pi / 180.0, Eigen::Vector3d::UnitY()) *
                                         Eigen::AngleAxisd(e[2] * pi / 180.0, Eigen::Vector3d::UnitX()));
  }
  imp.orientation.normalize();

}

// Body-frame vertices, rotated: for the gap and the overlap test.
std::vector<Eigen::Vector3d> rotated_vertices(const ImpactorSpec& imp) {
  std::vector<Eigen::Vector3d> rotated;
  for (const Eigen::Vector2d& v : imp.shape->polygon_vertices())
    rotated.push_back(imp.orientation * Eigen::Vector3d(v[0], v[1], 0.0));
  for (const Eigen::Vector3d& v : imp.shape->mesh_vertices()) rotated.push_back(imp.orientation * v);
  return rotated;
}

// Position: the centre of mass, or a gap above the centre of the top face (lowest: the rotated
// shape's lowest vertex below its centre of mass).
void Loader::place_impactor(const Section& s, const toml::node* node, std::size_t i, ImpactorSpec& imp, double lowest) {
  const int D = dimension_;
  const TargetSpec& target = scene_.target;
  if (s.has("position") && s.has("gap")) {
    problem(s.node("gap"), "keys '" + s.name("position") + "' and '" + s.name("gap") +
                               "' exclude each other: accepted one placement");
  } else if (s.has("position")) {
    const std::vector<double> p = s.reals("position");
    for (int d = 0; d < D; ++d) imp.position[d] = p[d];
  } else if (s.has("gap")) {
    imp.gap = s.real("gap");
    imp.position = 0.5 * (target.lower + target.upper);
    imp.position[1] = target.top() + *imp.gap - lowest;
  } else {
    problem(node, "[[impactor]] " + std::to_string(i) + " needs key '" + s.name("position") +
                      "' (centre of mass, m) or key '" + s.name("gap") + "' (m above the target's top face)");
  }

}

// Velocity: speed and impact angle, or the vector (none for a fixed impactor), and the spin.
void Loader::read_impactor_velocity(const Section& s, const toml::node* node, std::size_t i, ImpactorSpec& imp) {
  const int D = dimension_;
  if (imp.fixed) {
  } else if (s.has("velocity") && (s.has("speed") || s.has("impact_angle_deg"))) {
    problem(s.node("velocity"), "key '" + s.name("velocity") + "' excludes keys '" + s.name("speed") +
                                    "' and '" + s.name("impact_angle_deg") + "': accepted one form");
  } else if (s.has("velocity")) {
    const std::vector<double> v = s.reals("velocity");
    for (int d = 0; d < D; ++d) imp.velocity[d] = v[d];
  } else if (s.has("speed") != s.has("impact_angle_deg")) {
    const bool has_speed = s.has("speed");
    problem(s.node(has_speed ? "speed" : "impact_angle_deg"),
            "key '" + s.name(has_speed ? "speed" : "impact_angle_deg") + "' needs key '" +
                s.name(has_speed ? "impact_angle_deg" : "speed") + "'");
  } else if (s.has("speed")) {
    imp.speed = s.real("speed");
    imp.impact_angle_deg = s.real("impact_angle_deg");
    const double a = *imp.impact_angle_deg * pi / 180.0;
    imp.velocity = Eigen::Vector3d(*imp.speed * std::cos(a), -*imp.speed * std::sin(a), 0.0);
  } else {
    problem(node, "[[impactor]] " + std::to_string(i) + " needs keys '" + s.name("speed") + "' and '" +
                      s.name("impact_angle_deg") + "', or key '" + s.name("velocity") + "' (m/s)");
  }
  if (const toml::node* w = imp.fixed ? nullptr : s.node("angular_velocity")) {
    if (D == 2)
      imp.angular_velocity[2] = as_real(*w);
    else
      for (int d = 0; d < 3; ++d) imp.angular_velocity[d] = as_real(*w->as_array()->get(d));
    if (const double surface = imp.angular_velocity.norm() * imp.shape->bounding_radius(); !(surface <= kMaxSpeed))
      problem(w, "key '" + s.name("angular_velocity") + "' spins the impactor's surface at " + number_text(surface) +
                     " m/s (|omega| times its bounding radius " + number_text(imp.shape->bounding_radius()) +
                     " m): accepted at most " + number_text(kMaxSpeed) + " m/s");
  }
}

// The impactor must start outside the target: no vertex in the box, no particle in the shape.
bool Loader::starts_outside_the_target(const Section& s, const toml::node* node, std::size_t i,
                                       const ImpactorSpec& imp, const std::vector<Eigen::Vector3d>& rotated) {
  const int D = dimension_;
  const TargetSpec& target = scene_.target;
  std::optional<Eigen::Vector3d> inside;
  std::string what;
  for (const Eigen::Vector3d& v : rotated) {
    const Eigen::Vector3d x = imp.position + v;
    if (target.contains(x)) {
      inside = x, what = "its vertex at ";
      break;
    }
  }
  if (!inside) {
    inside = particle_inside(imp, rotated);
    what = "the target particle at ";
  }
  if (inside) {
    problem(node, "[[impactor]] " + std::to_string(i) + " overlaps the target at t = 0 (" + what +
                      vector_text(*inside, D) + " m is inside): accepted a start above the top face y = " +
                      number_text(target.top()) + " m, e.g. with key '" + s.name("gap") + "'");
    return false;
  }
  return true;
}

// Will it get there before the end? (A wall waits for the target.)
void Loader::warn_if_unreachable(const toml::node* node, const std::string& name, const ImpactorSpec& imp,
                                 double lowest) {
  const TargetSpec& target = scene_.target;
  const double bottom = imp.position[1] + lowest;
  const bool falls = scene_.gravity[1] < 0.0;
  if (imp.fixed) {
  } else if (bottom > target.top() && !(imp.velocity[1] < 0.0) && !falls)
    warn(detail::where(*node, display_), name + " does not move towards the target (velocity y >= 0)");
  else if (bottom > target.top() && imp.velocity[1] < 0.0 && scene_.end.max_time > 0.0 &&
           (bottom - target.top()) / -imp.velocity[1] > scene_.end.max_time)
    warn(detail::where(*node, display_),
         name + " reaches the target surface only after " +
             number_text((bottom - target.top()) / -imp.velocity[1]) + " s, later than the end at " +
             number_text(scene_.end.max_time) + " s");
}

// Impactors may not overlap at t = 0: the rigid engine would push them apart with energy from
// nowhere (two at one place flew as one body of double mass; half-overlapping ones left faster
// than they came). Their depth is that of their convex hulls, the solids the engines collide.
void Loader::refuse_overlapping_impactors() {
  const std::vector<ImpactorSpec>& imps = scene_.impactors;
  for (std::size_t a = 0; a < imps.size(); ++a)
    for (std::size_t b = a + 1; b < imps.size(); ++b) {
      const Eigen::Vector3d offset = imps[b].position - imps[a].position;
      const double ra = imps[a].shape->bounding_radius(), rb = imps[b].shape->bounding_radius();
      if (offset.norm() >= ra + rb) continue;
      const double depth = rigid::overlap_depth(rigid::collision_solid(*imps[a].shape).rotated(imps[a].orientation),
                                                rigid::collision_solid(*imps[b].shape).rotated(imps[b].orientation), offset);
      if (depth > 1e-9 * std::min(ra, rb))
        problem(impactor_nodes_[b], "[[impactor]] '" + imps[a].name + "' and [[impactor]] '" + imps[b].name +
                                        "' overlap at t = 0 by " + number_text(depth) +
                                        " m (the depth of their convex hulls): accepted impactors that start apart, "
                                        "e.g. with other keys 'position'");
    }
}

// The first lattice particle of the target that lies inside the impactor at its initial pose, if
// any; only the lattice sites in the impactor's bounding box (and the target's) are tested.
std::optional<Eigen::Vector3d> Loader::particle_inside(const ImpactorSpec& imp,
                                                     const std::vector<Eigen::Vector3d>& rotated) const {
  const TargetSpec& t = scene_.target;
  const int D = dimension_;
  const Eigen::Vector3d origin = t.lattice_origin();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Eigen::Vector3d& v : rotated) lo = lo.cwiseMin(imp.position + v), hi = hi.cwiseMax(imp.position + v);
  lo = lo.cwiseMax(t.lower), hi = hi.cwiseMin(t.upper);
  long first[3] = {0, 0, 0}, last[3] = {0, 0, 0};
  for (int d = 0; d < D; ++d) {
    // Clipped to the target first, so the site indices below stay small (an impactor 1e18 m
    // away once overflowed them into a loop without end).
    if (!(lo[d] <= hi[d])) return std::nullopt;
    first[d] = static_cast<long>(std::floor((lo[d] - origin[d]) / t.resolution - 0.5));
    last[d] = static_cast<long>(std::ceil((hi[d] - origin[d]) / t.resolution - 0.5));
    if (first[d] > last[d]) return std::nullopt;
  }
  const Eigen::Quaterniond to_body = imp.orientation.conjugate();
  const double tolerance = sph::site_tolerance_ratio * t.resolution;
  for (long k2 = first[2]; k2 <= last[2]; ++k2)
    for (long k1 = first[1]; k1 <= last[1]; ++k1)
      for (long k0 = first[0]; k0 <= last[0]; ++k0) {
        Eigen::Vector3d x = origin + t.resolution * Eigen::Vector3d(static_cast<double>(k0) + 0.5,
                                                                     static_cast<double>(k1) + 0.5,
                                                                     D == 3 ? static_cast<double>(k2) + 0.5 : 0.0);
        if (D == 2) x[2] = 0.0;
        bool site = true;
        if (t.bodies.empty()) {
          for (int d = 0; d < D; ++d) site = site && x[d] > t.lower[d] && x[d] < t.upper[d];
        } else {
          site = std::any_of(t.bodies.begin(), t.bodies.end(),
                             [&](const sph::TargetBody& b) { return b.contains(x, tolerance); });
        }
        if (!site) continue;
        const Eigen::Vector3d q = to_body * (x - imp.position);
        if (rigid::contains(*imp.shape, q)) return x;
      }
  return std::nullopt;
}

}  // namespace grit::scene::loader_detail
