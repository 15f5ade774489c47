// The scene loader's readers of [target]: its box, bodies and material (cli/scene/loader_impl.hpp).
#include "cli/scene/loader_impl.hpp"

namespace grit::scene::loader_detail {

void Loader::read_target() {
  const toml::node* node = root_.get("target");
  const Section t(node->as_table(), "target", "target", node, display_);
  TargetSpec& target = scene_.target;
  const int D = dimension_;
  target.dimension = D;
  target.resolution = t.real("resolution");
  target.model.numerics.particle_spacing = target.resolution;
  apply_smoothing_reach(t.node("resolution"));
  if (t.has("body")) {
    read_bodies(t);
  } else {
    read_box(t);
  }
  read_material(t);
  target.initial_temperature =
      t.has("initial_temperature") ? t.real("initial_temperature") : target.model.material.flow.room_temperature;
  target.model.material.initial_temperature = target.initial_temperature;
}

// The box form: [lower, upper] on a lattice anchored at lower, with clamped faces.
void Loader::read_box(const Section& t) {
  TargetSpec& target = scene_.target;
  const int D = dimension_;
  bool box_ok = true;
  double total = 1.0;  // particles, counted in double: an int per axis would overflow first
  for (const char* key : {"lower", "upper"})
    if (!t.has(key)) {
      problems_.add(t.table(), display_,
                    std::string("missing key 'target.") + key + "' (array of D floats, m): the " +
                        (key[0] == 'l' ? "lower" : "upper") +
                        " corner of the target box; or give [[target.body]] tables instead of the box");
      box_ok = false;
    }
  if (!box_ok) return;
  const std::vector<double> lower = t.reals("lower"), upper = t.reals("upper");
  for (int d = 0; d < D; ++d) target.lower[d] = lower[d], target.upper[d] = upper[d];
  const double dx = target.resolution;
  const char axis_name[] = {'x', 'y', 'z'};
  for (int d = 0; d < D; ++d) {
    const double extent = target.upper[d] - target.lower[d];
    if (!(extent > 0)) {
      problem(t.node("upper"), "key 'target.upper' = " + format_value(*t.node("upper")) +
                                   " must exceed target.lower = " + format_value(*t.node("lower")) +
                                   " in every component (" + axis_name[d] + ")");
      box_ok = false;
      continue;
    }
    const double spacings = extent / dx;
    const double whole = std::round(spacings);
    if (whole < 1 || std::abs(spacings - whole) > 1e-6 * std::max(1.0, whole)) {
      problem(t.node("upper"), "the target's extent along " + std::string(1, axis_name[d]) + ", " +
                                   number_text(extent) + " m, is " + number_text(spacings) +
                                   " x target.resolution = " + number_text(dx) +
                                   " m: accepted a whole number (>= 1) of resolution");
      box_ok = false;
      continue;
    }
    total *= whole;
    if (whole <= 1e9) target.particle_count[d] = static_cast<int>(whole);  // larger: refused below
  }
  if (box_ok && total > 1e9)
    problem(t.node("resolution"), "key 'target.resolution' = " + format_value(*t.node("resolution")) + " gives " +
                                      number_text(total) + " particles: accepted at most 1e9 (is the resolution in m?)");

  // Clamped faces and their thickness.
  const double smoothing_ratio = target.model.numerics.smoothing_ratio;
  const int needed_layers = static_cast<int>(std::ceil(2.0 * smoothing_ratio - 1e-9));
  target.clamp_layers = t.has("clamp_layers") ? static_cast<int>(t.integer("clamp_layers")) : needed_layers;
  if (target.clamp_layers < needed_layers)
    problem(t.node("clamp_layers"), "key 'target.clamp_layers' = " + format_value(*t.node("clamp_layers")) +
                                        " is out of range: accepted clamp_layers >= ceil(2 h/dx) = " +
                                        std::to_string(needed_layers) + " (numerics.smoothing_ratio = " +
                                        number_text(smoothing_ratio) + ")");
  const std::vector<std::string> faces = t.strings("clamped");
  const toml::node* faces_node = t.node("clamped");
  int per_axis[3] = {0, 0, 0};
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const std::string& f = faces[i];
    const Face face = f == "bottom" ? Face::bottom
                      : f == "top"  ? Face::top
                      : f == "left" ? Face::left
                      : f == "right" ? Face::right
                      : f == "back"  ? Face::back
                                     : Face::front;
    if ((face == Face::front || face == Face::back) && D == 2) {
      problem(faces_node->as_array()->get(i), "key 'target.clamped' lists \"" + f +
                                                  "\", a z face, which exists only in 3D: accepted in 2D bottom, "
                                                  "top, left, right");
      continue;
    }
    target.clamped.push_back(face);
    ++per_axis[face == Face::left || face == Face::right ? 0 : face == Face::bottom || face == Face::top ? 1 : 2];
  }
  for (int d = 0; d < D && box_ok; ++d)
    if (per_axis[d] * target.clamp_layers >= target.particle_count[d])
      problem(faces_node, "the clamped layers (" + std::to_string(per_axis[d]) + " face(s) x " +
                              std::to_string(target.clamp_layers) + ") cover all " +
                              std::to_string(target.particle_count[d]) + " particle layers along " +
                              std::string(1, axis_name[d]) + ": accepted a thicker target or fewer layers");
}

