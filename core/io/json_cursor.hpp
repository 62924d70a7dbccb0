#pragma once
// A forward reader over JSON text (RFC 8259) for the project loader. It reads straight into
// the caller's structures, so a 100 MB file of number arrays never becomes a DOM: a DOM parser
// (nlohmann) measured ~13 ns per byte here, ten times the load budget. Nesting is bounded
// (maxDepth), malformed text is reported with its byte offset, and nothing throws.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ink::io {

enum class JsonKind { Object, Array, String, Number, Boolean, Null, Invalid, End };

/// "an object", "an array", ... for messages such as "expected a number, got a string".
const char* describe(JsonKind kind);

/// A number as written, with its decimal digits gathered for the fast conversions.
struct JsonNumber {
  std::string_view text;
  std::uint64_t digits = 0;  // every digit, as one integer (when it fits)
  int fractionDigits = 0;    // digits after the decimal point
  bool negative = false;
  bool integer = false;      // no fraction and no exponent
  bool plain = false;        // no exponent and `digits` did not overflow
};

/// Nearest double / float to the number; false if it is out of range (such as 1e999).
inline bool toDouble(const JsonNumber& n, double& out);
inline bool toFloat(const JsonNumber& n, float& out);
/// The correctly rounded conversions for numbers the fast paths do not cover.
bool toDoubleSlow(std::string_view text, double& out);
bool toFloatSlow(std::string_view text, float& out);
/// The number as an integer; false unless written as an integer within int64.
bool toInteger(const JsonNumber& n, std::int64_t& out);

class JsonCursor {
 public:
  JsonCursor(std::string_view text, int maxDepth) : text_(text), maxDepth_(maxDepth) {}

  std::size_t offset() const { return pos_; }
  void seek(std::size_t offset) { pos_ = offset; }
  /// Kind of the next value (after whitespace), without consuming it.
  inline JsonKind peek();
  /// True when only whitespace remains.
  bool atEnd() { return peek() == JsonKind::End; }

  // Each reader consumes one value of its kind; on malformed text it returns false and sets
  // textError().
  bool readString(std::string* out);  // nullptr: check and skip
  inline bool readNumber(JsonNumber& out);
  bool readBoolean(bool& out);
  bool readNull();
  bool skipValue();
  /// The fast path for an array of numbers, the bulk of a drawing (json_cursor.cpp): reads
  /// `[n, n, ...]` whole into `out` when it is well formed, every element a number, at most
  /// `limit` of them, within the nesting limit. Otherwise false, with the cursor where it was and
  /// no error recorded: the caller then reads the array the careful way, which says what is wrong.
  bool numberArray(std::vector<JsonNumber>& out, std::size_t limit);

  /// Reads an object, calling onMember(const std::string& key) with the cursor at each value;
  /// the callback must consume the value and return false to stop.
  template <class F>
  bool members(F&& onMember);
  /// Reads an array, calling onElement(std::size_t index) with the cursor at each element.
  template <class F>
  bool elements(F&& onElement);

  /// "malformed JSON at byte N: ..." or "nesting deeper than D levels at byte N"; empty if the
  /// text so far was well formed.
  const std::string& textError() const { return textError_; }

 private:
  bool malformed(const char* what);
  bool enter(char open);
  bool consume(char c) {
    if (peek() == JsonKind::End || text_[pos_] != c) return false;
    ++pos_;
    return true;
  }
  bool readEscape(std::string* out);
  // Scans one number at p (moved past it); the problem, or nullptr when it is well formed.
  [[gnu::always_inline]] static inline const char* scanNumber(const char*& p, const char* end, JsonNumber& out);
  bool readLiteral(std::string_view word);

  std::string_view text_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  int maxDepth_;
  std::string textError_;
};

// The number path is inline: a drawing is mostly numbers, and the loader reads millions.

