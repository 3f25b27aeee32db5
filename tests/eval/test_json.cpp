// The JSON writer: valid output (it parses), escaping, NaN → null, full double precision, and
// misuse caught as logic errors.
#include <gtest/gtest.h>
#include <rslam/io/json.hpp>

#include <cmath>
#include <limits>

#include "eval_test_support.hpp"

namespace rslam::io {
namespace {

using eval::test::Json;
using eval::test::JsonReader;

TEST(JsonWriter, NestedDocumentParsesBackWithTheSameValues) {
  for (const int indent : {0, 2}) {
    JsonWriter w(indent);
    w.beginObject()
        .field("name", "ate")
        .field("count", std::size_t{42})
        .field("negative", -7)
        .field("ok", true)
        .field("missing", nullptr)
        .field("lengths_m", std::vector<double>{100, 200.5})
        .key("empty_object")
        .beginObject()
        .endObject()
        .key("empty_array")
        .beginArray()
        .endArray()
        .key("nested")
        .beginArray()
        .beginObject()
        .field("x", 1.5)
        .endObject()
        .value("s")
        .endArray()
        .endObject();
    const Json j = JsonReader::parse(w.str());
    EXPECT_EQ(j["name"].string, "ate");
    EXPECT_EQ(j["count"].number, 42.0);
    EXPECT_EQ(j["negative"].number, -7.0);
    EXPECT_TRUE(j["ok"].boolean);
    EXPECT_EQ(j["missing"].type, Json::Type::Null);
    ASSERT_EQ(j["lengths_m"].array.size(), 2u);
    EXPECT_EQ(j["lengths_m"].array[1].number, 200.5);
    EXPECT_TRUE(j["empty_object"].object.empty());
    EXPECT_TRUE(j["empty_array"].array.empty());
    EXPECT_EQ(j["nested"].array[0]["x"].number, 1.5);
    EXPECT_EQ(j["nested"].array[1].string, "s");
    EXPECT_EQ(w.str().find('\n') == std::string::npos, indent == 0);
  }
}

TEST(JsonWriter, CompactOutputIsExact) {
  JsonWriter w;
  w.beginObject().field("a", 1).key("b").beginArray().value(true).value(nullptr).endArray().endObject();
  EXPECT_EQ(w.str(), R"({"a":1,"b":[true,null]})");
}

TEST(JsonWriter, StringsAreEscaped) {
  const std::string tricky = "quote\" backslash\\ newline\n tab\t cr\r bell\x07 nul" + std::string(1, '\0') + " µ";
  EXPECT_EQ(jsonEscape("a\"b\\c\n\x01"), "a\\\"b\\\\c\\n\\u0001");
  JsonWriter w;
  w.beginObject().field(tricky, tricky).endObject();
  const Json j = JsonReader::parse(w.str());
  ASSERT_TRUE(j.has(tricky));
  EXPECT_EQ(j[tricky].string, tricky);
}

TEST(JsonWriter, NanAndInfinityBecomeNull) {
  EXPECT_EQ(jsonNumber(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(jsonNumber(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(jsonNumber(-std::numeric_limits<double>::infinity()), "null");
  JsonWriter w;
  w.beginArray().value(std::nan("")).value(std::optional<double>{}).value(std::optional<double>{2.5}).endArray();
  EXPECT_EQ(w.str(), "[null,null,2.5]");
}

TEST(JsonWriter, DoublesKeepFullPrecision) {
  for (const double v :
       {0.1, 1.0 / 3.0, 1e-300, 6.02214076e23, -123456.78901234567, 5e-324, std::numeric_limits<double>::max()}) {
    JsonWriter w;
    w.value(v);
    EXPECT_EQ(JsonReader::parse(w.str()).number, v) << w.str();
  }
}

TEST(JsonWriter, MisuseIsALogicError) {
  {
    JsonWriter w;
    w.beginObject();
    EXPECT_THROW(w.value(1), std::logic_error);  // a value without a key
    EXPECT_THROW(w.str(), std::logic_error);     // unfinished document
    EXPECT_THROW(w.endArray(), std::logic_error);
    w.key("k");
    EXPECT_THROW(w.key("again"), std::logic_error);
    EXPECT_THROW(w.endObject(), std::logic_error);  // key without a value
  }
  {
    JsonWriter w;
    EXPECT_THROW(w.key("top"), std::logic_error);
    w.value(1);
    EXPECT_THROW(w.value(2), std::logic_error);  // a second top-level value
    EXPECT_EQ(w.str(), "1");
  }
}

}  // namespace
}  // namespace rslam::io
