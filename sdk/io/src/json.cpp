#include "rslam/io/json.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace rslam::io {

std::string jsonEscape(std::string_view s) {
  static const char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(s.size() + 2);
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20) {  // other control characters are not allowed raw in a JSON string
          out += "\\u00";
          out.push_back(kHex[c >> 4]);
          out.push_back(kHex[c & 0xF]);
        } else {
          out.push_back(ch);
        }
    }
  }
  return out;
}

std::string jsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[64];
  // Shortest round-trip text, locale independent; its forms (-0, 1e+20, 0.1) are all valid JSON.
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (ec != std::errc()) throw std::logic_error("jsonNumber: to_chars failed");
  return std::string(buffer, end);
}

void JsonWriter::newline(std::size_t depth) {
  if (indent_spaces_ <= 0) return;
  out_.push_back('\n');
  out_.append(depth * static_cast<std::size_t>(indent_spaces_), ' ');
}

void JsonWriter::beforeValue() {
  if (stack_.empty()) {
    if (done_) throw std::logic_error("JsonWriter: a second top-level value");
    return;
  }
  Level& level = stack_.back();
  if (level.scope == Scope::Object) {
    if (!level.has_key) throw std::logic_error("JsonWriter: a value inside an object needs a key first");
    level.has_key = false;  // the key already wrote the comma and indentation
    return;
  }
  if (!level.empty) out_.push_back(',');
  level.empty = false;
  newline(stack_.size());
}

JsonWriter& JsonWriter::key(std::string_view name) {
  if (stack_.empty() || stack_.back().scope != Scope::Object)
    throw std::logic_error("JsonWriter: key \"" + std::string(name) + "\" outside an object");
  Level& level = stack_.back();
  if (level.has_key)
    throw std::logic_error("JsonWriter: key \"" + std::string(name) + "\" follows a key without a value");
  if (!level.empty) out_.push_back(',');
  level.empty = false;
  level.has_key = true;
  newline(stack_.size());
  out_.push_back('"');
  out_ += jsonEscape(name);
  out_ += indent_spaces_ > 0 ? "\": " : "\":";
  return *this;
}

JsonWriter& JsonWriter::raw(const std::string& text) {
  beforeValue();
  out_ += text;
  if (stack_.empty()) done_ = true;
  return *this;
}

JsonWriter& JsonWriter::beginObject() {
  beforeValue();
  out_.push_back('{');
  stack_.push_back({Scope::Object});
  return *this;
}

JsonWriter& JsonWriter::beginArray() {
  beforeValue();
  out_.push_back('[');
  stack_.push_back({Scope::Array});
  return *this;
}

JsonWriter& JsonWriter::close(Scope scope, char bracket) {
  if (stack_.empty() || stack_.back().scope != scope)
    throw std::logic_error(std::string("JsonWriter: '") + bracket + "' does not match the open scope");
  if (stack_.back().has_key) throw std::logic_error("JsonWriter: an object ends after a key without a value");
  const bool empty = stack_.back().empty;
  stack_.pop_back();
  if (!empty) newline(stack_.size());
  out_.push_back(bracket);
  if (stack_.empty()) done_ = true;
  return *this;
}

JsonWriter& JsonWriter::endObject() { return close(Scope::Object, '}'); }
JsonWriter& JsonWriter::endArray() { return close(Scope::Array, ']'); }

JsonWriter& JsonWriter::value(std::string_view s) { return raw("\"" + jsonEscape(s) + "\""); }
JsonWriter& JsonWriter::value(bool b) { return raw(b ? "true" : "false"); }
JsonWriter& JsonWriter::value(double number) { return raw(jsonNumber(number)); }
JsonWriter& JsonWriter::value(std::nullptr_t) { return raw("null"); }

const std::string& JsonWriter::str() const {
  if (!complete())
    throw std::logic_error("JsonWriter: the document is incomplete (an open object or array, or nothing written)");
  return out_;
}

}  // namespace rslam::io