inline bool toDouble(const JsonNumber& n, double& out) {
  // Clinger's fast path: digits and 10^k are exact doubles, so one division rounds correctly.
  constexpr double kPow10[] = {1, 10, 100, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12,
                               1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  if (n.plain && n.digits <= (std::uint64_t(1) << 53) && n.fractionDigits <= 22) [[likely]] {
    double v = double(n.digits) / kPow10[n.fractionDigits];
    out = n.negative ? -v : v;
    return true;
  }
  return toDoubleSlow(n.text, out);
}

inline bool toFloat(const JsonNumber& n, float& out) {
  constexpr float kPow10[] = {1, 10, 100, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f, 1e10f};
  if (n.plain && n.digits <= (std::uint64_t(1) << 24) && n.fractionDigits <= 10) [[likely]] {
    float v = float(n.digits) / kPow10[n.fractionDigits];
    out = n.negative ? -v : v;
    return true;
  }
  return toFloatSlow(n.text, out);
}

inline JsonKind JsonCursor::peek() {
  const std::size_t end = text_.size();
  while (pos_ < end) {
    char c = text_[pos_];
    if (c != ' ' && c != '\n' && c != '\r' && c != '\t') break;
    ++pos_;
  }
  if (pos_ >= end) return JsonKind::End;
  switch (text_[pos_]) {
    case '{': return JsonKind::Object;
    case '[': return JsonKind::Array;
    case '"': return JsonKind::String;
    case 't':
    case 'f': return JsonKind::Boolean;
    case 'n': return JsonKind::Null;
    case '-': return JsonKind::Number;
    default: return unsigned(text_[pos_] - '0') < 10 ? JsonKind::Number : JsonKind::Invalid;
  }
}

inline const char* JsonCursor::scanNumber(const char*& p, const char* end, JsonNumber& out) {
  const char* const start = p;
  auto digit = [&] { return p < end && unsigned(*p - '0') < 10; };
  std::uint64_t digits = 0;
  int count = 0, fraction = 0;
  out.negative = p < end && *p == '-';
  if (out.negative) ++p;
  if (p < end && *p == '0') {
    ++p;
    if (digit()) return "leading zero in a number";
  } else if (digit()) {
    do digits = digits * 10 + unsigned(*p++ - '0'), ++count;
    while (digit());
  } else {
    return "expected a digit";
  }
  if (p < end && *p == '.') {
    ++p;
    if (!digit()) return "expected a digit after '.'";
    do digits = digits * 10 + unsigned(*p++ - '0'), ++count, ++fraction;
    while (digit());
  }
  bool exponent = p < end && (*p == 'e' || *p == 'E');
  if (exponent) {
    ++p;
    if (p < end && (*p == '+' || *p == '-')) ++p;
    if (!digit()) return "expected a digit in the exponent";
    while (digit()) ++p;
  }
  out.text = std::string_view(start, std::size_t(p - start));
  out.digits = digits;
  out.fractionDigits = fraction;
  out.integer = fraction == 0 && !exponent;
  out.plain = !exponent && count <= 19;  // 19 digits always fit 64 bits
  return nullptr;
}

inline bool JsonCursor::readNumber(JsonNumber& out) {
  peek();
  const char* p = text_.data() + pos_;
  const char* problem = scanNumber(p, text_.data() + text_.size(), out);
  pos_ = std::size_t(p - text_.data());
  return problem ? malformed(problem) : true;
}

template <class F>
bool JsonCursor::members(F&& onMember) {
  if (!enter('{')) return false;
  if (consume('}')) return --depth_, true;
  std::string key;
  for (;;) {
    if (peek() != JsonKind::String) return malformed("expected a member name in quotes");
    if (!readString(&key)) return false;
    if (!consume(':')) return malformed("expected ':' after a member name");
    if (!onMember(static_cast<const std::string&>(key))) return false;
    if (consume(',')) continue;
    if (consume('}')) return --depth_, true;
    return malformed("expected ',' or '}' after a member");
  }
}

template <class F>
bool JsonCursor::elements(F&& onElement) {
  if (!enter('[')) return false;
  if (consume(']')) return --depth_, true;
  for (std::size_t i = 0;; ++i) {
    if (!onElement(i)) return false;
    if (consume(',')) continue;
    if (consume(']')) return --depth_, true;
    return malformed("expected ',' or ']' after an element");
  }
}

}  // namespace ink::io
