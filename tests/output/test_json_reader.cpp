// The JSON reader: what JsonWriter writes reads back exactly (numbers bit-identical, the sign of
// zero, integers beyond 2^53, escapes, null for NaN); RFC 8259 grammar errors name the byte offset,
// line and column and what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "cli/output/error.hpp"
#include "cli/output/json_reader.hpp"
#include "cli/output/json_writer.hpp"
#include "tests/support/temp_dir.hpp"

namespace grit::output {
namespace {
using testing::TempDir;

const std::vector<double> awkward_numbers = {0.1, -0.0, 1.0 / 3.0, 6.02214076e23, 5e-324, 1.7976931348623157e308,
                                             -2.2250738585072014e-308, 12345678901234567.0, 1e-5, 100.0, 0.0};
const std::string tricky = "quote \" backslash \\ newline \n tab \t bell \x07 cr \r unicode \xc3\xa9";

TEST(JsonReader, RoundTripOfJsonWriterOutput) {
  JsonWriter json;
  json.begin_object();
  json.member("tricky", tricky);
  json.member("steps", 123456789012LL).member("big", 9007199254740993LL).member("negative", -7);
  json.member("converged", true).member("failed", false);
  json.member("nan", std::nan("")).member("inf", -std::numeric_limits<double>::infinity());
  json.key("empty_object").begin_object().end_object();
  json.key("empty_array").begin_array().end_array();
  json.key("numbers").begin_array();
  for (double x : awkward_numbers) json.value(x);
  json.end_array();
  json.key("impactors").begin_array();
  json.begin_object().member("name", "impactor_0").member("speed", 40.0).key("theta_deg").null().end_object();
  json.end_array();
  json.end_object();

  const JsonValue d = parse_json(json.str());
  ASSERT_TRUE(d.is_object());
  EXPECT_EQ(d.keys(), (std::vector<std::string>{"tricky", "steps", "big", "negative", "converged", "failed", "nan",
                                                 "inf", "empty_object", "empty_array", "numbers", "impactors"}));
  EXPECT_EQ(d.find("tricky")->as_string(), tricky);
  EXPECT_EQ(d.find("steps")->as_integer(), 123456789012LL);
  // 2^53 + 1 is not a double: the token keeps it exact.
  EXPECT_EQ(d.find("big")->as_integer(), 9007199254740993LL);
  EXPECT_EQ(d.find("negative")->as_integer(), -7);
  EXPECT_TRUE(d.find("converged")->as_bool());
  EXPECT_FALSE(d.find("failed")->as_bool());
  EXPECT_TRUE(d.find("nan")->is_null());
  EXPECT_TRUE(std::isnan(d.find("nan")->number_or_nan()));
  EXPECT_TRUE(d.find("inf")->is_null());
  EXPECT_TRUE(d.find("empty_object")->is_object());
  EXPECT_EQ(d.find("empty_object")->size(), 0u);
  EXPECT_TRUE(d.find("empty_array")->is_array());
  EXPECT_EQ(d.find("empty_array")->size(), 0u);
  const JsonValue& numbers = *d.find("numbers");
  ASSERT_EQ(numbers.size(), awkward_numbers.size());
  for (std::size_t k = 0; k < awkward_numbers.size(); ++k) {
    EXPECT_EQ(numbers[k].as_number(), awkward_numbers[k]) << numbers[k].number_text();
    EXPECT_EQ(std::signbit(numbers[k].as_number()), std::signbit(awkward_numbers[k])) << numbers[k].number_text();
  }
  const JsonValue& impactor = (*d.find("impactors"))[0];
  EXPECT_EQ(impactor.find("name")->as_string(), "impactor_0");
  EXPECT_EQ(impactor.find("speed")->as_number(), 40.0);
  EXPECT_TRUE(std::isnan(impactor.find("theta_deg")->number_or_nan()));
  EXPECT_EQ(impactor.find("missing"), nullptr);
}

TEST(JsonReader, EscapesAndUnicode) {
  EXPECT_EQ(parse_json(R"("\u00e9\u20ac\ud83d\ude00\/\b\f")").as_string(),
            "\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80/\b\f");
  EXPECT_EQ(parse_json(R"("\u0000")").as_string(), std::string(1, '\0'));
  EXPECT_EQ(parse_json(" \t\r\n 12.5e-1 \n").as_number(), 1.25);
  EXPECT_EQ(parse_json("-0").as_number(), 0.0);
  EXPECT_TRUE(std::signbit(parse_json("-0").as_number()));
  EXPECT_EQ(parse_json("1E+2").as_number(), 100.0);
}

TEST(JsonReader, TypeMisuseThrowsLogicError) {
  const JsonValue v = parse_json(R"({"a": "text", "b": 1.5})");
  EXPECT_THROW(v.find("a")->as_number(), std::logic_error);
  EXPECT_THROW(v.find("b")->as_string(), std::logic_error);
  EXPECT_THROW(v.find("b")->as_integer(), std::logic_error);  // 1.5 is no integer
  EXPECT_THROW(v.find("a")->number_or_nan(), std::logic_error);
  EXPECT_EQ(v.find("a")->find("x"), nullptr);
}

struct BadCase {
  std::string text;
  std::size_t offset;
  std::string says;
};

TEST(JsonReader, GrammarErrorsNameOffsetAndWhatWasExpected) {
  const std::vector<BadCase> cases = {
      {"", 0, "expected a value"},
      {"[1,]", 3, "expected a value"},
      {R"({"a":1,})", 7, "expected a key"},
      {"{1:2}", 1, "expected a key"},
      {"01", 0, "leading zero"},
      {"1.", 2, "digit after the decimal point"},
      {".5", 0, "expected a value"},
      {"1e", 2, "digit in the exponent"},
      {"-", 1, "digit after '-'"},
      {"+1", 0, "expected a value"},
      {"[1 2]", 3, "expected ',' or ']'"},
      {R"({"a":1 "b":2})", 7, "expected ',' or '}'"},
      {R"({"a" 1})", 5, "expected ':'"},
      {R"("abc)", 0, "unterminated string"},
      {"\"a\tb\"", 2, "control character"},
      {R"("\x")", 1, "unknown escape"},
      {R"("\u12g4")", 5, "hex digit"},
      {R"("\ud800")", 1, "high surrogate"},
      {R"("\udc00")", 1, "unpaired low surrogate"},
      {R"({"a":1,"a":2})", 7, "duplicate key \"a\""},
      {"1e400", 0, "outside the range of a double"},
      {"nul", 0, "expected a value"},
      {"NaN", 0, "expected a value"},
      {"[1] x", 4, "unexpected text after the JSON value"},
      {"[", 1, "found the end of the text"},
      {std::string(300, '['), 256, "nesting deeper than 256 levels"},
  };
  for (const BadCase& c : cases) {
    try {
      parse_json(c.text);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const JsonError& e) {
      EXPECT_EQ(e.offset(), c.offset) << c.text << " -> " << e.what();
      EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << c.text << " -> " << e.what();
      EXPECT_NE(std::string(e.what()).find("byte offset " + std::to_string(c.offset)), std::string::npos) << e.what();
    }
  }
}

TEST(JsonReader, LineAndColumnCountFromOne) {
  try {
    parse_json("{\n  \"a\": tru\n}");
    FAIL() << "accepted";
  } catch (const JsonError& e) {
    EXPECT_EQ(e.line(), 2u);
    EXPECT_EQ(e.column(), 8u);
    EXPECT_EQ(e.offset(), 9u);
    EXPECT_EQ(std::string(e.what()).rfind("line 2, column 8 (byte offset 9): expected a value", 0), 0u) << e.what();
  }
}

TEST(JsonReader, FileErrorsNameTheFile) {
  TempDir dir;
  EXPECT_THROW(read_json_file(dir / "missing.json"), OutputError);
  try {
    read_json_file(dir / "missing.json");
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.json"), std::string::npos);
  }
  std::ofstream(dir / "bad.json") << "{\n  \"speed\": 40.0,\n}\n";
  try {
    read_json_file(dir / "bad.json");
    FAIL() << "accepted";
  } catch (const JsonError& e) {
    const std::string expected = (dir / "bad.json").string() + ":3:1 (byte offset 19): expected a key";
    EXPECT_EQ(std::string(e.what()).rfind(expected, 0), 0u) << e.what();
  }
  JsonWriter json;
  json.begin_array().value(2.5).end_array();
  write_json_file(dir / "good.json", json);
  EXPECT_EQ(read_json_file(dir / "good.json")[0].as_number(), 2.5);
}

}  // namespace
}  // namespace grit::output
