#include "cli/scene/schema.hpp"

#include "cli/scene/presets.hpp"
#include "cli/scene/schema_keys.hpp"
#include "cli/scene/toml_detail.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <stdexcept>

#include "rigid/registry.hpp"
#include "sph/effects.hpp"
#include "sph/particles.hpp"

namespace grit::scene {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
using T = ValueType;

std::vector<KeySpec> build_schema() {
  std::vector<KeySpec> s;
  schema_keys::top_level_keys(s);
  schema_keys::target_keys(s);
  schema_keys::impactor_keys(s);
  schema_keys::numerics_keys(s);
  schema_keys::sequence_keys(s);
  return s;
}

std::string join(const std::vector<std::string>& names, std::string_view separator = ", ") {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) out += separator;
    out += names[i];
  }
  return out;
}

}  // namespace

namespace schema_keys {

// "fast: numerics.cfl = 0.4, ...; balanced: ...": the preset table in words, for the reference.
std::string preset_text() {
  std::string text;
  for (const std::string_view name : preset_names()) {
    if (name == "none") continue;
    if (!text.empty()) text += "; ";
    text += std::string(name) + ":";
    for (const PresetKey& key : preset_keys(name)) text += " `" + std::string(key.path) + " = " + std::string(key.value) + "`";
  }
  return text;
}

// Every name a scene may write in `effects`: each effect's alias (the short name scenes use), then
// its canonical name.
std::vector<std::string> names_of_effects() {
  std::vector<std::string> names;
  for (const sph::EffectInfo& e : sph::kEffectTable) {
    if (!e.alias.empty()) names.emplace_back(e.alias);
    names.emplace_back(e.name);
  }
  return names;
}

std::vector<std::string> names_of_fields() {
  std::vector<std::string> names;
  for (const OutputField& f : output_fields()) names.emplace_back(f.name);
  return names;
}

std::vector<std::string> names_of_backends() {
  std::vector<std::string> names;
  for (std::string_view name : rigid::solver_names()) names.emplace_back(name);
  return names;
}

}  // namespace schema_keys

bool NumberRange::contains(double x) const noexcept {
  if (std::isnan(x)) return false;
  if (x == -inf) return allow_minus_infinity;
  if (!std::isfinite(x)) return false;
  if (lower_open ? !(x > lower) : !(x >= lower)) return false;
  if (upper_open ? !(x < upper) : !(x <= upper)) return false;
  return true;
}

bool NumberRange::bounded() const noexcept { return std::isfinite(lower) || std::isfinite(upper); }

std::string NumberRange::text(std::string_view name) const {
  const std::string n(name);
  const bool has_lower = std::isfinite(lower), has_upper = std::isfinite(upper);
  std::string out;
  if (has_lower && has_upper)
    out = detail::number_text(lower) + (lower_open ? " < " : " <= ") + n + (upper_open ? " < " : " <= ") + detail::number_text(upper);
  else if (has_lower)
    out = n + (lower_open ? " > " : " >= ") + detail::number_text(lower);
  else if (has_upper)
    out = n + (upper_open ? " < " : " <= ") + detail::number_text(upper);
  else
    out = "any finite value";
  if (allow_minus_infinity) out += ", or -inf";
  return out;
}

