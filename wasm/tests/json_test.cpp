// The core's JSON reader (src/json.h) against nlohmann/json, which it replaced in the core: the same
// documents accepted and refused, the same values (types, bits, key order, repeated keys).
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "json.h"
#include "test_support.h"

using phago::Json;

namespace {

nlohmann::json toNlohmann(const Json& j) {
  switch (j.type()) {
  case Json::Type::Boolean: return j.get<bool>();
  case Json::Type::Integer: return j.get<int64_t>();
  case Json::Type::Unsigned: return j.get<uint64_t>();
  case Json::Type::Float: return j.get<double>();
  case Json::Type::String: return j.get<std::string>();
  case Json::Type::Array: {
    nlohmann::json a = nlohmann::json::array();
    for (const Json& e : j) a.push_back(toNlohmann(e));
    return a;
  }
  case Json::Type::Object: {
    nlohmann::json o = nlohmann::json::object();
    for (auto it = j.begin(); it != j.end(); ++it) o[it.key()] = toNlohmann(*it);
    return o;
  }
  default: return nullptr;
  }
}

// Both accept or both refuse; accepted, both read the same tree (dump shows number types,
// float bits to 17 digits, key order).
void expectAgrees(const std::string& text) {
  const Json ours = Json::parse(text.data(), text.size());
  const nlohmann::json theirs = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  ASSERT_EQ(ours.is_discarded(), theirs.is_discarded()) << "text: " << text;
  if (theirs.is_discarded()) return;
  EXPECT_EQ(toNlohmann(ours).dump(), theirs.dump()) << "text: " << text;
}

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace

TEST(Json, AgreesWithNlohmannOnEdgeCases) {
  const char* cases[] = {
      "", " ", "{}", "[]", "null", "true", "false", "nul", "tru", "falsey", "0", "-0", "01", "-01", "1.", "1.5",
      "-1.5e-3", "1E+2", "1e", "1e+", ".5", "+1", "-", "18446744073709551615", "18446744073709551616",
      "-9223372036854775808", "-9223372036854775809", "9223372036854775808", "1e308", "1e309", "-1e400", "4.9e-324",
      "1e-400", "0.1", "123456789012345678901234567890", "\"\"", "\"a\\\"b\\\\c\\/d\\b\\f\\n\\r\\t\"", "\"\\u0041\\u00e9\"",
      "\"\\u0000\"", "\"\\ud83d\\ude00\"", "\"\\ud83d\"", "\"\\ude00\"", "\"\\ud83dx\"", "\"\\u12\"", "\"\\x\"", "\"abc",
      "\"tab\there\"", "\"\xc3\xa9\"", "\"\xc3\"", "\"\xc0\x80\"", "\"\xed\xa0\x80\"", "\"\xf4\x90\x80\x80\"",
      "\"\xe0\x9f\xbf\"", "\"\xf0\x8f\xbf\xbf\"", "\"\xef\xbf\xbf\"", "\"\xf4\x8f\xbf\xbf\"", "\"\xff\"",
      "\xef\xbb\xbf{}", "\xef\xbb{}", "\xef", "{\"a\":1,}", "[1,]", "[1 2]", "{\"a\" 1}", "{a:1}", "{\"a\":}", "{,}",
      "[,1]", "{\"b\":1,\"a\":2}", "{\"a\":1,\"a\":2}", "{\"a\":1,\"b\":2,\"a\":3}", "{\"\":0}", "{\"\xc3\xa9\":1,\"z\":2}",
      " \t\r\n[ 1 , { \"x\" : [ ] } ] \n", "[1]x", "{} {}", "[[[[]]]]", "{\"a\":{\"b\":{\"c\":[1,2,{\"d\":null}]}}}",
      "// c\n{}", "/* c */{}", "[1e2]", "[-0.0]", "[1E400]", "\x0c{}", "{\"a\":1}\x0b",
  };
  for (const char* c : cases) expectAgrees(c);
  expectAgrees(std::string("[\"a\0b\"]", 7)); // a raw NUL inside a string
}

TEST(Json, AgreesWithNlohmannOnEveryShippedDocument) {
  int files = 0;
  for (const char* dir : {phago::test::paths::scenes, phago::test::paths::testScenes}) {
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.path().extension() != ".json") continue;
      expectAgrees(readFile(e.path()));
      ++files;
    }
  }
  expectAgrees(readFile(phago::test::paths::quality));
  EXPECT_GT(files, 3);
}

TEST(Json, RefusesNestingBeyondItsDepth) {
  const std::string ok = std::string(Json::maxDepth, '[') + std::string(Json::maxDepth, ']');
  const std::string deep = "[" + ok + "]";
  EXPECT_FALSE(Json::parse(ok.data(), ok.size()).is_discarded());
  EXPECT_TRUE(Json::parse(deep.data(), deep.size()).is_discarded());
}

TEST(Json, MissingKeysAndIndicesReadAsNull) {
  const std::string text = R"({"a":[1,"x"],"b":true})";
  const Json j = Json::parse(text.data(), text.size());
  EXPECT_TRUE(j["nope"].is_null());
  EXPECT_TRUE(j["a"][5].is_null());
  EXPECT_FALSE(j.contains("nope"));
  EXPECT_TRUE(j["a"][1] == "x");
  EXPECT_TRUE(j["a"][0] != "1");
  EXPECT_EQ(j["a"][0].get<int>(), 1);
  EXPECT_TRUE(j["b"].get<bool>());
}