// The bodies form: [[target.body]] tables on the lattice anchored at the origin.
void Loader::read_bodies(const Section& t) {
  TargetSpec& target = scene_.target;
  const int D = dimension_;
  const double dx = target.resolution;
  for (const char* key : {"lower", "upper", "clamped", "clamp_layers"})
    if (t.has(key))
      problem(t.node(key), "key 'target." + std::string(key) +
                               "' belongs to the box form, but [target] has [[target.body]] tables: accepted "
                               "one form (bodies are free: they have no clamped faces)");
  const toml::array& entries = *t.node("body")->as_array();
  if (entries.empty()) problem(t.node("body"), "key 'target.body' is empty: accepted at least one [[target.body]]");
  struct Accepted {
    sph::BodyShape shape;
    const char* name;
    int dimension;  // 0: both
    std::vector<std::string> keys;
  };
  const std::vector<Accepted> shapes = {
      {sph::BodyShape::box, "box", 0, {"lower", "upper"}},
      {sph::BodyShape::disc, "disc", 2, {"centre", "radius"}},
      {sph::BodyShape::ring, "ring", 2, {"centre", "radius", "inner_radius"}},
      {sph::BodyShape::cylinder, "cylinder", 3, {"base", "axis", "radius", "length"}},
  };
  const std::vector<std::string> geometry = {"lower", "upper", "centre", "radius", "inner_radius", "base", "axis",
                                             "length"};
  std::vector<const toml::node*> nodes;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const toml::node* node = entries.get(i);
    const std::string name = "target.body." + std::to_string(i);
    const Section b(node->as_table(), "target.body[]", name, node, display_);
    const std::string shape_text = b.string("shape");
    const Accepted* shape = nullptr;
    for (const Accepted& a : shapes)
      if (a.name == shape_text) shape = &a;
    if (shape->dimension != 0 && shape->dimension != D) {
      problem(b.node("shape"), "key '" + b.name("shape") + "' = \"" + shape_text + "\" is a " +
                                   std::to_string(shape->dimension) + "D shape, but target.dimension = " +
                                   std::to_string(D) + ": accepted " +
                                   (D == 2 ? "box, disc, ring" : "box, cylinder"));
      continue;
    }
    bool complete = true;
    for (const std::string& key : geometry) {
      const bool used = std::find(shape->keys.begin(), shape->keys.end(), key) != shape->keys.end();
      if (!used && b.has(key)) {
        problem(b.node(key), "key '" + b.name(key) + "' is not used by shape = \"" + shape_text +
                                 "\": accepted for a " + shape_text + " " + join(shape->keys) + " (and velocity)");
        complete = false;
      } else if (used && !b.has(key)) {
        problem(node, "[[target.body]] " + std::to_string(i) + " (shape = \"" + shape_text + "\") needs key '" +
                          b.name(key) + "' (" + b.spec(key).type_text() +
                          (b.spec(key).unit.empty() ? "" : ", " + b.spec(key).unit) + "): " +
                          b.spec(key).description);
        complete = false;
      }
    }
    if (!complete) continue;
    sph::TargetBody body;
    body.shape = shape->shape;
    auto vector_of = [&](const char* key) {
      Eigen::Vector3d v = Eigen::Vector3d::Zero();
      const std::vector<double> values = b.reals(key);
      for (std::size_t d = 0; d < values.size(); ++d) v[static_cast<int>(d)] = values[d];
      return v;
    };
    if (b.has("velocity")) body.velocity = vector_of("velocity");
    switch (body.shape) {
      case sph::BodyShape::box: {
        body.lower = vector_of("lower"), body.upper = vector_of("upper");
        const char axis_name[] = {'x', 'y', 'z'};
        for (int d = 0; d < D; ++d)
          if (!(body.upper[d] > body.lower[d])) {
            problem(b.node("upper"), "key '" + b.name("upper") + "' = " + format_value(*b.node("upper")) +
                                         " must exceed " + b.name("lower") + " = " + format_value(*b.node("lower")) +
                                         " in every component (" + axis_name[d] + ")");
            complete = false;
            break;
          }
        break;
      }
      case sph::BodyShape::disc:
      case sph::BodyShape::ring:
        body.centre = vector_of("centre");
        body.radius = b.real("radius");
        if (body.shape == sph::BodyShape::ring) {
          body.inner_radius = b.real("inner_radius");
          if (!(body.inner_radius < body.radius)) {
            problem(b.node("inner_radius"), "key '" + b.name("inner_radius") + "' = " +
                                                format_value(*b.node("inner_radius")) + " is not below " +
                                                b.name("radius") + " = " + format_value(*b.node("radius")) +
                                                ": accepted 0 < inner_radius < radius");
            complete = false;
          }
        }
        break;
      case sph::BodyShape::cylinder: {
        body.centre = vector_of("base");
        const std::string axis = b.string("axis");
        body.axis = axis == "x" ? 0 : axis == "y" ? 1 : 2;
        body.radius = b.real("radius");
        body.length = b.real("length");
        break;
      }
    }
    if (!complete) continue;
    if (sph::bounding_site_count(body, D, dx) > 1e9) {
      problem(node, "[[target.body]] " + std::to_string(i) + " spans more than 1e9 lattice sites at " +
                        "target.resolution = " + number_text(dx) + " m: accepted at most 1e9 (is the resolution in m?)");
      continue;
    }
    target.bodies.push_back(body);
    nodes.push_back(node);
  }
  if (!problems_.empty()) return;

  // Count the particles; a site in two bodies is an overlap, a body without a site is too small.
  const double tolerance = sph::site_tolerance_ratio * dx;
  double total = 0.0;
  for (std::size_t k = 0; k < target.bodies.size(); ++k) {
    std::size_t count = 0;
    std::optional<std::pair<std::size_t, Eigen::Vector3d>> shared;
    sph::for_each_site(target.bodies[k], D, dx, [&](const Eigen::Vector3d& x) {
      ++count;
      for (std::size_t j = 0; j < k && !shared; ++j)
        if (target.bodies[j].contains(x, tolerance)) shared.emplace(j, x);
    });
    target.body_particles.push_back(count);
    total += static_cast<double>(count);
    if (shared)
      problem(nodes[k], "[[target.body]] " + std::to_string(k) + " overlaps [[target.body]] " +
                            std::to_string(shared->first) + ": the lattice site " + vector_text(shared->second, D) +
                            " m lies in both; accepted bodies that share no particle");
    else if (count == 0)
      problem(nodes[k], "[[target.body]] " + std::to_string(k) + " holds no lattice site at target.resolution = " +
                            number_text(dx) + " m: accepted a body at least one resolution across");
  }
  if (total > 1e9)
    problem(t.node("resolution"), "key 'target.resolution' = " + format_value(*t.node("resolution")) + " gives " +
                                      number_text(total) + " particles: accepted at most 1e9");
  // The bounding box of the shapes: the top face for `gap`, the centre of the top face.
  target.lower = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  target.upper = -target.lower;
  for (const sph::TargetBody& body : target.bodies) {
    target.lower = target.lower.cwiseMin(body.box_lower(D));
    target.upper = target.upper.cwiseMax(body.box_upper(D));
  }
  if (D == 2) target.lower[2] = target.upper[2] = 0.0;
}

