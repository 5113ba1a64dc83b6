// json.hpp: the wire format between the core and JavaScript. parseInputsJson reads one flat
// object of inputs (with NaN / Infinity / -Infinity as numbers, nested values read and reported
// as kind Other); jsonNumber writes the decimal text that reads back as the same double.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

#include "catalogue.hpp"
#include "wire.hpp"
#include "test_json_reader.hpp"
#include "test_util.hpp"

using namespace apsis;

namespace {

const InputValue* get(const JsonInputs& j, const std::string& key) {
  for (const auto& kv : j.inputs)
    if (kv.first == key) return &kv.second;
  return nullptr;
}

void expectRejected(const char* what, const std::string& text) {
  const JsonInputs j = parseInputsJson(text);
  EXPECT_FALSE(j.ok) << what << ": " << text.substr(0, 80);
  EXPECT_FALSE(j.error.empty()) << what;
  EXPECT_TRUE(j.inputs.empty()) << what << ": a failed parse returns no inputs";
}

}  // namespace

TEST(Json, PlainObject) {
  const JsonInputs j = parseInputsJson(R"( { "lat_deg" : 28.5, "az_deg": -90, "utc": "1992-08-20", "geodetic": true, "x": false, "y": null,
                                          "big": 1e300, "small": -2.5E-8 } )");
  ASSERT_TRUE(j.ok) << j.error;
  ASSERT_EQ(j.inputs.size(), 8u);
  EXPECT_EQ(j.inputs[0].first, "lat_deg");  // order kept
  EXPECT_EQ(get(j, "lat_deg")->kind, ValueKind::Number);
  EXPECT_EQ(get(j, "lat_deg")->number, 28.5);
  EXPECT_EQ(get(j, "az_deg")->number, -90.0);
  EXPECT_EQ(get(j, "utc")->kind, ValueKind::Text);
  EXPECT_EQ(get(j, "utc")->text, "1992-08-20");
  EXPECT_EQ(get(j, "geodetic")->kind, ValueKind::Bool);
  EXPECT_EQ(get(j, "geodetic")->number, 1.0);
  EXPECT_EQ(get(j, "x")->number, 0.0);
  EXPECT_EQ(get(j, "y")->kind, ValueKind::Null);
  EXPECT_EQ(get(j, "big")->number, 1e300);
  EXPECT_EQ(get(j, "small")->number, -2.5e-8);
  EXPECT_TRUE(parseInputsJson("{}").ok);
  EXPECT_TRUE(parseInputsJson("{}").inputs.empty());
}

TEST(Json, NaNAndInfinityTokens) {
  const JsonInputs j = parseInputsJson(R"({"a": NaN, "b": Infinity, "c": -Infinity})");
  ASSERT_TRUE(j.ok) << j.error;
  ASSERT_EQ(j.inputs.size(), 3u);
  EXPECT_EQ(get(j, "a")->kind, ValueKind::Number);
  EXPECT_TRUE(std::isnan(get(j, "a")->number));
  EXPECT_EQ(get(j, "b")->number, INFINITY);
  EXPECT_EQ(get(j, "c")->number, -INFINITY);
  // The core, not the transport, reports them: solve names the input.
  const JsonInputs in = parseInputsJson(R"({"lat_deg": NaN, "az_deg": 90})");
  ASSERT_TRUE(in.ok);
  const Solution s = solve("launch.inclination", in.inputs);
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(s.errorInput, "lat_deg");
  // Look-alikes are not numbers.
  expectRejected("nan lower case", R"({"a": nan})");
  expectRejected("Nan", R"({"a": Nan})");
  expectRejected("-NaN", R"({"a": -NaN})");
  expectRejected("Infinit", R"({"a": Infinit})");
  expectRejected("+Infinity", R"({"a": +Infinity})");
}

