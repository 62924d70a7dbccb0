#include "core/brush/png_chunks.hpp"

#include <cstring>

namespace ink {

namespace {

constexpr std::uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};

// CRC tables for slicing by 4 (table k advances a byte k bytes further along): four bytes a step.
constexpr std::array<std::array<std::uint32_t, 256>, 4> crcTables() {
  std::array<std::array<std::uint32_t, 256>, 4> t{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
    t[0][n] = c;
  }
  for (std::size_t k = 1; k < 4; ++k)
    for (std::uint32_t n = 0; n < 256; ++n) t[k][n] = t[0][t[k - 1][n] & 0xff] ^ (t[k - 1][n] >> 8);
  return t;
}
constexpr auto kCrc = crcTables();

std::uint32_t be32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

bool isLetter(std::uint8_t c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }


/// Checks IHDR's 13 bytes: sizes (against `maxSide` first), depth and colour type, methods.
std::string readHeader(const std::uint8_t* d, std::uint32_t maxSide, PngHeader& h) {
  h.width = be32(d);
  h.height = be32(d + 4);
  if (h.width == 0 || h.height == 0 || h.width > 0x7fffffffu || h.height > 0x7fffffffu)
    return "corrupt PNG: bad image size in IHDR";
  if (h.width > maxSide || h.height > maxSide)
    return "a brush tip can be at most " + std::to_string(maxSide) + " x " + std::to_string(maxSide) +
           " px (this image is " + std::to_string(h.width) + " x " + std::to_string(h.height) + ")";
  h.bitDepth = d[8];
  int type = d[9], depth = h.bitDepth;
  bool ok = false;
  switch (type) {
    case 0: ok = depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16; break;
    case 3: ok = depth == 1 || depth == 2 || depth == 4 || depth == 8; break;
    case 2: case 4: case 6: ok = depth == 8 || depth == 16; break;
    default: return "corrupt PNG: unknown colour type " + std::to_string(type) + " in IHDR";
  }
  if (!ok) return "corrupt PNG: bit depth " + std::to_string(depth) + " is not allowed for colour type " + std::to_string(type);
  h.colour = PngColour(type);
  if (d[10] != 0) return "unsupported PNG: compression method " + std::to_string(d[10]);
  if (d[11] != 0) return "unsupported PNG: filter method " + std::to_string(d[11]);
  if (d[12] > 1) return "unsupported PNG: interlace method " + std::to_string(d[12]);
  h.interlaced = d[12] == 1;
  return {};
}

std::string readPalette(const std::uint8_t* d, std::uint32_t n, const PngHeader& h, PngParts& parts) {
  if (n == 0 || n % 3 != 0 || n / 3 > 256) return "corrupt PNG: bad PLTE length";
  if (h.colour == PngColour::Palette && n / 3 > (1u << h.bitDepth)) return "corrupt PNG: PLTE has more entries than the bit depth can index";
  parts.palette.clear();
  for (std::uint32_t i = 0; i < n; i += 3) parts.palette.push_back({d[i], d[i + 1], d[i + 2], 255});
  return {};
}

std::string readTransparency(const std::uint8_t* d, std::uint32_t n, const PngHeader& h, PngParts& parts) {
  switch (h.colour) {
    case PngColour::Palette:
      if (parts.palette.empty()) return "corrupt PNG: tRNS before PLTE";
      if (n > parts.palette.size()) return "corrupt PNG: tRNS has more entries than PLTE";
      for (std::uint32_t i = 0; i < n; ++i) parts.palette[i][3] = d[i];
      return {};
    case PngColour::Grey:
      if (n != 2) return "corrupt PNG: bad tRNS length";
      parts.key[0] = std::uint16_t(d[0] << 8 | d[1]);
      break;
    case PngColour::Rgb:
      if (n != 6) return "corrupt PNG: bad tRNS length";
      for (int c = 0; c < 3; ++c) parts.key[std::size_t(c)] = std::uint16_t(d[2 * c] << 8 | d[2 * c + 1]);
      break;
    default:
      return {};  // not allowed with a full alpha channel: ignored
  }
  parts.hasKey = true;
  return {};
}

}  // namespace

int PngHeader::channels() const {
  switch (colour) {
    case PngColour::Rgb: return 3;
    case PngColour::GreyAlpha: return 2;
    case PngColour::Rgba: return 4;
    default: return 1;
  }
}

std::uint32_t pngCrc(const std::uint8_t* p, std::size_t n, std::uint32_t crc) {
  crc = ~crc;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    crc ^= std::uint32_t(p[i]) | std::uint32_t(p[i + 1]) << 8 | std::uint32_t(p[i + 2]) << 16 | std::uint32_t(p[i + 3]) << 24;
    crc = kCrc[3][crc & 0xff] ^ kCrc[2][(crc >> 8) & 0xff] ^ kCrc[1][(crc >> 16) & 0xff] ^ kCrc[0][crc >> 24];
  }
  for (; i < n; ++i) crc = kCrc[0][(crc ^ p[i]) & 0xff] ^ (crc >> 8);
  return ~crc;
}

bool hasPngSignature(const std::string& bytes) {
  return bytes.size() >= 8 && std::memcmp(bytes.data(), kSignature, 8) == 0;
}

Result<PngParts> readPngChunks(const std::string& bytes, std::uint32_t maxSide) {
  if (!hasPngSignature(bytes)) return refuse("not a PNG file");
  const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
  const std::size_t size = bytes.size();
  PngParts parts;
  bool seenHeader = false, seenData = false;
  for (std::size_t pos = 8;;) {
    if (size - pos < 12) return refuse("truncated PNG: it ends before IEND");
    std::uint32_t length = be32(data + pos);
    const std::uint8_t* type = data + pos + 4;
    if (length > 0x7fffffffu) return refuse("corrupt PNG: bad chunk length");
    if (size - pos - 12 < length) return refuse("truncated PNG: a chunk runs past the end of the file");
    for (int i = 0; i < 4; ++i)
      if (!isLetter(type[i])) return refuse("corrupt PNG: bad chunk type");
    const std::string name(reinterpret_cast<const char*>(type), 4);
    const std::uint8_t* d = type + 4;
    if (pngCrc(type, 4 + std::size_t(length)) != be32(d + length)) return refuse("corrupt PNG: bad CRC in chunk " + name);
    pos += 12 + std::size_t(length);
    if (!seenHeader) {
      if (name != "IHDR" || length != 13) return refuse("corrupt PNG: it does not start with IHDR");
      if (std::string e = readHeader(d, maxSide, parts.header); !e.empty()) return refuse(e);
      seenHeader = true;
      continue;
    }
    std::string e;
    if (name == "IEND") break;
    if (name == "IHDR") {
      e = "corrupt PNG: a second IHDR";
    } else if (name == "PLTE") {
      if (seenData) e = "corrupt PNG: PLTE after the image data";
      else e = readPalette(d, length, parts.header, parts);
    } else if (name == "tRNS") {
      if (!seenData) e = readTransparency(d, length, parts.header, parts);
    } else if (name == "IDAT") {
      seenData = true;
      parts.idat.insert(parts.idat.end(), d, d + length);
    } else if (name[0] >= 'A' && name[0] <= 'Z') {
      e = "unsupported PNG: unknown critical chunk " + name;
    }
    if (!e.empty()) return refuse(e);
  }
  if (!seenData) return refuse("corrupt PNG: no image data (IDAT)");
  if (parts.header.colour == PngColour::Palette && parts.palette.empty())
    return refuse("corrupt PNG: a palette image without PLTE");
  return parts;
}

}  // namespace ink
