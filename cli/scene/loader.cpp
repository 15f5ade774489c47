// load_scene: parse, apply the --set overrides, check every key against the schema, then read the
// checked tree into a Scene with the cross-key rules (alternatives, effects and their dependencies,
// shapes, placement), and hash the normalised model.
#include "cli/scene/loader_impl.hpp"

#include "bytes/fnv1a.hpp"


namespace grit::scene {

std::string_view face_name(Face face) {
  switch (face) {
    case Face::bottom: return "bottom";
    case Face::top: return "top";
    case Face::left: return "left";
    case Face::right: return "right";
    case Face::back: return "back";
    case Face::front: return "front";
  }
  return "?";
}

bool Scene::has_effect(std::string_view canonical_name) const {
  return std::find(effects.begin(), effects.end(), canonical_name) != effects.end();
}

std::string Scene::hash_hex() const { return bytes::hex64(hash); }

bool TargetSpec::contains(const Eigen::Vector3d& x) const {
  if (bodies.empty()) {
    for (int d = 0; d < dimension; ++d)
      if (!(x[d] > lower[d] && x[d] < upper[d])) return false;
    return true;
  }
  return std::any_of(bodies.begin(), bodies.end(), [&](const sph::TargetBody& b) { return b.contains(x); });
}

rigid::SolverOptions Scene::rigid_options() const {
  return {dimension == 2 ? rigid::Motion::planar : rigid::Motion::spatial, gravity, collisions};
}

namespace loader_detail {


// Why `path` cannot be read as a file: "file not found", "is a folder, not a file", or "is not a
// regular file (a FIFO, socket or device)"; empty for a regular file.
std::string not_a_file(const fs::path& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (status.type() == fs::file_type::regular) return "";
  if (status.type() == fs::file_type::directory) return "is a folder, not a file";
  if (fs::exists(status)) return "is not a regular file (a FIFO, socket or device)";
  return "file not found";
}

// False unless `path` is a regular file that could be read (checked before opening: opening a FIFO
// would wait for a writer).
bool read_bytes(const fs::path& path, std::string& bytes) {
  if (!not_a_file(path).empty()) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

std::string number_text(double x) {
  std::ostringstream out;
  out.precision(6);
  out << x;
  return out.str();
}

std::string vector_text(const Eigen::Vector3d& v, int dimension) {
  std::string out = "(";
  for (int d = 0; d < dimension; ++d) out += (d ? ", " : "") + number_text(v[d]);
  return out + ")";
}

// ---------------------------------------------------------------------------------------------
// Overrides: "a.b.c=value" is parsed as the TOML line `a.b.c = value` (so every node it makes carries
// the override as its source), then merged into the scene; a numeric part indexes an array of tables.

bool is_bare_word(std::string_view s) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '/';
  });
}

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return "";
  const auto last = s.find_last_not_of(" \t");
  return std::string(s.substr(first, last - first + 1));
}

void merge(toml::table& into, toml::table& overlay, const std::string& path, const std::string& origin);

void merge_indexed(toml::array& into, toml::table& overlay, const std::string& path, const std::string& origin) {
  for (auto&& [key, node] : overlay) {
    const std::string index_text(key.str());
    const bool numeric = !index_text.empty() && std::all_of(index_text.begin(), index_text.end(),
                                                            [](char c) { return c >= '0' && c <= '9'; });
    // More digits than any array can have entries is out of range, not a std::stoul overflow.
    const std::size_t index = numeric && index_text.size() <= 9 ? std::stoul(index_text) : into.size();
    if (!numeric || index >= into.size())
      throw SceneError(origin + ": '" + path + "' has " + std::to_string(into.size()) + " entries: accepted " +
                       (into.empty() ? std::string("none") : "an index 0.." + std::to_string(into.size() - 1)) +
                       " after '" + path + ".', not '" + index_text + "'");
    toml::node* element = into.get(index);
    if (element->is_table() && node.is_table())
      merge(*element->as_table(), *node.as_table(), path + "." + index_text, origin);
    else
      into.replace(into.cbegin() + static_cast<std::ptrdiff_t>(index), std::move(node));
  }
}

