// A small streaming JSON writer for result files (metrics.json, `rslam eval --json`, a plugin's own
// reports such as train.alignment's ROC), a thin layer over nlohmann-json: it builds an
// nlohmann::ordered_json (so keys stay in the order written) and dumps it. It writes valid JSON or
// throws: strings are escaped (invalid UTF-8 becomes U+FFFD), doubles are printed with the shortest
// text that reads back to the same value (full precision), NaN and ±inf become null (JSON has no
// such numbers), and commas, nesting and key/value order are checked as you go. A key repeated in
// one object replaces the earlier value, in the earlier place.
//
//   JsonWriter w;
//   w.beginObject().field("rmse_m", 0.25).key("lengths_m").beginArray().value(100).endArray()
//    .endObject();
//   std::string text = w.str();
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace rslam::io {

// The body of a JSON string literal for s (without the quotes). Bytes ≥ 0x80 are passed
// through, so UTF-8 text stays UTF-8.
std::string jsonEscape(std::string_view s);
// A JSON number for a finite value (shortest round-trip text), "null" otherwise.
std::string jsonNumber(double value);

class JsonWriter {
 public:
  // indent_spaces = 0 writes everything on one line; > 0 pretty-prints with that indent.
  explicit JsonWriter(int indent_spaces = 0);
  ~JsonWriter();
  JsonWriter(JsonWriter&&) noexcept;
  JsonWriter& operator=(JsonWriter&&) noexcept;

  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  // Inside an object: the key of the next value (a repeated key replaces the earlier value).
  JsonWriter& key(std::string_view name);

  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(const std::string& s) { return value(std::string_view(s)); }
  JsonWriter& value(bool b);
  JsonWriter& value(double number);
  JsonWriter& value(std::nullptr_t);
  template <typename T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>, int> = 0>
  JsonWriter& value(T number) {
    if constexpr (std::is_signed_v<T>)
      return signedInteger(static_cast<std::int64_t>(number));
    else
      return unsignedInteger(static_cast<std::uint64_t>(number));
  }
  template <typename T>
  JsonWriter& value(const std::optional<T>& maybe) {
    return maybe ? value(*maybe) : value(nullptr);
  }
  template <typename T>
  JsonWriter& value(const std::vector<T>& values) {
    beginArray();
    for (const auto& v : values) value(v);
    return endArray();
  }

  // key(name) then value(v).
  template <typename T>
  JsonWriter& field(std::string_view name, const T& v) {
    key(name);
    return value(v);
  }

  // True once exactly one top-level value has been completed.
  bool complete() const { return done_; }
  // The text so far; throws std::logic_error unless complete().
  const std::string& str() const;

 private:
  // The nlohmann::ordered_json being built, its open objects and arrays, a key's pending value (json.cpp).
  struct Document;

  JsonWriter& signedInteger(std::int64_t number);
  JsonWriter& unsignedInteger(std::uint64_t number);
  void finish();  // the document is complete: dump it

  int indent_spaces_ = 0;
  std::unique_ptr<Document> doc_;
  std::string out_;  // the dumped text, once the document is complete
  bool done_ = false;
};

}  // namespace rslam::io