TEST(Json, NestedValuesAreKindOther) {
  const JsonInputs j = parseInputsJson(R"({"a": [1, 2, [3, {"x": "y"}]], "b": {"c": {"d": null}}, "e": [], "f": {}})");
  ASSERT_TRUE(j.ok) << j.error;
  for (const char* k : {"a", "b", "e", "f"}) {
    ASSERT_NE(get(j, k), nullptr) << k;
    EXPECT_EQ(get(j, k)->kind, ValueKind::Other) << k;
    EXPECT_FALSE(get(j, k)->text.empty()) << k << ": Other carries a short description";
  }
  // And solve reports it as the wrong kind of value, naming the input.
  const JsonInputs in = parseInputsJson(R"({"lat_deg": [28.5], "az_deg": 90})");
  ASSERT_TRUE(in.ok);
  const Solution s = solve("launch.inclination", in.inputs);
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(s.errorInput, "lat_deg");
}

TEST(Json, RejectsMalformedText) {
  expectRejected("empty", "");
  expectRejected("blank", "   ");
  expectRejected("not an object", "[1, 2]");
  expectRejected("a bare number", "42");
  expectRejected("unclosed object", R"({"a": 1)");
  expectRejected("unclosed string value", R"({"a": "abc})");
  expectRejected("unclosed key", R"({"a: 1})");
  expectRejected("trailing garbage", R"({"a": 1} x)");
  expectRejected("two objects", R"({"a": 1}{"b": 2})");
  expectRejected("trailing comma", R"({"a": 1,})");
  expectRejected("missing colon", R"({"a" 1})");
  expectRejected("missing value", R"({"a": })");
  expectRejected("unquoted key", R"({a: 1})");
  expectRejected("single quotes", R"({'a': 1})");
  expectRejected("bad number", R"({"a": 1.2.3})");
  expectRejected("lone minus", R"({"a": -})");
  expectRejected("plus sign", R"({"a": +1})");
  expectRejected("bad literal", R"({"a": nul})");
  expectRejected("bad literal true", R"({"a": tru})");
  expectRejected("unknown escape", R"({"a": "\x41"})");
  expectRejected("short unicode escape", R"({"a": "\u12"})");
  expectRejected("bad hex", R"({"a": "\u00zz"})");
  expectRejected("raw control character", std::string("{\"a\": \"x\ny\"}"));
  expectRejected("unclosed nested list", R"({"a": [1, 2})");
  expectRejected("unclosed nested object", R"({"a": {"b": 1})");
  expectRejected("nested list missing comma", R"({"a": [1 2]})");
}

TEST(Json, DeepNestingFailsCleanly) {
  // 1000 levels (and 200,000, still under the 1 MB limit) of nesting: an error, no crash.
  for (const int depth : {1000, 200000}) {
    const std::string closed = "{\"a\": " + std::string(depth, '[') + std::string(depth, ']') + "}";
    const JsonInputs j = parseInputsJson(closed);
    EXPECT_FALSE(j.ok) << depth;
    EXPECT_FALSE(j.error.empty()) << depth;
    const std::string open = "{\"a\": " + std::string(depth, '[');
    EXPECT_FALSE(parseInputsJson(open).ok) << depth;
    std::string objects = "{\"a\": ";
    for (int k = 0; k < depth; ++k) objects += "{\"b\": ";
    EXPECT_FALSE(parseInputsJson(objects).ok) << depth;
  }
  // Shallow nesting (a few levels) is fine.
  EXPECT_TRUE(parseInputsJson(R"({"a": [[[[1]]]]})").ok);
  // More than 1 MB of text is refused without reading it.
  const std::string huge = "{\"a\": \"" + std::string((1u << 20) + 10, 'x') + "\"}";
  EXPECT_FALSE(parseInputsJson(huge).ok);
}

