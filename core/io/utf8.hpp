#pragma once
// UTF-8 checks shared by the reader (which refuses malformed text) and the writer (which never
// writes it).
#include <cstddef>
#include <string>
#include <string_view>

namespace ink::io {

/// Length of the well-formed UTF-8 sequence starting at s[0] (1..4), or 0 if it is malformed
/// (overlong, surrogate, beyond U+10FFFF, truncated or a stray continuation byte).
std::size_t utf8SequenceLength(std::string_view s);

/// s with each malformed sequence replaced by U+FFFD, cut at a character boundary so that it
/// is at most maxBytes long.
std::string validUtf8Prefix(std::string_view s, std::size_t maxBytes);

}  // namespace ink::io