std::string KeySpec::name() const {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

std::string KeySpec::parent() const {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? std::string() : path.substr(0, dot);
}

std::string KeySpec::type_text() const {
  switch (type) {
    case T::boolean: return "bool";
    case T::integer: return "integer";
    case T::real: return "float";
    case T::string: return "string";
    case T::reals:
      if (length == -1) return "array of D floats";
      if (length > 0) return "array of " + std::to_string(length) + " floats";
      return "array of floats";
    case T::strings: return "array of strings";
    case T::material: return "string or table";
    case T::length_unit: return "string or float";
    case T::angular_velocity: return "float (2D) or array of 3 floats (3D)";
    case T::table: return "table";
    case T::tables: return "array of tables";
  }
  return "?";
}

std::string KeySpec::accepted_text() const {
  const std::string n = name();
  switch (type) {
    case T::string:
      return accepted.empty() ? std::string() : "one of: " + join(accepted);
    case T::strings:
      return accepted.empty() ? std::string() : "each one of: " + join(accepted);
    case T::length_unit:
      return "one of: " + join(accepted) + "; or a float: " + range.text(n);
    case T::integer:
    case T::real:
      return range.text(n);
    case T::reals:
    case T::angular_velocity:
      return range.bounded() ? "each component: " + range.text(n) : "finite components";
    default:
      return "";
  }
}

std::string KeySpec::default_text() const {
  switch (presence) {
    case Presence::required: return "required";
    case Presence::defaulted:
      if (type == T::table) return "all defaults";
      return default_value;
    case Presence::optional:
    case Presence::computed: return default_value;
  }
  return "";
}

const std::vector<KeySpec>& scene_schema() {
  static const std::vector<KeySpec> schema = build_schema();
  return schema;
}

const KeySpec* find_key(std::string_view path) {
  for (const KeySpec& spec : scene_schema())
    if (spec.path == path) return &spec;
  return nullptr;
}

std::vector<const KeySpec*> child_keys(std::string_view parent) {
  std::vector<const KeySpec*> out;
  for (const KeySpec& spec : scene_schema())
    if (spec.parent() == parent) out.push_back(&spec);
  return out;
}

std::span<const OutputField> output_fields() {
  // Read off the fields' one declaration (sph::Particles::visit_fields).
  static const std::vector<OutputField> fields = [] {
    std::vector<OutputField> out;
    sph::Particles<2>{}.for_each_field([&](const sph::FieldInfo& f, const auto&) {
      out.push_back({f.name, f.owner ? sph::info(*f.owner).name : std::string_view(), f.meaning,
                     f.when == sph::FieldWhen::plane_strain});
    });
    return out;
  }();
  return fields;
}

namespace {


std::string code(std::string_view text) {
  std::string out;
  if (text.empty()) return out;
  out.reserve(text.size() + 2);
  out += '`';
  out += text;
  out += '`';
  return out;
}

void table_header(std::ostringstream& out) {
  out << "| key | type | unit | default | accepted | meaning |\n";
  out << "|---|---|---|---|---|---|\n";
}

// A table cell: '|' would end the cell (markdown tables), so it is escaped.
std::string cell(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

void key_row(std::ostringstream& out, const KeySpec& spec, std::string_view shown_name) {
  std::string meaning = spec.description;
  if (spec.dimension) {  // appended piece by piece: GCC 12 warns falsely (-Wrestrict) on " " + to_string(...) here
    meaning += ' ';
    meaning += std::to_string(spec.dimension);
    meaning += "D only.";
  }
  if (!spec.effects.empty()) {
    std::vector<std::string> quoted;
    for (const auto& e : spec.effects) quoted.push_back("`" + e + "`");
    meaning += " Used with effect " + join(quoted, " or ") + ".";
  }
  const std::string def = spec.default_text();
  const bool literal = spec.presence == Presence::defaulted && spec.type != T::table;
  out << "| `" << shown_name << "` | " << cell(spec.type_text()) << " | " << cell(spec.unit) << " | "
      << cell(literal ? code(def) : def) << " | " << cell(spec.accepted_text()) << " | " << cell(meaning) << " |\n";
}

}  // namespace

std::string scene_reference_markdown() {
  std::ostringstream out;
  struct Section {
    std::string prefix;  // schema parent of the keys listed
    std::string title;
  };
  const Section sections[] = {
      {"", "Top level"},
      {"target", "`[target]`"},
      {"material", "Material tables: entries of the materials file, and `[target.material]`"},
      {"impactor[]", "`[[impactor]]`"},
      {"contact", "`[contact]`"},
      {"numerics", "`[numerics]`"},
      {"rigid", "`[rigid]`"},
      {"output", "`[output]`"},
      {"end", "`[end]`"},
      {"stability", "`[stability]`"},
      {"sequence", "`[sequence]`"},
  };
  for (const Section& section : sections) {
    out << "### " << section.title << "\n\n";
    table_header(out);
    for (const KeySpec& spec : scene_schema()) {
      const std::string parent = spec.parent();
      const bool inside = section.prefix.empty() ? parent.empty()
                                                 : parent == section.prefix || parent.rfind(section.prefix + ".", 0) == 0;
      if (!inside) continue;
      const std::string shown = section.prefix.empty() ? spec.path : spec.path.substr(section.prefix.size() + 1);
      key_row(out, spec, shown);
    }
    out << "\n";
  }
  out << "### Effects\n\n| name | needs | what it switches on |\n|---|---|---|\n";
  for (const sph::EffectInfo& e : sph::kEffectTable) {
    // A short alias is what scenes write: shown first, the long name noted.
    const std::string_view shown = e.alias.empty() ? e.name : e.alias;
    const std::string_view needs = e.needs.empty() ? e.needs_key : e.needs;
    out << "| `" << shown << "` | " << code(needs) << " | " << e.meaning;
    if (!e.alias.empty()) out << " (alias: " << e.name << ")";
    out << " |\n";
  }
  out << "\n### Output fields\n\n| field | needs effect | unit / meaning |\n|---|---|---|\n";
  for (const OutputField& f : output_fields())
    out << "| `" << f.name << "` | " << code(f.effect) << " | " << f.meaning << " |\n";
  return out.str();
}

std::string with_generated_reference(std::string_view document) {
  const auto begin = document.find(reference_begin_marker);
  const auto end = document.find(reference_end_marker);
  if (begin == std::string_view::npos || end == std::string_view::npos || end < begin)
    throw std::invalid_argument("the document lacks the generated-reference markers");
  std::string out(document.substr(0, begin + reference_begin_marker.size()));
  out += "\n\n";
  out += scene_reference_markdown();
  out += document.substr(end);
  return out;
}

}  // namespace grit::scene
