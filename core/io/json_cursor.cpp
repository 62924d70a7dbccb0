#include "core/io/json_cursor.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace ink::io {

const char* describe(JsonKind kind) {
  switch (kind) {
    case JsonKind::Object: return "an object";
    case JsonKind::Array: return "an array";
    case JsonKind::String: return "a string";
    case JsonKind::Number: return "a number";
    case JsonKind::Boolean: return "a boolean";
    case JsonKind::Null: return "null";
    case JsonKind::Invalid: return "malformed JSON";
    case JsonKind::End: return "the end of the text";
  }
  return "?";
}

namespace {
// Correctly rounded slow path for exponents and long mantissas. wasm's libc++ has no
// floating-point from_chars; strtod there reads the "C" locale, which is all wasm has.
template <class T>
bool parseSlow(std::string_view text, T& out) {
#if defined(__cpp_lib_to_chars)
  auto r = std::from_chars(text.data(), text.data() + text.size(), out);
  if (r.ec != std::errc()) return false;
#else
  std::string copy(text);
  if constexpr (sizeof(T) == sizeof(float))
    out = std::strtof(copy.c_str(), nullptr);
  else
    out = std::strtod(copy.c_str(), nullptr);
#endif
  return std::isfinite(out);
}
}  // namespace

bool toDoubleSlow(std::string_view text, double& out) { return parseSlow(text, out); }
bool toFloatSlow(std::string_view text, float& out) { return parseSlow(text, out); }

bool toInteger(const JsonNumber& n, std::int64_t& out) {
  if (!n.integer || !n.plain || n.digits > std::uint64_t(INT64_MAX)) return false;
  out = n.negative ? -std::int64_t(n.digits) : std::int64_t(n.digits);
  return true;
}

bool JsonCursor::numberArray(std::vector<JsonNumber>& out, std::size_t limit) {
  out.clear();
  const std::size_t start = pos_;
  if (peek() != JsonKind::Array || depth_ >= maxDepth_) return seek(start), false;
  const char* const begin = text_.data();
  const char* const end = begin + text_.size();
  const char* p = begin + pos_ + 1;
  auto space = [&] {
    while (p < end && (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t')) ++p;
  };
  space();
  if (p < end && *p == ']') return pos_ = std::size_t(p + 1 - begin), true;
  for (;;) {
    if (out.size() == limit) break;
    space();
    if (scanNumber(p, end, out.emplace_back())) break;
    space();
    if (p >= end) break;
    if (*p == ',') {
      ++p;
      continue;
    }
    if (*p == ']') return pos_ = std::size_t(p + 1 - begin), true;
    break;
  }
  out.clear();
  return seek(start), false;
}

bool JsonCursor::malformed(const char* what) {
  if (textError_.empty())
    textError_ = "malformed JSON at byte " + std::to_string(pos_) + ": " + what;
  return false;
}

bool JsonCursor::enter(char open) {
  if (peek() == JsonKind::End || text_[pos_] != open)
    return malformed(open == '{' ? "expected '{'" : "expected '['");
  if (++depth_ > maxDepth_) {
    textError_ = "nesting deeper than " + std::to_string(maxDepth_) + " levels at byte " +
                 std::to_string(pos_);
    return false;
  }
  ++pos_;
  return true;
}

bool JsonCursor::readLiteral(std::string_view word) {
  if (text_.substr(pos_, word.size()) != word) return malformed("expected true, false or null");
  pos_ += word.size();
  return true;
}

bool JsonCursor::readBoolean(bool& out) {
  if (peek() != JsonKind::Boolean) return malformed("expected true or false");
  out = text_[pos_] == 't';
  return readLiteral(out ? "true" : "false");
}

bool JsonCursor::readNull() { return peek() == JsonKind::Null ? readLiteral("null") : malformed("expected null"); }

}  // namespace ink::io