void merge(toml::table& into, toml::table& overlay, const std::string& path, const std::string& origin) {
  for (auto&& [key, node] : overlay) {
    const std::string name = path.empty() ? std::string(key.str()) : path + "." + std::string(key.str());
    toml::node* existing = into.get(key.str());
    // A dotted key (a.b.c=1) sets keys inside existing tables; an inline-table value (a.b={...})
    // replaces the whole value.
    if (existing && node.is_table() && !node.as_table()->is_inline()) {
      if (existing->is_table()) {
        merge(*existing->as_table(), *node.as_table(), name, origin);
        continue;
      }
      if (existing->is_array()) {
        merge_indexed(*existing->as_array(), *node.as_table(), name, origin);
        continue;
      }
      if (existing->is_string() && name == "target.material") {
        // target.material.flow.A=... on a named material: start an inline table from that material.
        toml::table inline_material;
        inline_material.insert("base", existing->as_string()->get());
        merge(inline_material, *node.as_table(), name, origin);
        into.insert_or_assign(key.str(), std::move(inline_material));
        continue;
      }
      throw SceneError(origin + ": '" + name + "' = " + format_value(*existing) +
                       " is not a table, so it has no keys to set");
    }
    into.insert_or_assign(key.str(), std::move(node));
  }
}

void apply_override(toml::table& root, const std::string& text) {
  const std::string origin = std::string(override_source_prefix) + text + "'";
  const auto equals = text.find('=');
  const std::string key = equals == std::string::npos ? std::string() : trim(std::string_view(text).substr(0, equals));
  if (key.empty())
    throw SceneError(origin + ": accepted key=value, e.g. numerics.cfl=0.2 or impactor.0.speed=60");
  const std::string value = trim(std::string_view(text).substr(equals + 1));
  toml::table overlay;
  try {
    overlay = toml::parse(key + " = " + value, origin);
  } catch (const toml::parse_error& error) {
    // A bare word is taken as a string: rigid.backend=ode.
    bool parsed = false;
    if (is_bare_word(value)) {
      try {
        overlay = toml::parse(key + " = \"" + value + "\"", origin);
        parsed = true;
      } catch (const toml::parse_error&) {
      }
    }
    if (!parsed)
      throw SceneError(origin + ": not key=value with a TOML value (" + std::string(error.description()) +
                       "); strings inside arrays need quotes: effects=[\"elasticity\"]");
  }
  merge(root, overlay, "", origin);
}

// ---------------------------------------------------------------------------------------------

std::string canonical_effect(const std::string& name) {
  const sph::EffectInfo* e = sph::find_effect(name);
  return e ? std::string(e->name) : name;
}

Loader::Loader(const fs::path& file, toml::table& root) : file_(file), display_(file.string()), root_(root) {
  folder_ = file.parent_path();
}

Scene Loader::load(std::span<const std::string> overrides) {
  for (const std::string& text : overrides) apply_override(root_, text);
  scene_.file = file_;
  scene_.overrides.assign(overrides.begin(), overrides.end());

  // 1. Every key against the schema (array lengths need the dimension first).
  if (const toml::node* d = root_.at_path("target.dimension").node())
    if (d->is_integer() && (d->as_integer()->get() == 2 || d->as_integer()->get() == 3))
      dimension_ = static_cast<int>(d->as_integer()->get());
  Checker checker{problems_, display_, dimension_, {}};
  checker.table(root_, "", "", true);
  if (const toml::node* impactors = root_.get("impactor"))
    if (impactors->is_array_of_tables() && impactors->as_array()->empty())
      problems_.add(impactors, display_,
                    "key 'impactor' is empty: accepted [[impactor]] tables, or no key 'impactor' for a target alone");
  problems_.throw_if_any();

  // 2. The checked tree into the Scene, with the rules between keys.
  scene_.dimension = dimension_;
  Section top(&root_, "", "", &root_, display_);
  scene_.title = top.string("title");
  scene_.description = top.string("description");
  read_effects();
  apply_preset();
  read_numerics();
  read_contact();
  read_stability();
  read_rigid();
  read_end();
  read_output();
  read_gravity();
  problems_.throw_if_any();
  read_target();
  problems_.throw_if_any();
  read_impactors();
  problems_.throw_if_any();
  read_sequence();
  read_collisions();
  problems_.throw_if_any();

  // 3. The assembled target model must pass sph's own checks (a safety net: the keys are checked above).
  try {
    scene_.target.model.validate();
  } catch (const std::invalid_argument& error) {
    throw SceneError(display_ + ": the target model is rejected: " + error.what());
  }
  normalise_and_hash();
  return std::move(scene_);
}

