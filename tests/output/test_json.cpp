// summary.json: python3's json module parses what JsonWriter writes, numbers round-trip exactly,
// NaN and Inf become null, misuse throws.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "cli/output/json_writer.hpp"
#include "tests/support/python.hpp"
#include "tests/support/temp_dir.hpp"

namespace grit::output {
namespace {
using testing::TempDir;

const std::vector<double> awkward_numbers = {0.1, -0.0, 1.0 / 3.0, 6.02214076e23, 5e-324, 1.7976931348623157e308,
                                             -2.2250738585072014e-308, 12345678901234567.0, 1e-5, 100.0};

JsonWriter summary() {
  JsonWriter json;
  json.begin_object();
  json.member("grit_version", "0.1.0");
  json.member("tricky", std::string("quote \" backslash \\ newline \n tab \t bell \x07 unicode \xc3\xa9"));
  json.member("steps", 123456789012LL);
  json.member("particles", std::size_t{4000000000u});
  json.member("negative", -7);
  json.member("converged", true);
  json.member("nan", std::nan(""));
  json.member("inf", std::numeric_limits<double>::infinity());
  json.key("empty_object").begin_object().end_object();
  json.key("empty_array").begin_array().end_array();
  json.key("numbers").begin_array();
  for (double x : awkward_numbers) json.value(x);
  json.end_array();
  json.key("impactors").begin_array();
  json.begin_object().member("name", "impactor_0").member("rebound_speed", 42.5).key("missing").null().end_object();
  json.end_array();
  json.end_object();
  return json;
}

TEST(Json, PythonParsesWhatItWritesAndNumbersRoundTrip) {
  if (!testing::python_has("json")) GTEST_SKIP() << "no /usr/bin/python3";
  TempDir dir;
  write_json_file(dir / "summary.json", summary());
  // Python re-prints each number with repr (shortest round trip); C++ parses it back.
  const std::string script =
      "import json, sys\n"
      "d = json.load(open(sys.argv[1]))\n"
      "assert d['grit_version'] == '0.1.0'\n"
      "assert d['tricky'] == 'quote \" backslash \\\\ newline \\n tab \\t bell \\x07 unicode \\u00e9', repr(d['tricky'])\n"
      "assert d['steps'] == 123456789012 and d['particles'] == 4000000000 and d['negative'] == -7\n"
      "assert d['converged'] is True and d['nan'] is None and d['inf'] is None\n"
      "assert d['empty_object'] == {} and d['empty_array'] == []\n"
      "assert d['impactors'][0] == {'name': 'impactor_0', 'rebound_speed': 42.5, 'missing': None}\n"
      "print(' '.join(repr(x) for x in d['numbers']))\n";
  std::ofstream(dir / "check.py") << script;
  std::string output;
  const int status = testing::run_command(std::string(testing::system_python) + " " + (dir / "check.py").string() +
                                              " " + (dir / "summary.json").string(),
                                          output);
  ASSERT_EQ(status, 0) << output;
  std::istringstream in(output);
  for (double expected : awkward_numbers) {
    std::string token;
    ASSERT_TRUE(in >> token);
    const double parsed = std::strtod(token.c_str(), nullptr);
    EXPECT_EQ(std::signbit(parsed), std::signbit(expected)) << token;
    EXPECT_EQ(parsed, expected) << token;
  }
}

TEST(Json, NonFiniteNumbersAreNullAndEscapesAreJson) {
  JsonWriter json;
  json.begin_array().value(std::nan("")).value(-std::numeric_limits<double>::infinity()).value(1.5).end_array();
  EXPECT_EQ(json.str(), "[\n  null,\n  null,\n  1.5\n]");
  std::string out;
  append_json_string(out, std::string("a\x01\x1f\"\\/", 6));
  EXPECT_EQ(out, "\"a\\u0001\\u001f\\\"\\\\/\"");
}

TEST(Json, MisuseThrows) {
  EXPECT_THROW(JsonWriter().begin_object().value(1.0), std::logic_error);  // value without a key
  EXPECT_THROW(JsonWriter().begin_array().key("k"), std::logic_error);     // key in an array
  EXPECT_THROW(JsonWriter().begin_array().end_object(), std::logic_error);
  EXPECT_THROW(JsonWriter().begin_object().key("a").end_object(), std::logic_error);  // dangling key
  EXPECT_THROW(JsonWriter().value(1.0).value(2.0), std::logic_error);                 // two documents
  JsonWriter open;
  open.begin_object();
  EXPECT_THROW(open.str(), std::logic_error);
}

}  // namespace
}  // namespace grit::output
