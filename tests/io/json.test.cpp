// SPDX-License-Identifier: MIT
// JsonObject output: member order, string escaping, numbers that read back exactly.
#include "silt/io/json.hpp"

#include <catch2/catch.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <system_error>
#include <vector>

using silt::io::JsonObject;

namespace {

/// The number written after `"key": ` in a dump() (one member a line), read with from_chars.
double number_after(const std::string& text, const std::string& key) {
  const std::string marker = "\"" + key + "\": ";
  const std::size_t at = text.find(marker);
  REQUIRE(at != std::string::npos);
  const char* begin = text.data() + at + marker.size();
  const char* end = text.data() + text.find_first_of(",\n", at + marker.size());
  double value = 0;
  const auto result = std::from_chars(begin, end, value);
  REQUIRE(result.ec == std::errc{});
  REQUIRE(result.ptr == end);
  return value;
}

}  // namespace

TEST_CASE("JsonObject dumps members in insertion order, pretty-printed") {
  JsonObject inner;
  inner.set("x", 1).set("y", 2.5);
  JsonObject json;
  json.set("zeta", true).set("alpha", "text").set("inner", inner).set("empty", JsonObject{});
  json.set("list", std::vector<double>{0.5, -1, 2});
  json.set("alpha", false);  // setting again keeps the position
  CHECK(json.size() == 5);
  CHECK(json.contains("inner"));
  CHECK_FALSE(json.contains("x"));
  CHECK(json.dump() ==
        "{\n"
        "  \"zeta\": true,\n"
        "  \"alpha\": false,\n"
        "  \"inner\": {\n"
        "    \"x\": 1,\n"
        "    \"y\": 2.5\n"
        "  },\n"
        "  \"empty\": {},\n"
        "  \"list\": [0.5, -1, 2]\n"
        "}\n");
  CHECK(JsonObject{}.dump() == "{}\n");
}

TEST_CASE("JsonObject escapes strings") {
  const std::string nasty =
      std::string("quote\" backslash\\ slash/ nl\n tab\t cr\r ") + '\x01' + " \x1f utf8 \xc3\xa9";
  JsonObject json;
  json.set("s", nasty).set("key \"quoted\"", std::string_view("v")).set("c", "literal");
  const std::string text = json.dump();
  CHECK(text.find(R"("quote\" backslash\\ slash/ nl\n tab\t cr\r \u0001 \u001f utf8 )") !=
        std::string::npos);
  CHECK(text.find("\xc3\xa9\"") != std::string::npos);             // UTF-8 passes through unchanged
  CHECK(text.find_first_of("\t\r\x01\x1f") == std::string::npos);  // no raw control characters
  CHECK(text.find(R"("key \"quoted\"": "v")") != std::string::npos);
  CHECK(text.find(R"("c": "literal")") != std::string::npos);
}

TEST_CASE("numbers round-trip exactly through dump") {
  // Exact equality is the point here: the text must read back to the very same double.
  const std::vector<double> values = {0.1,
                                      1.0 / 3.0,
                                      -2.5e17,
                                      1e-300,
                                      6.02214076e23,
                                      std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::denorm_min(),
                                      std::nextafter(1.0, 2.0),
                                      0.0};
  JsonObject json;
  for (std::size_t i = 0; i < values.size(); ++i) json.set("v" + std::to_string(i), values[i]);
  const std::string text = json.dump();
  for (std::size_t i = 0; i < values.size(); ++i) {
    CHECK(number_after(text, "v" + std::to_string(i)) == values[i]);
  }
  JsonObject small;
  small.set("f", 0.1F).set("d", 0.25);
  CHECK(small.dump().find("\"f\": 0.1,") != std::string::npos);  // float written as float
}

TEST_CASE("integers are written exactly") {
  JsonObject json;
  json.set("i", -42).set("l", 1234567890123L).set("z", std::size_t{7});
  json.set("max", std::numeric_limits<std::int64_t>::max());
  json.set("umax", std::numeric_limits<std::uint64_t>::max());
  const std::string text = json.dump();
  CHECK(text.find("\"max\": 9223372036854775807") != std::string::npos);
  CHECK(text.find("\"umax\": 18446744073709551615") != std::string::npos);
  CHECK(text.find("\"i\": -42,") != std::string::npos);
  CHECK(text.find("\"l\": 1234567890123,") != std::string::npos);
  CHECK(text.find("\"z\": 7,") != std::string::npos);
}

TEST_CASE("NaN and infinities are written as null") {
  JsonObject json;
  json.set("nan", std::nan("")).set("inf", std::numeric_limits<double>::infinity());
  json.set("list", std::vector<double>{1, -std::numeric_limits<double>::infinity()});
  const std::string text = json.dump();
  CHECK(text.find("\"nan\": null") != std::string::npos);
  CHECK(text.find("\"inf\": null") != std::string::npos);
  CHECK(text.find("[1, null]") != std::string::npos);
}
