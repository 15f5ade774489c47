// Materials: the materials file, a scene's inline [target.material], and their resolution into
// sph::Material.
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "cli/scene/scene.hpp"
#include "cli/scene/toml_detail.hpp"

namespace grit::scene {

namespace detail {

namespace {

constexpr std::string_view kMaterialPrefix = "material.";

bool effect_on(const sph::Effects& effects, std::string_view name) {
  if (name == "elasticity") return effects.elasticity;
  if (name == "plasticity") return effects.plasticity;
  if (name == "thermal_softening") return effects.thermal_softening;
  if (name == "damage") return effects.damage;
  throw std::logic_error("scene schema: material key used with unknown effect '" + std::string(name) + "'");
}

bool used_by_effects(const KeySpec& spec, const sph::Effects& effects) {
  if (spec.effects.empty()) return true;
  for (const std::string& e : spec.effects)
    if (effect_on(effects, e)) return true;
  return false;
}

void insert_at(toml::table& table, std::string_view relative_path, const toml::node& value) {
  toml::table* current = &table;
  std::string_view rest = relative_path;
  for (auto dot = rest.find('.'); dot != std::string_view::npos; dot = rest.find('.')) {
    const std::string part(rest.substr(0, dot));
    if (!current->contains(part)) current->insert(part, toml::table{});
    current = current->get(part)->as_table();
    rest = rest.substr(dot + 1);
  }
  current->insert_or_assign(std::string(rest), value);
}

std::string effects_words(const KeySpec& spec) {
  std::vector<std::string> quoted;
  for (const std::string& e : spec.effects) quoted.push_back("'" + e + "'");
  return join(quoted, " or ");
}

}  // namespace

MaterialsFile read_materials_file(const std::filesystem::path& path) {
  MaterialsFile file;
  file.display = path.string();
  // Checked before opening: opening a FIFO would wait for a writer.
  std::error_code status;
  if (!std::filesystem::is_regular_file(path, status))
    throw SceneError(file.display + (std::filesystem::exists(path, status)
                                         ? ": is a folder or a FIFO, socket or device: accepted a materials file (TOML)"
                                         : ": materials file not found"));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(file.display + ": materials file cannot be read");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    file.root = toml::parse(text, file.display);
  } catch (const toml::parse_error& error) {
    throw SceneError(syntax_error_text(error, file.display));
  }
  Problems problems;
  for (auto&& [key, node] : file.root) {
    if (node.is_table())
      file.names.emplace_back(key.str());
    else
      problems.add(&node, file.display,
                   "top-level key '" + std::string(key.str()) +
                       "' is not a material table: accepted one [name] table per material");
  }
  problems.throw_if_any();
  return file;
}

ResolvedMaterial resolve_material(const MaterialSources& s, const sph::Effects& effects, Problems& problems) {
  auto lookup = [&](std::string_view relative) -> const toml::node* {
    if (s.inline_table)
      if (const toml::node* n = s.inline_table->at_path(relative).node()) return n;
    if (s.base)
      if (const toml::node* n = s.base->at_path(relative).node()) return n;
    return nullptr;
  };
  // The key as messages show it: from the table that gives it.
  auto display = [&](std::string_view relative) {
    if (s.inline_table && s.inline_table->at_path(relative).node())
      return s.inline_display + "." + std::string(relative);
    if (s.base && s.base->at_path(relative).node()) return s.base_name + "." + std::string(relative);
    return (s.inline_table ? s.inline_display : s.base_name) + "." + std::string(relative);
  };
  const std::string label = s.base ? "'" + s.base_name + "'" + (s.inline_table ? " (with target.material)" : "")
                                   : "target.material";
  auto real = [&](std::string_view relative, double otherwise) {
    if (const toml::node* n = lookup(relative)) return as_real(*n);
    const KeySpec* spec = find_key(std::string(kMaterialPrefix) + std::string(relative));
    return spec->presence == Presence::defaulted ? as_real(default_node(*spec)) : otherwise;
  };
  auto string = [&](std::string_view relative) {
    if (const toml::node* n = lookup(relative)) return n->as_string()->get();
    return default_node(*find_key(std::string(kMaterialPrefix) + std::string(relative))).as_string()->get();
  };
  auto boolean = [&](std::string_view relative) {
    if (const toml::node* n = lookup(relative)) return n->as_boolean()->get();
    return default_node(*find_key(std::string(kMaterialPrefix) + std::string(relative))).as_boolean()->get();
  };

  const std::string eos = string("eos");
  const std::string rate_law = string("flow.rate_law");
  const bool mie_grueneisen = eos == "mie_grueneisen";
  const bool cowper_symonds = rate_law == "cowper_symonds";
  const bool fracture_energy_law = string("damage.evolution") == "fracture_energy";

  // Which keys this run uses; each used key must be given or have a default.
  auto used = [&](const KeySpec& spec, std::string& condition) {
    const std::string relative = spec.path.substr(kMaterialPrefix.size());
    if (relative.rfind("mie_grueneisen.", 0) == 0) {
      condition = "with eos = \"mie_grueneisen\"";
      return mie_grueneisen;
    }
    if (relative == "bulk_modulus") return !mie_grueneisen;
    if (relative == "damage.nonlocal_radius") {
      condition = "by effect 'damage' with evolution = \"fracture_energy\"";
      return effects.damage && fracture_energy_law;
    }
    if (relative == "damage.fracture_energy") {
      condition = "by effect 'damage' with evolution = \"fracture_energy\" (or set evolution = \"instant\")";
      return effects.damage && fracture_energy_law;
    }
    if (relative == "flow.C") {
      condition = "with rate_law = \"johnson_cook\"";
      return effects.plasticity && rate_law == "johnson_cook";
    }
    if (relative == "flow.cowper_symonds_D" || relative == "flow.cowper_symonds_q") {
      condition = "with rate_law = \"cowper_symonds\"";
      return effects.plasticity && cowper_symonds;
    }
    condition = spec.effects.empty() ? "" : "by effect " + effects_words(spec);
    return used_by_effects(spec, effects);
  };

  ResolvedMaterial out;
  for (const KeySpec& spec : scene_schema()) {
    if (spec.path.rfind(kMaterialPrefix, 0) != 0 || spec.type == ValueType::table) continue;
    const std::string relative = spec.path.substr(kMaterialPrefix.size());
    if (relative == "base" || relative == "name") continue;
    std::string condition;
    if (!used(spec, condition)) continue;
    if (const toml::node* n = lookup(relative)) {
      insert_at(out.table, relative, *n);
    } else if (spec.presence == Presence::defaulted) {
      insert_at(out.table, relative, default_node(spec));
    } else if (spec.presence == Presence::required || spec.presence == Presence::optional) {
      std::string message = "material " + label + " lacks key '" + relative + "' (" + spec.type_text();
      if (!spec.unit.empty() && spec.unit != "-") message += ", " + spec.unit;
      message += ")";
      if (!condition.empty()) message += ", needed " + condition;
      message += ": " + spec.description;
      problems.add(s.location, s.fallback, message);
    }
  }

  sph::Material& m = out.material;
  if (const toml::node* n = lookup("name")) {
    m.name = n->as_string()->get();
    if (s.inline_table && s.base && !s.inline_table->contains("name")) m.name += " (modified)";
  } else {
    m.name = s.base ? s.base_name : "inline";
    if (s.inline_table && s.base) m.name += " (modified)";
  }
  out.table.insert_or_assign("name", m.name);

  const double density = real("density", 0.0);
  const double youngs_modulus = real("youngs_modulus", 0.0);
  const double poisson_ratio = real("poisson_ratio", 0.0);
  m.elastic = {.density = density, .youngs_modulus = youngs_modulus, .poisson_ratio = poisson_ratio};
  if (mie_grueneisen) {
    m.eos = sph::MieGruneisenEos{.reference_density = density,
                                 .bulk_sound_speed = real("mie_grueneisen.bulk_sound_speed", 0.0),
                                 .hugoniot_slope = real("mie_grueneisen.hugoniot_slope", 0.0),
                                 .gruneisen_gamma = real("mie_grueneisen.gruneisen_gamma", 0.0)};
  } else {
    const double bulk_modulus = real("bulk_modulus", m.elastic.bulk_modulus());
    m.eos = sph::LinearEos{.reference_density = density, .bulk_modulus = bulk_modulus};
    out.table.insert_or_assign("bulk_modulus", bulk_modulus);
  }
  const double room = real("room_temperature", 293.0);
  const double melt = real("melt_temperature", 0.0);
  m.flow.A = real("flow.A", 0.0);
  m.flow.B = real("flow.B", 0.0);
  m.flow.n = real("flow.n", 1.0);
  m.flow.C = real("flow.C", 0.0);
  m.flow.m = real("flow.m", 1.0);
  m.flow.reference_strain_rate = real("flow.reference_strain_rate", 1.0);
  m.flow.room_temperature = room;
  m.flow.melt_temperature = melt;
  m.flow.strain_hardening = boolean("flow.strain_hardening");
  m.flow.rate_law = rate_law == "johnson_cook"     ? sph::JohnsonCookFlow::RateLaw::johnson_cook
                    : rate_law == "cowper_symonds" ? sph::JohnsonCookFlow::RateLaw::cowper_symonds
                                                   : sph::JohnsonCookFlow::RateLaw::none;
  m.flow.rate_measure = string("flow.rate_measure") == "plastic" ? sph::JohnsonCookFlow::RateMeasure::plastic
                                                                  : sph::JohnsonCookFlow::RateMeasure::total;
  m.flow.cowper_symonds_D = real("flow.cowper_symonds_D", 0.0);
  m.flow.cowper_symonds_q = real("flow.cowper_symonds_q", 0.0);
  m.flow.thermal_softening = effects.thermal_softening;
  m.damage.evolution = fracture_energy_law ? sph::DamageEvolution::fracture_energy : sph::DamageEvolution::instant;
  m.damage.fracture_energy = real("damage.fracture_energy", 0.0);
  m.damage.nonlocal_radius = real("damage.nonlocal_radius", 0.0);
  m.damage.D1 = real("damage.D1", 0.0);
  m.damage.D2 = real("damage.D2", 0.0);
  m.damage.D3 = real("damage.D3", 0.0);
  m.damage.D4 = real("damage.D4", 0.0);
  m.damage.D5 = real("damage.D5", 0.0);
  m.damage.reference_strain_rate = real("damage.reference_strain_rate", 1.0);
  m.damage.room_temperature = room;
  m.damage.melt_temperature = melt;
  m.damage.minimum_failure_strain = real("damage.minimum_failure_strain", 0.01);
  m.damage.triaxiality_cutoff = real("damage.triaxiality_cutoff", -1.0 / 3.0);
  m.damage.maximum_triaxiality =
      real("damage.maximum_triaxiality", std::numeric_limits<double>::infinity());
  m.specific_heat = real("specific_heat", 0.0);
  m.taylor_quinney = real("taylor_quinney", 0.9);
  m.initial_temperature = room;

  // Tm > Tr wherever T* is formed: thermal softening, or damage with a thermal term.
  const bool uses_melt = effects.thermal_softening || (effects.damage && m.damage.D5 != 0.0);
  if (uses_melt && lookup("melt_temperature") && !(melt > room))
    problems.add(lookup("melt_temperature"), s.fallback,
                 "key '" + display("melt_temperature") + "' = " + format_value(*lookup("melt_temperature")) +
                     " is out of range: accepted melt_temperature > room_temperature = " +
                     format_value(*(lookup("room_temperature") ? lookup("room_temperature")
                                                               : &default_node(*find_key("material.room_temperature")))));
  if (problems.empty()) {
    try {
      m.validate(effects.plasticity, effects.damage, effects.thermal_softening);
    } catch (const std::invalid_argument& error) {
      problems.add(s.location, s.fallback, "material " + label + " is rejected: " + error.what());
    }
  }
  return out;
}

}  // namespace detail

sph::Material load_material(const std::filesystem::path& materials_file, std::string_view name) {
  const detail::MaterialsFile file = detail::read_materials_file(materials_file);
  const toml::node* entry = file.root.get(name);
  if (!entry) {
    std::string message = file.display + ": no material '" + std::string(name) + "'";
    const std::string near = detail::closest(name, file.names);
    if (!near.empty()) message += ": did you mean '" + near + "'?";
    throw SceneError(message + " accepted: " + detail::join(file.names));
  }
  detail::Problems problems;
  detail::Checker checker{problems, file.display, 0, {"material.base"}};
  checker.table(*entry->as_table(), "material", std::string(name), false);
  problems.throw_if_any();
  sph::Effects all;
  all.plasticity = all.damage = all.thermal_softening = true;
  detail::MaterialSources sources;
  sources.base = entry->as_table();
  sources.base_name = std::string(name);
  sources.location = entry;
  sources.fallback = file.display;
  detail::ResolvedMaterial resolved = detail::resolve_material(sources, all, problems);
  problems.throw_if_any();
  return resolved.material;
}

}  // namespace grit::scene
