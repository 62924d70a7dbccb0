#pragma once
// Base64 (RFC 4648, standard alphabet, '=' padding) for data: URLs of embedded images. The
// file format's own codec is in core/io, above this module; exporting needs only encoding.
#include <string>
#include <string_view>

namespace ink {

std::string base64Of(std::string_view bytes);

}  // namespace ink
