#pragma once
// Base64 (RFC 4648, the standard alphabet with '=' padding) for the PNG bytes of embedded brush
// tips: JSON strings cannot hold raw bytes.
#include <cstddef>
#include <string>
#include <string_view>

#include "core/base/result.hpp"

namespace ink::io {

std::string toBase64(std::string_view bytes);

/// Bytes a base64 text of this length and padding decodes to (no decoding done), so a size
/// limit can be checked before anything is allocated.
std::size_t base64DecodedSize(std::string_view text);

/// The bytes, or why the text is not base64 ("not base64: character 12 is \"!\"", ...).
/// Strict: the length is a multiple of 4, only the alphabet, '=' only as the last one or two
/// characters. No whitespace (the writer never breaks lines).
Result<std::string> fromBase64(std::string_view text);

}  // namespace ink::io
