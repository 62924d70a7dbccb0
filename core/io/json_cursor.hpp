#pragma once
// A forward reader over JSON text (RFC 8259) for the project loader. It reads straight into
// the caller's structures, so a 100 MB file of number arrays never becomes a DOM: a DOM parser
// (nlohmann) measured ~13 ns per byte here, ten times the load budget. Nesting is bounded
// (maxDepth), malformed text is reported with its byte offset, and nothing throws.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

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
bool toDouble(const JsonNumber& n, double& out);
bool toFloat(const JsonNumber& n, float& out);
/// The number as an integer; false unless written as an integer within int64.
bool toInteger(const JsonNumber& n, std::int64_t& out);

class JsonCursor {
 public:
  JsonCursor(std::string_view text, int maxDepth) : text_(text), maxDepth_(maxDepth) {}

  std::size_t offset() const { return pos_; }
  void seek(std::size_t offset) { pos_ = offset; }
  /// Kind of the next value (after whitespace), without consuming it.
  JsonKind peek();
  /// True when only whitespace remains.
  bool atEnd() { return peek() == JsonKind::End; }

  // Each reader consumes one value of its kind; on malformed text it returns false and sets
  // textError().
  bool readString(std::string* out);  // nullptr: check and skip
  bool readNumber(JsonNumber& out);
  bool readBoolean(bool& out);
  bool readNull();
  bool skipValue();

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
  bool consume(char c);
  bool readEscape(std::string* out);
  bool readLiteral(std::string_view word);

  std::string_view text_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  int maxDepth_;
  std::string textError_;
};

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
