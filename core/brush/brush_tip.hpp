#pragma once
// A textured brush tip: an RGBA PNG the animator loaded, embedded in the project so a shared
// file is complete. The PNG bytes are what is saved; the decoded pixels are derived from them.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.hpp"

namespace ink {

/// Limits on a tip (checked before anything is decoded or allocated).
inline constexpr int kMaxTipSide = 512;                      // px, width and height
inline constexpr std::size_t kMaxTipFileBytes = 2u << 20;    // 2 MiB of PNG
inline constexpr std::size_t kMaxTipsPerProject = 64;
/// Every tip's PNG together: 32 MiB is about 43 MiB of base64, well inside the file's 128 MiB
/// read limit with room for the drawing (64 tips of 2 MiB would not be).
inline constexpr std::size_t kMaxTipBytesPerProject = std::size_t(32) << 20;

struct BrushTip {
  std::string id;    // "t<N>"
  std::string name;  // as the animator knows it (the file name, by default)
  std::string png;   // the PNG file's bytes, verbatim
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // decoded: straight RGBA8, rows top to bottom (not saved)
  bool operator==(const BrushTip& o) const { return id == o.id && name == o.name && png == o.png; }
};

/// Checks and decodes a PNG into a tip; refused (saying why: not a PNG, too large, corrupt, ...)
/// unless it is a valid PNG within the limits above. Every PNG colour type and bit depth is
/// accepted and turned into RGBA8.
Result<BrushTip> makeTip(std::string id, std::string name, std::string png);

}  // namespace ink
