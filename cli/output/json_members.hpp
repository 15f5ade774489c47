#pragma once
// Reads the members of one JSON object by key, naming the file and the key path in every error,
// so that a damaged or foreign file says exactly what is wrong and where:
//   FILE: key "impactors[0].speed": expected a number or null, found a string
//   FILE: key "material" is missing HINT
// Every error is an OutputError. summary.json's reader (cli/summary.cpp) and grit compare use it.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "cli/output/json_reader.hpp"

namespace grit::output {

class JsonMembers {
 public:
  // object must be a JSON object (else the error names `path`, or "the document" at the top).
  // hint follows "is missing" in the message of a missing key (e.g. what file was expected).
  JsonMembers(std::string file, const JsonValue& object, std::string path = "", std::string hint = "");

  const JsonValue& get(std::string_view key) const;
  const JsonValue* find(std::string_view key) const { return object_->find(key); }
  std::string string(std::string_view key) const;
  double number(std::string_view key) const;  // a number, or NaN for null
  bool boolean(std::string_view key) const;
  // A whole number from 0 to min(2^53, max): every such value is exact in a double.
  double whole_number(std::string_view key, double max) const;
  std::vector<std::string> strings(std::string_view key) const;
  // Exactly three numbers (or nulls: NaN), e.g. a vector (x, y, z).
  std::vector<double> numbers3(std::string_view key) const;
  const JsonValue& array(std::string_view key) const;
  JsonMembers object(std::string_view key) const;
  // The k-th element of the array member `key`, as an object.
  JsonMembers element(std::string_view key, std::size_t k) const;

  std::string full(std::string_view key) const;  // the key path of a member
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  [[noreturn]] void fail(const std::string& key_path, const std::string& expected, const JsonValue& found) const;

 private:
  std::string file_;
  const JsonValue* object_;
  std::string path_, hint_;
};

}  // namespace grit::output
