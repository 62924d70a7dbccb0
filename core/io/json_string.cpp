// Strings and skipping: the parts of JsonCursor that are about text rather than numbers.
#include "core/io/json_cursor.hpp"
#include "core/io/utf8.hpp"

namespace ink::io {

namespace {
int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

void appendUtf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += char(cp);
  } else if (cp < 0x800) {
    out += char(0xC0 | (cp >> 6));
    out += char(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += char(0xE0 | (cp >> 12));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  } else {
    out += char(0xF0 | (cp >> 18));
    out += char(0x80 | ((cp >> 12) & 0x3F));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  }
}
}  // namespace

bool JsonCursor::readEscape(std::string* out) {
  // At the backslash.
  if (pos_ + 1 >= text_.size()) return malformed("unterminated string");
  char c = text_[pos_ + 1];
  pos_ += 2;
  char simple = 0;
  switch (c) {
    case '"': simple = '"'; break;
    case '\\': simple = '\\'; break;
    case '/': simple = '/'; break;
    case 'b': simple = '\b'; break;
    case 'f': simple = '\f'; break;
    case 'n': simple = '\n'; break;
    case 'r': simple = '\r'; break;
    case 't': simple = '\t'; break;
    case 'u': break;
    default: return pos_ -= 2, malformed("unknown escape in a string");
  }
  if (simple) {
    if (out) *out += simple;
    return true;
  }
  auto hex4 = [&](std::uint32_t& v) {
    if (pos_ + 4 > text_.size()) return false;
    v = 0;
    for (int i = 0; i < 4; ++i) {
      int h = hexValue(text_[pos_ + i]);
      if (h < 0) return false;
      v = v * 16 + std::uint32_t(h);
    }
    pos_ += 4;
    return true;
  };
  std::uint32_t cp;
  if (!hex4(cp)) return malformed("expected four hex digits after \\u");
  if (cp >= 0xDC00 && cp <= 0xDFFF) return malformed("unpaired UTF-16 surrogate in \\u escape");
  if (cp >= 0xD800 && cp <= 0xDBFF) {
    std::uint32_t low;
    if (text_.substr(pos_, 2) != "\\u") return malformed("unpaired UTF-16 surrogate in \\u escape");
    pos_ += 2;
    if (!hex4(low) || low < 0xDC00 || low > 0xDFFF)
      return malformed("unpaired UTF-16 surrogate in \\u escape");
    cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
  }
  if (out) appendUtf8(*out, cp);
  return true;
}

bool JsonCursor::readString(std::string* out) {
  if (peek() != JsonKind::String) return malformed("expected a string");
  if (out) out->clear();
  ++pos_;
  const std::size_t end = text_.size();
  for (;;) {
    std::size_t run = pos_;
    while (run < end) {
      unsigned char c = static_cast<unsigned char>(text_[run]);
      if (c == '"' || c == '\\' || c < 0x20 || c >= 0x80) break;
      ++run;
    }
    if (out) out->append(text_.data() + pos_, run - pos_);
    pos_ = run;
    if (pos_ >= end) return malformed("unterminated string");
    unsigned char c = static_cast<unsigned char>(text_[pos_]);
    if (c == '"') return ++pos_, true;
    if (c == '\\') {
      if (!readEscape(out)) return false;
    } else if (c < 0x20) {
      return malformed("control character in a string (it must be escaped)");
    } else {
      std::size_t n = utf8SequenceLength(text_.substr(pos_, 4));
      if (n == 0) return malformed("invalid UTF-8 in a string");
      if (out) out->append(text_.data() + pos_, n);
      pos_ += n;
    }
  }
}

bool JsonCursor::skipValue() {
  switch (peek()) {
    case JsonKind::Object: return members([&](const std::string&) { return skipValue(); });
    case JsonKind::Array: return elements([&](std::size_t) { return skipValue(); });
    case JsonKind::String: return readString(nullptr);
    case JsonKind::Number: {
      JsonNumber n;
      return readNumber(n);
    }
    case JsonKind::Boolean: {
      bool b;
      return readBoolean(b);
    }
    case JsonKind::Null: return readNull();
    case JsonKind::End: return malformed("unexpected end of the text");
    case JsonKind::Invalid: break;
  }
  return malformed("expected a value");
}

}  // namespace ink::io
