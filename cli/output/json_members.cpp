#include "cli/output/json_members.hpp"

#include <cmath>
#include <utility>

#include "cli/output/error.hpp"

namespace grit::output {

JsonMembers::JsonMembers(std::string file, const JsonValue& object, std::string path, std::string hint)
    : file_(std::move(file)), object_(&object), path_(std::move(path)), hint_(std::move(hint)) {
  if (!object.is_object()) {
    if (path_.empty()) throw OutputError(file_ + ": the document: expected an object, found " + JsonValue::type_name(object.type()));
    fail(path_, "expected an object", object);
  }
}

std::string JsonMembers::full(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void JsonMembers::fail(const std::string& key_path, const std::string& expected, const JsonValue& found) const {
  throw OutputError(file_ + ": key \"" + key_path + "\": " + expected + ", found " + JsonValue::type_name(found.type()));
}

const JsonValue& JsonMembers::get(std::string_view key) const {
  const JsonValue* v = object_->find(key);
  if (!v) throw OutputError(file_ + ": key \"" + full(key) + "\" is missing" + (hint_.empty() ? "" : " " + hint_));
  return *v;
}

std::string JsonMembers::string(std::string_view key) const {
  const JsonValue& v = get(key);
  if (!v.is_string()) fail(full(key), "expected a string", v);
  return v.as_string();
}

double JsonMembers::number(std::string_view key) const {
  const JsonValue& v = get(key);
  if (!v.is_number() && !v.is_null()) fail(full(key), "expected a number or null", v);
  return v.number_or_nan();
}

bool JsonMembers::boolean(std::string_view key) const {
  const JsonValue& v = get(key);
  if (!v.is_boolean()) fail(full(key), "expected true or false", v);
  return v.as_bool();
}

double JsonMembers::whole_number(std::string_view key, double max) const {
  const JsonValue& v = get(key);
  const double top = std::min(0x1p53, max);
  const double x = v.is_number() ? v.as_number() : std::nan("");
  if (!(x >= 0) || x != std::floor(x) || x > top)
    fail(full(key), "expected a whole number from 0 to " + std::to_string(static_cast<long long>(top)), v);
  return x;
}

std::vector<std::string> JsonMembers::strings(std::string_view key) const {
  const JsonValue& v = array(key);
  std::vector<std::string> out;
  for (const JsonValue& item : v.items()) {
    if (!item.is_string()) fail(full(key), "expected an array of strings", v);
    out.push_back(item.as_string());
  }
  return out;
}

std::vector<double> JsonMembers::numbers3(std::string_view key) const {
  const JsonValue& v = get(key);
  bool ok = v.is_array() && v.size() == 3;
  for (std::size_t k = 0; ok && k < 3; ++k) ok = v[k].is_number() || v[k].is_null();
  if (!ok) fail(full(key), "expected 3 numbers (x, y, z)", v);
  return {v[0].number_or_nan(), v[1].number_or_nan(), v[2].number_or_nan()};
}

const JsonValue& JsonMembers::array(std::string_view key) const {
  const JsonValue& v = get(key);
  if (!v.is_array()) fail(full(key), "expected an array", v);
  return v;
}

JsonMembers JsonMembers::object(std::string_view key) const { return JsonMembers(file_, get(key), full(key), hint_); }

JsonMembers JsonMembers::element(std::string_view key, std::size_t k) const {
  return JsonMembers(file_, array(key)[k], full(key) + "[" + std::to_string(k) + "]", hint_);
}

}  // namespace grit::output