void Loader::read_material(const Section& t) {
  const toml::node* node = t.node("material");
  MaterialSources sources;
  sources.location = node;
  sources.fallback = display_;
  std::string base;
  const toml::node* base_node = node;
  if (node->is_string()) {
    base = node->as_string()->get();
  } else {
    sources.inline_table = node->as_table();
    sources.inline_display = "target.material";
    if (const toml::node* b = sources.inline_table->get("base")) base = b->as_string()->get(), base_node = b;
  }
  TargetSpec& target = scene_.target;
  target.material_name = base.empty() ? "inline" : base;
  if (!base.empty()) {
    const Section top(&root_, "", "", &root_, display_);
    fs::path path = folder_ / top.string("materials");
    scene_.materials_file = path.lexically_normal();
    try {
      materials_ = read_materials_file(scene_.materials_file);
    } catch (const SceneError& error) {
      problem(base_node, "key 'target.material' = \"" + base + "\" needs the materials file (key 'materials'): " +
                             error.what());
      return;
    }
    const toml::node* entry = materials_.root.get(base);
    if (!entry) {
      std::string message = "key '" + std::string(node->is_string() ? "target.material" : "target.material.base") +
                            "' = \"" + base + "\" is not a material of " + materials_.display;
      const std::string near = closest(base, materials_.names);
      if (!near.empty()) message += ": did you mean \"" + near + "\"?";
      problem(base_node, message + " accepted: " + join(materials_.names));
      return;
    }
    Checker checker{problems_, materials_.display, dimension_, {"material.base"}};
    checker.table(*entry->as_table(), "material", base, false);
    if (!problems_.empty()) return;
    sources.base = entry->as_table();
    sources.base_name = base;
  }
  ResolvedMaterial resolved = resolve_material(sources, target.model.effects, problems_);
  target.model.material = std::move(resolved.material);
  material_table_ = std::move(resolved.table);
}

}  // namespace grit::scene::loader_detail
