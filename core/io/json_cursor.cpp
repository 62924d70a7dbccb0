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
constexpr float kPow10f[] = {1, 10, 100, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f, 1e10f};
constexpr double kPow10[] = {1, 10, 100, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12,
                             1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr std::uint64_t kExactDouble = std::uint64_t(1) << 53;
constexpr std::uint64_t kExactFloat = std::uint64_t(1) << 24;

bool isSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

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

bool toDouble(const JsonNumber& n, double& out) {
  // Clinger's fast path: both operands exact, so one division is correctly rounded.
  if (n.plain && n.digits <= kExactDouble && n.fractionDigits <= 22) {
    double v = double(n.digits) / kPow10[n.fractionDigits];
    out = n.negative ? -v : v;
    return true;
  }
  return parseSlow(n.text, out);
}

bool toFloat(const JsonNumber& n, float& out) {
  if (n.plain && n.digits <= kExactFloat && n.fractionDigits <= 10) {
    float v = float(n.digits) / kPow10f[n.fractionDigits];
    out = n.negative ? -v : v;
    return true;
  }
  return parseSlow(n.text, out);
}

bool toInteger(const JsonNumber& n, std::int64_t& out) {
  if (!n.integer || !n.plain || n.digits > std::uint64_t(INT64_MAX)) return false;
  out = n.negative ? -std::int64_t(n.digits) : std::int64_t(n.digits);
  return true;
}

JsonKind JsonCursor::peek() {
  while (pos_ < text_.size() && isSpace(text_[pos_])) ++pos_;
  if (pos_ >= text_.size()) return JsonKind::End;
  switch (text_[pos_]) {
    case '{': return JsonKind::Object;
    case '[': return JsonKind::Array;
    case '"': return JsonKind::String;
    case 't':
    case 'f': return JsonKind::Boolean;
    case 'n': return JsonKind::Null;
    default: return (text_[pos_] == '-' || isDigit(text_[pos_])) ? JsonKind::Number : JsonKind::Invalid;
  }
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

bool JsonCursor::consume(char c) {
  if (peek() == JsonKind::End || text_[pos_] != c) return false;
  ++pos_;
  return true;
}

bool JsonCursor::readNumber(JsonNumber& out) {
  out = {};
  peek();
  const std::size_t start = pos_, end = text_.size();
  bool overflow = false;
  auto addDigit = [&](char c) {
    std::uint64_t d = std::uint64_t(c - '0');
    if (out.digits > (UINT64_MAX - 9) / 10) overflow = true;
    else out.digits = out.digits * 10 + d;
  };
  if (pos_ < end && text_[pos_] == '-') out.negative = true, ++pos_;
  if (pos_ < end && text_[pos_] == '0') {
    ++pos_;
    if (pos_ < end && isDigit(text_[pos_])) return malformed("leading zero in a number");
  } else if (pos_ < end && isDigit(text_[pos_])) {
    while (pos_ < end && isDigit(text_[pos_])) addDigit(text_[pos_++]);
  } else {
    return malformed("expected a digit");
  }
  bool exponent = false;
  if (pos_ < end && text_[pos_] == '.') {
    ++pos_;
    if (pos_ >= end || !isDigit(text_[pos_])) return malformed("expected a digit after '.'");
    while (pos_ < end && isDigit(text_[pos_])) addDigit(text_[pos_++]), ++out.fractionDigits;
  }
  if (pos_ < end && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
    exponent = true;
    ++pos_;
    if (pos_ < end && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
    if (pos_ >= end || !isDigit(text_[pos_])) return malformed("expected a digit in the exponent");
    while (pos_ < end && isDigit(text_[pos_])) ++pos_;
  }
  out.text = text_.substr(start, pos_ - start);
  out.integer = out.fractionDigits == 0 && !exponent;
  out.plain = !exponent && !overflow;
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