TEST(Json, StringEscapes) {
  const JsonInputs j = parseInputsJson(R"({"e": "caf\u00e9", "a": "\u0041\u0042", "rocket": "\ud83d\ude80", "esc": "\"\\\/\b\f\n\r\t",
                                          "raw": "π ≥ 3", "lone": "\ud800x", "key\u00e9": 1})");
  ASSERT_TRUE(j.ok) << j.error;
  EXPECT_EQ(get(j, "e")->text, "caf\xc3\xa9");                 // U+00E9 as UTF-8
  EXPECT_EQ(get(j, "a")->text, "AB");
  EXPECT_EQ(get(j, "rocket")->text, "\xf0\x9f\x9a\x80");       // U+1F680 from a surrogate pair
  EXPECT_EQ(get(j, "esc")->text, "\"\\/\b\f\n\r\t");
  EXPECT_EQ(get(j, "raw")->text, "\xcf\x80 \xe2\x89\xa5 3");   // raw UTF-8 passes through
  EXPECT_EQ(get(j, "lone")->text, "\xef\xbf\xbdx");            // a lone surrogate becomes U+FFFD
  EXPECT_NE(get(j, "key\xc3\xa9"), nullptr);                   // escapes in keys too
}

TEST(Json, JsonStringRoundTrip) {
  // jsonString output is a standard JSON string that reads back (strict reader) as the text.
  for (const std::string& text : {std::string("plain"), std::string("quote \" backslash \\ slash /"), std::string("tab\tnew\nline\r"),
                                  std::string("\x01\x1f control"), std::string("caf\xc3\xa9 \xf0\x9f\x9a\x80"), std::string()}) {
    apsis_test::Json j;
    std::string err;
    ASSERT_TRUE(apsis_test::JsonReader::parse(jsonString(text), j, err)) << err << ": " << jsonString(text);
    EXPECT_EQ(j.kind, apsis_test::Json::Kind::String);
    EXPECT_EQ(j.text, text);
  }
}

TEST(Json, JsonNumberRoundTripsExactly) {
  // 100,000 random finite doubles from random bit patterns (every exponent, denormals
  // included) plus the edge values: strtod(jsonNumber(x)) == x exactly, and the text is a
  // standard JSON number (strict reader).
  apsis_test::Rng rng(111);
  apsis_test::Tally t;
  int notJson = 0;
  auto check = [&](double x) {
    const std::string s = jsonNumber(x);
    const double back = std::strtod(s.c_str(), nullptr);
    t.check(back == x ? 0.0 : 1.0, 0.0, s);
    apsis_test::Json j;
    std::string err;
    if (!apsis_test::JsonReader::parse(s, j, err) || j.kind != apsis_test::Json::Kind::Number || j.number != x) ++notJson;
  };
  for (int k = 0; k < 100000; ++k) {
    std::uint64_t bits = rng.g();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) continue;
    check(x);
  }
  for (double x : {0.0, -0.0, 1.0, -1.0, 0.1, 1.0 / 3.0, 2.0 / 3.0, 1e23, 5e-324, -5e-324, 2.2250738585072014e-308,
                   2.2250738585072009e-308, 1.7976931348623157e308, -1.7976931348623157e308, 9007199254740993.0,
                   152.57878785165767, 6373.248572470136, 398600.4418})
    check(x);
  EXPECT_TALLY(t);
  EXPECT_EQ(notJson, 0);
  // Short where short reads back: 0.1 is "0.1", 0 is "0", 1e23 needs no 17 digits.
  EXPECT_EQ(jsonNumber(0.1), "0.1");
  EXPECT_EQ(jsonNumber(0.0), "0");
  EXPECT_EQ(jsonNumber(28.5), "28.5");
  EXPECT_LE(jsonNumber(1e23).size(), 6u);
  // Non-finite numbers are never written as numbers.
  EXPECT_EQ(jsonNumber(NAN), "null");
  EXPECT_EQ(jsonNumber(INFINITY), "null");
  EXPECT_EQ(jsonNumber(-INFINITY), "null");
}

