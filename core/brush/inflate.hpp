#pragma once
// A zlib (RFC 1950) / deflate (RFC 1951) decompressor for PNG image data. The caller says how
// many bytes the stream must produce (a PNG's IHDR fixes it), so the output is allocated once
// and a stream that would write more, or read past its input, is refused instead.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.hpp"

namespace ink {

/// Decompresses the zlib stream `data` into `out` (resized to `expectedSize`), checking the
/// header and the Adler-32 of the output. Refused ("truncated" or "corrupt" and what was wrong)
/// when the stream is truncated, corrupt, uses a preset dictionary, or produces more or fewer
/// than `expectedSize` bytes.
Result<> inflateZlib(const std::uint8_t* data, std::size_t size, std::size_t expectedSize,
                          std::vector<std::uint8_t>& out);

}  // namespace ink