Section Loader::section(std::string_view name) const {
  const toml::node* node = root_.get(name);
  return Section(node ? node->as_table() : nullptr, std::string(name), std::string(name), node ? node : &root_,
                 display_);
}

// Keys of an effect that is not listed do nothing: say so.
void Loader::warn_inactive_keys(const Section& s, std::string_view prefix) {
  if (!s.table()) return;
  for (const KeySpec* spec : child_keys(prefix)) {
    if (spec->effects.empty() || !s.has(spec->name())) continue;
    bool active = false;
    for (const std::string& e : spec->effects) active = active || scene_.has_effect(e);
    if (!active)
      warn(s.where(spec->name()), "key '" + s.name(spec->name()) + "' has no effect: `effects` does not list " +
                                      join(spec->effects, " or "));
  }
}

void Loader::read_effects() {
  const toml::array& list = *root_.get("effects")->as_array();
  for (const toml::node& item : list) {
    const std::string name = item.as_string()->get();
    const std::string canonical = canonical_effect(name);
    if (scene_.has_effect(canonical)) {
      problem(&item, "key 'effects' lists \"" + name + "\", but it already lists that effect (as \"" +
                         canonical + "\" or an alias)");
      continue;
    }
    scene_.effects.push_back(canonical);
  }
  for (const sph::EffectInfo& rule : sph::kEffectTable) {
    if (rule.needs.empty() || !scene_.has_effect(rule.name) || scene_.has_effect(rule.needs)) continue;
    const toml::node* at = root_.get("effects");
    for (const toml::node& item : list)
      if (canonical_effect(item.as_string()->get()) == rule.name) at = &item;
    problem(at, "effect '" + std::string(rule.name) + "' needs effect '" + std::string(rule.needs) + "' (" +
                    std::string(rule.why) + "): add \"" + std::string(rule.needs) + "\" to effects");
  }
  sph::Effects& fx = scene_.target.model.effects;
  for (const sph::EffectInfo& e : sph::kEffectTable)
    if (e.flag) fx.*e.flag = scene_.has_effect(e.name);
  fx.gravity.reset();  // read_gravity
  scene_.friction = scene_.has_effect("friction");
}

// numerics.preset fills the keys the scene leaves out (explicit keys win), before anything reads
// them; keys of an effect the scene does not list are left alone (no spurious warning).
void Loader::apply_preset() {
  const toml::node* name = root_.at_path("numerics.preset").node();
  if (!name) return;
  for (const PresetKey& key : preset_keys(name->as_string()->get())) {
    const KeySpec* spec = find_key(key.path);
    bool active = spec->effects.empty();
    for (const std::string& e : spec->effects) active = active || scene_.has_effect(e);
    if (!active || root_.at_path(key.path).node()) continue;
    const std::string_view path = key.path;
    const std::string section(path.substr(0, path.find('.'))), leaf(path.substr(path.find('.') + 1));
    if (!root_.get(section)) root_.insert(section, toml::table{});
    toml::table parsed = toml::parse("x = " + std::string(key.value));
    root_.get(section)->as_table()->insert_or_assign(leaf, *parsed.get("x"));
  }
}

// The effective tree: every default filled in, computed values added, the material resolved.
void Loader::fill_defaults(toml::table& table, const std::string& prefix) {
  for (const KeySpec* spec : child_keys(prefix)) {
    if (spec->dimension != 0 && spec->dimension != dimension_) continue;
    toml::node* node = table.get(spec->name());
    if (!node) {
      if (spec->presence != Presence::defaulted) continue;
      if (spec->type == ValueType::table) {
        table.insert(spec->name(), toml::table{});
        fill_defaults(*table.get(spec->name())->as_table(), spec->path);
      } else {
        table.insert(spec->name(), default_node(*spec));
      }
      continue;
    }
    if (spec->type == ValueType::table && node->is_table()) fill_defaults(*node->as_table(), spec->path);
    if (spec->type == ValueType::tables && node->is_array_of_tables())
      for (toml::node& entry : *node->as_array()) fill_defaults(*entry.as_table(), spec->path + "[]");
  }
}