TEST(Json, JsonNumberIsShortestForNormalNumbers) {
  // Header: "the shortest decimal text that reads back as x". For 20,000 random normal
  // doubles, the number of significant digits equals the fewest (1..17) that read back.
  apsis_test::Rng rng(112);
  apsis_test::Tally t;
  for (int k = 0; k < 20000; ++k) {
    const double x = rng.sign() * rng.logUniform(-300, 300) * (rng.coin() ? 1.0 : std::round(rng.uniform(1, 1000)) / 1000.0);
    if (!std::isnormal(x)) continue;
    int fewest = 17;
    char buf[40];
    for (int p = 1; p <= 17; ++p) {
      std::snprintf(buf, sizeof buf, "%.*g", p, x);
      if (std::strtod(buf, nullptr) == x) { fewest = p; break; }
    }
    std::snprintf(buf, sizeof buf, "%.*g", fewest, x);
    t.check(std::fabs(static_cast<double>(jsonNumber(x).size()) - static_cast<double>(std::strlen(buf))), 0.0, jsonNumber(x) + " vs " + buf);
  }
  EXPECT_TALLY(t);
}

TEST(Json, SolutionJsonCarriesOutputsExactly) {
  // The solution's JSON gives back every output exactly (read with the strict reader).
  const Solution s = solve("orbit.from_state", findProblem("orbit.from_state")->example);
  ASSERT_TRUE(s.ok);
  apsis_test::Json j;
  std::string err;
  ASSERT_TRUE(apsis_test::JsonReader::parse(solutionToJson(s), j, err)) << err;
  const apsis_test::Json& outs = j.at("outputs");
  ASSERT_EQ(outs.members.size(), s.outputs.size());
  for (const auto& kv : s.outputs) EXPECT_EQ(outs.at(kv.first).number, kv.second) << kv.first;
  // An error's JSON names the input (or null for an unknown problem).
  const Solution bad = solve("launch.inclination", {{"lat_deg", InputValue::num(NAN)}, {"az_deg", InputValue::num(90)}});
  ASSERT_TRUE(apsis_test::JsonReader::parse(solutionToJson(bad), j, err)) << err;
  EXPECT_EQ(j.at("error").at("input").text, "lat_deg");
  const Solution unknown = solve("no.such", {});
  ASSERT_TRUE(apsis_test::JsonReader::parse(solutionToJson(unknown), j, err)) << err;
  EXPECT_EQ(j.at("error").at("input").kind, apsis_test::Json::Kind::Null);
}

TEST(Json, AStepsTableCrossesExactly) {
  // An iteration's table (Request::table) as "table": {"columns": [...], "rows": [[...], ...]},
  // every cell exact; a step without one has no "table" key.
  const Solution s = solve("orbit.lambert", findProblem("orbit.lambert")->example);
  ASSERT_TRUE(s.ok);
  apsis_test::Json j;
  std::string err;
  ASSERT_TRUE(apsis_test::JsonReader::parse(solutionToJson(s), j, err)) << err;
  const auto& steps = j.at("steps").items;
  ASSERT_EQ(steps.size(), s.steps.size());
  std::size_t tables = 0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const Step& st = s.steps[k];
    const apsis_test::Json* t = steps[k].find("table");
    ASSERT_EQ(t != nullptr, !st.columns.empty()) << st.title;
    if (t == nullptr) continue;
    ++tables;
    const auto& cols = t->at("columns").items;
    ASSERT_EQ(cols.size(), st.columns.size());
    for (std::size_t c = 0; c < cols.size(); ++c) EXPECT_EQ(cols[c].text, st.columns[c]);
    const auto& rows = t->at("rows").items;
    ASSERT_EQ(rows.size() * cols.size(), st.cells.size());
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (std::size_t c = 0; c < cols.size(); ++c) EXPECT_EQ(rows[r].items.at(c).number, st.cells[r * cols.size() + c]) << r << "," << c;
  }
  EXPECT_EQ(tables, 1u);
}
