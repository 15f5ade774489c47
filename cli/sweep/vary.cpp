#include "cli/sweep/vary.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>

#include "cli/scene/toml_detail.hpp"
#include "cli/scene/uniform_draw.hpp"

namespace grit::sweep {

namespace {

constexpr const char* accepted_forms =
    "accepted: KEY=[v1, v2, ...] (TOML values), KEY=start:stop:step or KEY=uniform(low, high)";

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return "";
  const auto last = s.find_last_not_of(" \t");
  return std::string(s.substr(first, last - first + 1));
}

// A number as TOML reads it (integer or float), or nothing.
struct Number {
  double value = 0.0;
  bool integer = false;
  std::int64_t integer_value = 0;
};
std::optional<Number> parse_number(const std::string& text) {
  try {
    const toml::table t = toml::parse("v = " + text);
    const toml::node* v = t.get("v");
    if (const auto* i = v->as_integer()) return Number{static_cast<double>(i->get()), true, i->get()};
    if (const auto* f = v->as_floating_point()) return Number{f->get(), false, 0};
  } catch (const toml::parse_error&) {
  }
  return std::nullopt;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto at = text.find(separator, start);
    parts.push_back(trim(std::string_view(text).substr(start, at == std::string::npos ? std::string::npos : at - start)));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

}  // namespace

std::string real_text(double x) {
  toml::value<double> node(x);
  return scene::detail::canonical_value(node);
}

std::string value_label(const std::string& toml_text) {
  if (toml_text.empty() || toml_text.front() != '"') return toml_text;
  try {
    const toml::table t = toml::parse("v = " + toml_text);
    if (const auto* s = t.get("v")->as_string()) return s->get();
  } catch (const toml::parse_error&) {
  }
  return toml_text;
}

double uniform_draw(std::uint64_t bits, double low, double high) { return scene::uniform_draw(bits, low, high); }

Variation parse_variation(std::string_view spec_text) {
  Variation v;
  v.spec = std::string(spec_text);
  auto error = [&](const std::string& what) { return SweepError("--vary '" + v.spec + "': " + what + "; " + accepted_forms); };
  const auto equals = v.spec.find('=');
  if (equals == std::string::npos) throw error("no '='");
  v.key = trim(std::string_view(v.spec).substr(0, equals));
  const std::string values = trim(std::string_view(v.spec).substr(equals + 1));
  const bool key_ok = !v.key.empty() && std::all_of(v.key.begin(), v.key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
  if (!key_ok) throw error("'" + v.key + "' is not a scene key (a dotted path as in --set, e.g. impactor.0.theta_deg)");
  if (values.empty()) throw error("no values after '='");

  // A distribution: name(a, b).
  const auto open = values.find('(');
  if (open != std::string::npos && values.back() == ')' && values.front() != '[') {
    const std::string name = trim(std::string_view(values).substr(0, open));
    if (name != "uniform") throw error("unknown distribution '" + name + "'");
    const auto parts = split(values.substr(open + 1, values.size() - open - 2), ',');
    if (parts.size() != 2) throw error("uniform takes two numbers, low and high");
    const auto low = parse_number(parts[0]), high = parse_number(parts[1]);
    if (!low || !high) throw error("uniform(" + parts[0] + ", " + parts[1] + ") needs two numbers");
    if (!std::isfinite(low->value) || !std::isfinite(high->value) || !(low->value < high->value))
      throw error("uniform(low, high) needs finite low < high");
    v.kind = Variation::Kind::uniform;
    v.low = low->value;
    v.high = high->value;
    return v;
  }

  // A list of TOML values.
  if (values.front() == '[') {
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + values);
    } catch (const toml::parse_error& e) {
      throw error("not a TOML list (" + std::string(e.description()) + "); strings need quotes: [\"bullet\", \"ode\"]");
    }
    const toml::array* list = parsed.get("v")->as_array();
    if (!list) throw error("not a TOML list");
    if (list->empty()) throw error("the list is empty");
    for (const toml::node& element : *list) {
      if (element.is_table()) throw error("a table is not a value to vary (set its keys one by one)");
      std::string text = scene::detail::canonical_value(element);
      if (std::find(v.values.begin(), v.values.end(), text) != v.values.end())
        throw error("the value " + text + " appears twice");
      v.values.push_back(std::move(text));
    }
    v.kind = Variation::Kind::list;
    return v;
  }

  // A range start:stop:step.
  if (values.find(':') != std::string::npos) {
    const auto parts = split(values, ':');
    if (parts.size() != 3) throw error("a range has three numbers, start:stop:step");
    std::optional<Number> number[3];
    for (int k = 0; k < 3; ++k) {
      number[k] = parse_number(parts[k]);
      if (!number[k] || !std::isfinite(number[k]->value))
        throw error("'" + parts[k] + "' in the range is not a finite number");
    }
    const Number start = *number[0], stop = *number[1], step = *number[2];
    if (step.value == 0) throw error("the step is 0");
    if ((stop.value - start.value) * step.value < 0)
      throw error("the step " + parts[2] + " leads away from " + parts[1] + " (start:stop:step, step > 0 when stop > start)");
    // Number of steps that fit. The quotient carries a few ulps of rounding (0.3 / 0.1 =
    // 2.9999999999999996); 1e-9 of a step absorbs it, and no one means a stop that far inside.
    const double steps = std::floor((stop.value - start.value) / step.value + 1e-9);
    if (steps + 1 > static_cast<double>(max_runs))
      throw error("the range has " + std::to_string(static_cast<long long>(steps + 1)) + " values: at most " + std::to_string(max_runs));
    const auto n = static_cast<std::size_t>(steps);
    const bool integers = start.integer && stop.integer && step.integer;
    for (std::size_t i = 0; i <= n; ++i) {
      if (integers) {
        v.values.push_back(std::to_string(start.integer_value + static_cast<std::int64_t>(i) * step.integer_value));
        continue;
      }
      double x = start.value + static_cast<double>(i) * step.value;
      if (i == n && std::abs(x - stop.value) <= 1e-9 * std::abs(step.value)) x = stop.value;
      // Rounded to 15 significant digits (DBL_DIG): 7 x 0.1 = 0.7000000000000001 becomes 0.7, and
      // any value a person writes with up to 15 digits comes out exactly as written.
      char rounded[40];
      std::snprintf(rounded, sizeof rounded, "%.15g", x);
      v.values.push_back(real_text(std::strtod(rounded, nullptr)));
    }
    v.kind = Variation::Kind::range;
    return v;
  }

  throw error("'" + values + "' is not a list, a range or a distribution (one value: --set " + v.key + "=" + values +
              " or [" + values + "])");
}

}  // namespace grit::sweep