toml::array Loader::vector_array(const Eigen::Vector3d& v, int n) {
  toml::array a;
  for (int d = 0; d < n; ++d) a.push_back(v[d]);
  return a;
}

void Loader::normalise_and_hash() {
  toml::table effective = root_;
  fill_defaults(effective, "");
  effective.erase("materials");
  // Canonical effect names, sorted: the pipeline order does not depend on the list's order.
  std::vector<std::string> effects = scene_.effects;
  std::sort(effects.begin(), effects.end());
  toml::array effect_array;
  for (const std::string& e : effects) effect_array.push_back(e);
  effective.insert_or_assign("effects", std::move(effect_array));
  toml::table& target = *effective.get("target")->as_table();
  target.insert_or_assign("material", material_table_);
  if (scene_.target.bodies.empty())
    target.insert_or_assign("clamp_layers", static_cast<std::int64_t>(scene_.target.clamp_layers));
  target.insert_or_assign("initial_temperature", scene_.target.initial_temperature);
  effective.get("rigid")->as_table()->insert_or_assign("collisions", scene_.collisions.enabled);
  if (scene_.has_effect("gravity")) effective.insert_or_assign("gravity", vector_array(scene_.gravity, dimension_));
  toml::array no_impactors;
  toml::node* impactor_node = effective.get("impactor");
  toml::array& impactors = impactor_node ? *impactor_node->as_array() : no_impactors;
  for (std::size_t i = 0; i < impactors.size(); ++i) {
    toml::table& entry = *impactors.get(i)->as_table();
    const ImpactorSpec& imp = scene_.impactors[i];
    entry.insert_or_assign("name", imp.name);
    entry.insert_or_assign("length_unit", imp.length_unit);  // "mm" and 1e-3 are the same model
    if (dimension_ == 2)
      entry.insert_or_assign("angular_velocity", imp.angular_velocity[2]);
    else
      entry.insert_or_assign("angular_velocity", vector_array(imp.angular_velocity, 3));
  }
  scene_.normalised = canonical_toml(effective);

  toml::table model = effective;
  for (const char* key : {"title", "description", "output", "end", "stability"}) model.erase(key);
  // A preset is a name for values already written into the tree: the values are the model.
  model.get("numerics")->as_table()->erase("preset");
  // The pair cache changes the cost, never a bit of the result (tests/sph/test_pair_cache.cpp).
  model.get("numerics")->as_table()->erase("pair_cache");
  // Without rigid collisions their keys change nothing: out of the model, so that a scene hashes as
  // it did before rigid collisions existed (when impactors always passed through each other).
  if (!scene_.collisions.enabled)
    for (const char* key : {"collisions", "restitution", "friction"}) model.get("rigid")->as_table()->erase(key);
  std::uint64_t hash = bytes::fnv1a64_chars(canonical_toml(model));
  for (const ImpactorSpec& imp : scene_.impactors) {
    std::string bytes;
    read_bytes(imp.shape_file, bytes);
    hash = bytes::fnv1a64_chars(bytes, hash);
  }
  scene_.hash = hash;
}

}  // namespace loader_detail

Scene load_scene(const std::filesystem::path& file, std::span<const std::string> overrides) {
  const std::string display = file.string();
  std::string text;
  if (!loader_detail::read_bytes(file, text)) {
    const std::string why = loader_detail::not_a_file(file);
    throw SceneError(display + ": " +
                     (why == "file not found" ? std::string("scene file not found")
                                              : (why.empty() ? std::string("cannot be read") : why) + ": accepted a scene file (TOML)"));
  }
  toml::table root;
  try {
    root = toml::parse(text, display);
  } catch (const toml::parse_error& error) {
    throw SceneError(detail::syntax_error_text(error, display));
  }
  loader_detail::Loader loader(file, root);
  return loader.load(overrides);
}

}  // namespace grit::scene
