#include "core/io/base64.hpp"

#include <cstdint>

namespace ink::io {

namespace {
constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int sextet(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

std::string shownChar(char c) {
  auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7f) return std::string("\"") + c + "\"";
  static constexpr char kHex[] = "0123456789abcdef";
  return std::string("byte 0x") + kHex[u >> 4] + kHex[u & 15];
}

std::size_t padding(std::string_view text) {
  std::size_t n = 0;
  while (n < 2 && n < text.size() && text[text.size() - 1 - n] == '=') ++n;
  return n;
}
}  // namespace

std::string toBase64(std::string_view bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16 | std::uint32_t(std::uint8_t(bytes[i + 1])) << 8 |
                      std::uint8_t(bytes[i + 2]);
    for (int shift = 18; shift >= 0; shift -= 6) out += kAlphabet[(v >> shift) & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16;
    if (rest == 2) v |= std::uint32_t(std::uint8_t(bytes[i + 1])) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::size_t base64DecodedSize(std::string_view text) {
  return text.size() / 4 * 3 - (text.size() % 4 == 0 ? padding(text) : 0);
}

Result<std::string> fromBase64(std::string_view text) {
  if (text.size() % 4 != 0)
    return refuse("not base64: " + std::to_string(text.size()) + " characters is not a multiple of 4");
  const std::size_t pad = padding(text), body = text.size() - pad;
  std::string bytes;
  bytes.reserve(base64DecodedSize(text));
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < body; ++i) {
    int s = sextet(text[i]);
    if (s < 0) return refuse("not base64: character " + std::to_string(i) + " is " + shownChar(text[i]));
    v = v << 6 | std::uint32_t(s);
    if (i % 4 == 3) {
      bytes += char(v >> 16);
      bytes += char(v >> 8);
      bytes += char(v);
      v = 0;
    }
  }
  // One or two padding characters: the last group carries 2 or 1 bytes.
  if (pad == 1) {
    bytes += char(v >> 10);
    bytes += char(v >> 2);
  } else if (pad == 2) {
    bytes += char(v >> 4);
  }
  return bytes;
}

}  // namespace ink::io
