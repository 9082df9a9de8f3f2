// The one JSON parser of the data files (lib/puma560/io/strict_json.hpp): what
// nlohmann::json::parse accepts silently (a repeated key, bytes after a NUL) and what would cost
// memory or stack (deep nesting) is an error naming the origin, and the key path for a repeated
// key.
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "puma560/io/strict_json.hpp"
#include "support/error_message.hpp"

namespace puma {
namespace {

// The error message for `text` ("" when it parses).
std::string error_of(const std::string& text) {
  return puma::testing::error_message<std::invalid_argument>(
      [&] { (void)io::parse_strict_json<std::invalid_argument>(text, "f.json"); });
}

TEST(StrictJson, ARepeatedKeyIsAnErrorNamingItsPath) {
  EXPECT_EQ(error_of(R"({"a": 1, "a": 2})"), "f.json: key 'a': duplicate key");
  EXPECT_EQ(error_of(R"({"joints": [{}, {}, {"dh": {"a_prev_m": 0.4318, "d_m": 0,
                        "a_prev_m": 0.5}}]})"),
            "f.json: key 'joints[2].dh.a_prev_m': duplicate key");
  EXPECT_EQ(error_of(R"({"x": [[1, 2], [3, {"k": 1, "k": 1}]]})"),
            "f.json: key 'x[1][1].k': duplicate key");
  // The same key in sibling or nested objects is not repeated.
  EXPECT_EQ(error_of(R"({"a": {"a": 1}, "b": [{"a": 1}, {"a": 2}], "c": {"b": {"a": 3}}})"), "");
}

TEST(StrictJson, ANulByteIsAnErrorNotTheEndOfTheInput) {
  // nlohmann's lexer reads NUL as the end of the input: the bytes after it were ignored.
  EXPECT_NO_THROW((void)nlohmann::json::parse(std::string("{\"a\": 1}\0garbage", 16)));
  EXPECT_EQ(error_of(std::string("{\"a\": 1}\0garbage", 16)),
            "f.json: not valid JSON: a NUL byte at byte 8");
  EXPECT_NE(error_of(std::string("{\"a\": \"x\0y\"}", 12)).find("NUL byte at byte 8"),
            std::string::npos);
}

TEST(StrictJson, TrailingGarbageAndSyntaxErrorsAreNotValidJson) {
  EXPECT_NE(error_of(R"({"a": 1} {"a": 2})").find("f.json: not valid JSON"), std::string::npos);
  EXPECT_NE(error_of(R"({"a": 1,})").find("f.json: not valid JSON"), std::string::npos);
  EXPECT_NE(error_of(R"({"a": 1e999})").find("f.json: not valid JSON"), std::string::npos);
  EXPECT_NE(error_of("").find("f.json: not valid JSON"), std::string::npos);
}

TEST(StrictJson, NestingBeyond64LevelsIsAnError) {
  const auto nested = [](int n) { return std::string(n, '[') + std::string(n, ']'); };
  EXPECT_EQ(error_of(nested(io::kMaxJsonDepth)), "");
  EXPECT_EQ(error_of(nested(io::kMaxJsonDepth + 1)),
            "f.json: not valid JSON: nested deeper than 64 levels");
  EXPECT_NE(error_of(nested(100000)).find("nested deeper"), std::string::npos);
}

TEST(StrictJson, OrderedJsonKeepsTheFilesOrder) {
  const auto j = io::parse_strict_json<std::invalid_argument, nlohmann::ordered_json>(
      R"({"b": 1, "a": 2})", "f.json");
  EXPECT_EQ(j.begin().key(), "b");
  EXPECT_THROW((io::parse_strict_json<std::invalid_argument, nlohmann::ordered_json>(
                   R"({"b": 1, "b": 2})", "f.json")),
               std::invalid_argument);
}

}  // namespace
}  // namespace puma
