#pragma once
// The scene schema: every key a scene (or a material entry) may hold, with its type, unit, default,
// accepted range and meaning, in ONE table. The loader validates against it and reads its defaults
// from it; the key reference in docs/scenes.md is generated from it (scene_reference_markdown), and a
// test checks that the committed document equals the generated text.
//
// Key paths are dotted; "impactor[]" stands for every entry of the [[impactor]] array, and
// "material." for a material table (an entry of the materials file, or a scene's [target.material]).
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace grit::scene {

enum class ValueType {
  boolean,
  integer,
  real,              // a TOML float or integer
  string,
  reals,             // array of reals; `length` says how many
  strings,           // array of strings, each from `accepted` (when not empty), no repeats
  material,          // a material name (string) or a material table
  length_unit,       // "m" | "mm" | "um", or a real > 0 (metres per file unit)
  angular_velocity,  // a real in 2D (about z), an array of 3 reals in 3D
  table,
  tables,            // array of tables ([[name]])
};

enum class Presence {
  required,   // must be given
  defaulted,  // default_value is the TOML literal used when the key is absent
  optional,   // absent means "not set"; default_value says, in words, what that means
  computed,   // absent: derived from other keys; default_value says how
};

// Accepted interval of a number (for arrays: of each component). Every number must be finite,
// except -inf where allow_minus_infinity.
struct NumberRange {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lower_open = false;  // lower < x instead of lower <= x
  bool upper_open = false;
  bool allow_minus_infinity = false;

  bool contains(double x) const noexcept;
  bool bounded() const noexcept;
  // "0 < cfl <= 1", "density > 0", "any finite value" (name = the key's last component).
  std::string text(std::string_view name) const;
};

struct KeySpec {
  std::string path;
  ValueType type = ValueType::real;
  std::string unit;  // SI; "-" for dimensionless numbers, "" for non-numbers
  Presence presence = Presence::defaulted;
  std::string default_value;
  NumberRange range;
  std::vector<std::string> accepted;  // strings (or string array elements); empty: any string
  int length = 0;                     // reals: 0 any length, -1 the scene's dimension D, n exactly n
  int dimension = 0;                  // 0: 2D and 3D; 2 or 3: only in scenes of that dimension
  std::vector<std::string> effects;   // used only when one of these effects is listed (empty: always)
  std::string description;

  std::string name() const;    // the last path component
  std::string parent() const;  // the path without the last component ("" at the top level)
  std::string type_text() const;      // "float", "array of D floats", ...
  std::string accepted_text() const;  // "0 < cfl <= 1", "one of: a, b", "" when anything of the type goes
  std::string default_text() const;   // "0.25", "required", or the words of an optional/computed key
};

// Every key, in the order of the reference document.
const std::vector<KeySpec>& scene_schema();
// The key at a schema path ("numerics.cfl", "impactor[].speed", "material.flow.A"), or nullptr.
const KeySpec* find_key(std::string_view path);
// The keys directly under a schema path ("" for the top level), in schema order.
std::vector<const KeySpec*> child_keys(std::string_view parent);

// Particle fields accepted in output.fields, and the effect each needs ("" for always present),
// as sph::Particles declares them.
struct OutputField {
  std::string_view name;
  std::string_view effect;
  std::string_view meaning;
  bool two_dimensional_only = false;  // the plane-strain out-of-plane deviator
};
std::span<const OutputField> output_fields();

// Markers around the generated part of docs/scenes.md.
// Physical bounds that catch typing slips before step 0 (docs/decisions.md): no solid is denser
// than 1e5 kg/m^3 (osmium: 22 590), and at 10 km/s no grain stays rigid and no penalty contact
// holds (erosion impacts are 1-1000 m/s, Taylor bars up to 400 m/s). The speed bound holds for the
// centre of mass and for the spin's surface speed |omega| R alike.
inline constexpr double kMaxDensity = 1e5;  // kg/m^3
inline constexpr double kMaxSpeed = 1e4;    // m/s
// An impact lasts microseconds and a step nanoseconds: one second of simulated time is 1e8-1e9
// steps, years of wall time, so a longer end is a slip too.
inline constexpr double kMaxSimulatedTime = 1.0;  // s

inline constexpr std::string_view reference_begin_marker =
    "<!-- BEGIN GENERATED KEY REFERENCE: edit cli/scene/schema_*.cpp, then run grit_scene_doc docs/scenes.md -->";
inline constexpr std::string_view reference_end_marker = "<!-- END GENERATED KEY REFERENCE -->";

// The generated key reference (markdown tables, one per section), without the markers.
std::string scene_reference_markdown();
// `document` with the text between the markers replaced by scene_reference_markdown(); throws
// std::invalid_argument when the markers are missing.
std::string with_generated_reference(std::string_view document);

}  // namespace grit::scene
