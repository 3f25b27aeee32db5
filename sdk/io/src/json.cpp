// JsonWriter over nlohmann-json: the calls build an nlohmann::ordered_json (insertion order, so
// keys come out in the order written) while a stack of the open objects and arrays checks that
// they nest and that every value inside an object has its key; the finished tree is dumped once.
#include "rslam/io/json.hpp"

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace rslam::io {

namespace {

using Json = nlohmann::ordered_json;

// indent_spaces ≤ 0: one line. Valid UTF-8 passes through; invalid bytes become U+FFFD rather
// than an exception.
std::string dump(const Json& j, int indent_spaces) {
  return j.dump(indent_spaces > 0 ? indent_spaces : -1, ' ', false, Json::error_handler_t::replace);
}

// NaN and ±inf: null, said here rather than left to the dump. A whole number within ±2^53 (so
// exact either way) as an integer: "1" rather than nlohmann's "1.0", so a reader that asks for an
// integer (a seed, a count stored as a double) still gets one; -0 stays a double.
Json numberJson(double value) {
  if (!std::isfinite(value)) return nullptr;
  constexpr double kExactInteger = 9007199254740992.0;  // 2^53
  if (value == std::trunc(value) && std::fabs(value) <= kExactInteger && !(value == 0 && std::signbit(value)))
    return static_cast<std::int64_t>(value);
  return value;
}

}  // namespace

std::string jsonEscape(std::string_view s) {
  const std::string quoted = dump(Json(std::string(s)), 0);
  return quoted.substr(1, quoted.size() - 2);
}

std::string jsonNumber(double value) { return dump(numberJson(value), 0); }

struct JsonWriter::Document {
  enum class Scope { Object, Array };
  struct Level {
    Json* container;  // stays valid: only the innermost open container grows
    Scope scope;
    std::optional<std::string> key;  // objects only: a key was written, its value is due
  };

  Json root;
  std::vector<Level> open;

  // Where the next value goes, after the checks.
  Json& slot(bool done) {
    if (open.empty()) {
      if (done) throw std::logic_error("JsonWriter: a second top-level value");
      return root;
    }
    Level& level = open.back();
    if (level.scope == Scope::Array) {
      level.container->push_back(nullptr);
      return level.container->back();
    }
    if (!level.key) throw std::logic_error("JsonWriter: a value inside an object needs a key first");
    Json& target = (*level.container)[*level.key];
    level.key.reset();
    return target;
  }

  // A scalar value; true when it is the whole document.
  bool put(Json value, bool done) {
    const bool top_level = open.empty();
    slot(done) = std::move(value);
    return top_level;
  }

  void begin(Json& container, Scope scope) { open.push_back({&container, scope, std::nullopt}); }

  // Closes the innermost container; true when that completed the document.
  bool end(Scope scope, char bracket) {
    if (open.empty() || open.back().scope != scope)
      throw std::logic_error(std::string("JsonWriter: '") + bracket + "' does not match the open scope");
    if (open.back().key) throw std::logic_error("JsonWriter: an object ends after a key without a value");
    open.pop_back();
    return open.empty();
  }
};

JsonWriter::JsonWriter(int indent_spaces) : indent_spaces_(indent_spaces), doc_(std::make_unique<Document>()) {}
JsonWriter::~JsonWriter() = default;
JsonWriter::JsonWriter(JsonWriter&&) noexcept = default;
JsonWriter& JsonWriter::operator=(JsonWriter&&) noexcept = default;

JsonWriter& JsonWriter::key(std::string_view name) {
  if (doc_->open.empty() || doc_->open.back().scope != Document::Scope::Object)
    throw std::logic_error("JsonWriter: key \"" + std::string(name) + "\" outside an object");
  Document::Level& level = doc_->open.back();
  if (level.key) throw std::logic_error("JsonWriter: key \"" + std::string(name) + "\" follows a key without a value");
  level.key = std::string(name);
  return *this;
}

void JsonWriter::finish() {
  out_ = dump(doc_->root, indent_spaces_);
  done_ = true;
}

JsonWriter& JsonWriter::beginObject() {
  Json& slot = doc_->slot(done_);
  slot = Json::object();
  doc_->begin(slot, Document::Scope::Object);
  return *this;
}

JsonWriter& JsonWriter::beginArray() {
  Json& slot = doc_->slot(done_);
  slot = Json::array();
  doc_->begin(slot, Document::Scope::Array);
  return *this;
}

JsonWriter& JsonWriter::endObject() {
  if (doc_->end(Document::Scope::Object, '}')) finish();
  return *this;
}

JsonWriter& JsonWriter::endArray() {
  if (doc_->end(Document::Scope::Array, ']')) finish();
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view s) {
  if (doc_->put(Json(std::string(s)), done_)) finish();
  return *this;
}

JsonWriter& JsonWriter::value(bool b) {
  if (doc_->put(Json(b), done_)) finish();
  return *this;
}

JsonWriter& JsonWriter::value(double number) {
  if (doc_->put(numberJson(number), done_)) finish();
  return *this;
}

JsonWriter& JsonWriter::value(std::nullptr_t) {
  if (doc_->put(Json(nullptr), done_)) finish();
  return *this;
}

JsonWriter& JsonWriter::signedInteger(std::int64_t number) {
  if (doc_->put(Json(number), done_)) finish();
  return *this;
}

JsonWriter& JsonWriter::unsignedInteger(std::uint64_t number) {
  if (doc_->put(Json(number), done_)) finish();
  return *this;
}

const std::string& JsonWriter::str() const {
  if (!complete())
    throw std::logic_error("JsonWriter: the document is incomplete (an open object or array, or nothing written)");
  return out_;
}

}  // namespace rslam::io
