// The scene loader's readers of [numerics], [contact], [stability], [rigid], the collisions, [end],
// [output] and gravity (cli/scene/loader_impl.hpp).
#include "cli/scene/loader_impl.hpp"

namespace grit::scene::loader_detail {

void Loader::read_numerics() {
  const Section n = section("numerics");
  sph::Numerics& num = scene_.target.model.numerics;
  num.kernel = sph::parse_kernel(n.string("kernel"));
  num.smoothing_ratio = n.real("smoothing_ratio");
  reach_exponent_ = n.real("smoothing_reach_exponent");
  reach_node_ = n.node("smoothing_reach_exponent");
  if (n.has("smoothing_reference_spacing")) reference_spacing_ = n.real("smoothing_reference_spacing");
  if (reach_exponent_ > 0.0 && !reference_spacing_)
    problem(reach_node_, "key 'numerics.smoothing_reach_exponent' = " + number_text(reach_exponent_) +
                             " needs key 'numerics.smoothing_reference_spacing' (m): the spacing at which h/dx = "
                             "numerics.smoothing_ratio");
  // An exponent written as 0 beside a reference is a choice (a fixed h/dx on a scene that states its
  // path, e.g. --set numerics.smoothing_reach_exponent=0); a reference with no exponent is a slip.
  if (!n.has("smoothing_reach_exponent") && reference_spacing_)
    problem(n.node("smoothing_reference_spacing"),
            "key 'numerics.smoothing_reference_spacing' has no effect without numerics.smoothing_reach_exponent: "
            "remove it, or set the exponent (0.5: h ~ dx^(1/2); 0: h/dx fixed)");
  num.cfl = n.real("cfl");
  num.acceleration_factor = n.real("acceleration_factor");
  num.viscosity_alpha = n.real("viscosity_alpha");
  num.viscosity_beta = n.real("viscosity_beta");
  num.viscosity_switch = sph::parse_viscosity_switch(n.string("viscosity_switch"));
  num.viscosity_minimum = n.real("viscosity_minimum");
  num.viscosity_decay = n.real("viscosity_decay");
  num.viscosity_limiter_mach = n.real("viscosity_limiter_mach");
  num.xsph_epsilon = n.real("xsph_epsilon");
  num.artificial_stress_epsilon = n.real("artificial_stress_epsilon");
  num.artificial_stress_exponent = n.real("artificial_stress_exponent");
  num.artificial_stress_work = sph::parse_artificial_stress_work(n.string("artificial_stress_work"));
  num.mls_interval = static_cast<int>(n.integer("mls_interval"));
  num.mls_reset_heat = sph::parse_mls_reset_heat(n.string("mls_reset_heat"));
  num.neighbour_skin_ratio = n.real("neighbour_skin_ratio");
  num.pair_cache = n.boolean("pair_cache");
  num.kgc_min_conditioning = n.real("kgc_min_conditioning");
  num.kgc_min_fill = n.real("kgc_min_fill");
  num.kgc_min_direction_fill = n.real("kgc_min_direction_fill");
  num.kgc_surface = sph::parse_kgc_surface(n.string("kgc_surface"));
  scene_.substeps = static_cast<int>(n.integer("substeps"));
  scene_.preset = n.string("preset");
  warn_inactive_keys(n, "numerics");
}

void Loader::apply_smoothing_reach(const toml::node* resolution_node) {
  if (!(reach_exponent_ > 0.0) || !reference_spacing_) return;
  sph::Numerics& num = scene_.target.model.numerics;
  const double dx = scene_.target.resolution;
  if (!(dx > 0.0)) return;  // refused by the schema
  const double ratio = num.smoothing_ratio * std::pow(*reference_spacing_ / dx, reach_exponent_);
  if (!(ratio >= 1.0 && ratio <= 2.0)) {
    problem(resolution_node ? resolution_node : reach_node_,
            "h/dx = numerics.smoothing_ratio (" + number_text(num.smoothing_ratio) +
                ") x (numerics.smoothing_reference_spacing / target.resolution)^numerics.smoothing_reach_exponent = " +
                number_text(num.smoothing_ratio) + " x (" + number_text(*reference_spacing_) + " / " +
                number_text(dx) + ")^" + number_text(reach_exponent_) + " = " + number_text(ratio) +
                ": accepted 1 <= h/dx <= 2 (a finer spacing needs a finer reference spacing or a smaller exponent)");
    return;
  }
  num.smoothing_ratio = ratio;
}

void Loader::read_contact() {
  const Section c = section("contact");
  coupling::ContactModel& m = scene_.contact;
  m.law = coupling::parse_contact_law(c.string("law"));
  if (m.law == coupling::ContactLaw::kinematic)
    for (const char* key : {"stiffness_factor", "damping_ratio", "tangential_stiffness_ratio", "time_step_factor"})
      if (c.has(key))
        problem(c.node(key), "key '" + c.name(key) + "' has no effect with contact.law = \"kinematic\" (a rigid "
                             "wall: no spring): remove it, or set contact.law = \"penalty\"");
  m.distance_ratio = c.real("distance_ratio");
  m.stiffness_factor = c.real("stiffness_factor");
  m.damping_ratio = c.real("damping_ratio");
  m.friction_coefficient = c.real("friction_coefficient");
  m.tangential_stiffness_ratio = c.real("tangential_stiffness_ratio");
  m.time_step_factor = c.real("time_step_factor");
  // Friction is on exactly when listed, and then needs a coefficient > 0.
  if (scene_.friction && !(m.friction_coefficient > 0.0))
    problems_.add(c.node("friction_coefficient") ? c.node("friction_coefficient") : root_.get("effects"), display_,
                  "effect 'friction' needs key 'contact.friction_coefficient' > 0 (it is " +
                      number_text(m.friction_coefficient) + ")");
  if (!scene_.friction && m.friction_coefficient > 0.0)
    problem(c.node("friction_coefficient"),
            "key 'contact.friction_coefficient' = " + format_value(*c.node("friction_coefficient")) +
                " needs effect 'friction': add \"friction\" to effects, or remove the key");
  warn_inactive_keys(c, "contact");
}

void Loader::read_stability() {
  const Section c = section("stability");
  coupling::StabilityLimits& l = scene_.stability;
  l.min_density_ratio = c.real("min_density_ratio");
  l.max_density_ratio = c.real("max_density_ratio");
  l.max_energy_growth = c.real("max_energy_growth");
  l.max_unpaid_work = c.real("max_unpaid_work");
  l.min_time_step_ratio = c.real("min_time_step_ratio");
  l.max_penetration_ratio = c.real("max_penetration_ratio");
  l.energy_interval = c.integer("energy_interval");
}

void Loader::read_rigid() {
  const Section r = section("rigid");
  scene_.rigid_backend = r.string("backend");
  scene_.collisions.restitution = r.real("restitution");
  scene_.collisions.friction = r.real("friction");
}

// Whether two impactors can meet: two or more, at least one moving (two walls cannot).
bool Loader::impactors_can_meet() const {
  const auto moving = std::count_if(scene_.impactors.begin(), scene_.impactors.end(),
                                    [](const ImpactorSpec& i) { return !i.fixed; });
  return scene_.impactors.size() >= 2 && moving >= 1;
}

// rigid.collisions: given, or on exactly when impactors can meet (docs/decisions.md).
void Loader::read_collisions() {
  const Section r = section("rigid");
  const bool given = r.has("collisions");
  const bool can_meet = impactors_can_meet();
  const bool on = given ? r.boolean("collisions") : can_meet;
  scene_.collisions.enabled = on;
  if (on && scene_.rigid_backend == "reference") {
    const std::string why =
        given ? "key 'rigid.collisions' = true needs a rigid backend with collision detection, but"
              : "the scene has " + std::to_string(scene_.impactors.size()) +
                    " impactors that can meet, so rigid collisions are on by default (key 'rigid.collisions'), but";
    problem(given ? r.node("collisions") : (r.has("backend") ? r.node("backend") : root_.get("impactor")),
            why + " rigid.backend = \"reference\" has none: accepted rigid.backend = \"bullet\" or \"ode\", or "
                  "rigid.collisions = false (the impactors then pass through each other)");
    return;
  }
  if (on && !can_meet)
    warn(r.where("collisions"), "key 'rigid.collisions' = true has no effect: the scene has no two impactors that "
                                "can meet (two or more, one at least moving)");
  if (!on)
    for (const char* key : {"restitution", "friction"})
      if (r.has(key))
        warn(r.where(key), "key '" + r.name(key) + "' has no effect: rigid collisions are off (rigid.collisions)");
  if (!on) return;
  // Concave impactors collide as their convex hulls: say so, loudly, with by how much.
  for (std::size_t i = 0; i < scene_.impactors.size(); ++i) {
    const ImpactorSpec& imp = scene_.impactors[i];
    if (rigid::is_convex(*imp.shape)) continue;
    const double grown = rigid::convex_hull_measure(*imp.shape) / imp.shape->measure() - 1.0;
    warn(detail::where(*root_.get("impactor")->as_array()->get(i), display_),
         "impactor." + std::to_string(i) + " ('" + imp.name + "') is concave: rigid collisions use its convex hull, " +
             number_text(100.0 * grown) + "% larger in " + (dimension_ == 2 ? "area" : "volume") +
             " (the penalty contact with the target uses the exact shape; docs/rigid.md section 11)");
  }
}

void Loader::read_end() {
  const Section e = section("end");
  EndSpec& end = scene_.end;
  end.time = e.optional_real("time");
  end.after_contact = e.optional_real("after_contact");
  end.contact_free_steps = static_cast<int>(e.integer("contact_free_steps"));
  const std::optional<double> max_time = e.optional_real("max_time");
  if (end.time && end.after_contact)
    problem(e.node("after_contact"), "keys 'end.time' and 'end.after_contact' exclude each other: accepted one");
  else if (!end.time && !end.after_contact)
    problems_.add(e.table(), display_, "[end] needs key 'end.time' or key 'end.after_contact' (with end.max_time)");
  if (end.time && max_time)
    problem(e.node("max_time"), "key 'end.max_time' is used only with end.after_contact: end.time is the end");
  if (end.time && e.has("contact_free_steps"))
    problem(e.node("contact_free_steps"), "key 'end.contact_free_steps' is used only with end.after_contact");
  end.moving_away = e.boolean("moving_away");
  if (end.time && e.has("moving_away"))
    problem(e.node("moving_away"), "key 'end.moving_away' is used only with end.after_contact");
  if (end.after_contact && !max_time)
    problems_.add(e.table(), display_,
                  "key 'end.after_contact' needs key 'end.max_time' (s): the latest end, should contact never end");
  end.max_time = end.time ? *end.time : max_time.value_or(0.0);
}

void Loader::read_output() {
  const Section o = section("output");
  OutputSpec& out = scene_.output;
  out.interval = o.optional_real("interval");
  out.every_steps = o.optional_integer("every_steps");
  out.checkpoint_every_steps = o.optional_integer("checkpoint_every_steps");
  out.checkpoint_every_seconds = o.real("checkpoint_every_seconds");
  out.fields = o.strings("fields");
  if (out.interval && out.every_steps)
    problem(o.node("every_steps"),
            "keys 'output.interval' and 'output.every_steps' exclude each other: accepted one");
  const toml::node* fields_node = o.node("fields");
  for (std::size_t i = 0; i < out.fields.size(); ++i) {
    const std::string& field = out.fields[i];
    const toml::node* at = fields_node ? fields_node->as_array()->get(i) : nullptr;
    for (const OutputField& f : output_fields()) {
      if (f.name != field) continue;
      if (!f.effect.empty() && !scene_.has_effect(f.effect))
        problems_.add(at ? at : o.table(), display_,
                      "key 'output.fields' lists \"" + field + "\", which needs effect '" + std::string(f.effect) +
                          "': add \"" + std::string(f.effect) + "\" to effects, or remove the field");
      if (f.two_dimensional_only && dimension_ == 3)
        problems_.add(at ? at : o.table(), display_,
                      "key 'output.fields' lists \"" + field + "\", which exists only in 2D (plane strain)");
    }
  }
  // position is in every frame (the recorder and the ParaView sidecar need it): first, listed or not.
  if (std::find(out.fields.begin(), out.fields.end(), "position") == out.fields.end())
    out.fields.insert(out.fields.begin(), "position");
  if (out.interval && scene_.end.max_time > 0 && *out.interval > scene_.end.max_time)
    warn(o.where("interval"), "key 'output.interval' exceeds the end time: only the first and last frames");
}

void Loader::read_gravity() {
  const Section top(&root_, "", "", &root_, display_);
  const bool listed = scene_.has_effect("gravity");
  if (top.has("gravity") && !listed) {
    problem(top.node("gravity"),
            "key 'gravity' needs effect 'gravity': add \"gravity\" to effects, or remove the key");
    return;
  }
  if (!listed) return;
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  if (top.has("gravity")) {
    const std::vector<double> v = top.reals("gravity");
    for (int d = 0; d < dimension_; ++d) g[d] = v[d];
  } else {
    g[1] = -standard_gravity;
  }
  scene_.gravity = g;
  scene_.target.model.effects.gravity = g;
}

}  // namespace grit::scene::loader_detail
