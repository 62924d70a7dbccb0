#include "core/face/expression_fingerprint.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_set>

namespace ink {

namespace {

// FNV-1a taken a 64-bit word at a time (a fingerprint, not a cryptographic hash), each word
// mixed first so that nearby numbers spread over every bit.
struct Fnv {
  std::uint64_t h = 14695981039346656037ull;
  void byte(unsigned char b) { word(b); }
  void word(std::uint64_t v) {
    v ^= v >> 33, v *= 0xff51afd7ed558ccdull, v ^= v >> 33;
    h = (h ^ v) * 1099511628211ull;
  }
  // On a decimal grid, halves away from zero, as the project writer rounds (core/io).
  void grid(double v, double scale) {
    if (!std::isfinite(v)) return word(0x7ff8000000000000ull);
    const double x = std::clamp(v * scale, -9e15, 9e15);
    word(static_cast<std::uint64_t>(static_cast<std::int64_t>(x + (x >= 0 ? 0.5 : -0.5))));
  }
  void text(const std::string& s) {
    word(s.size());
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      v = (v << 8) | static_cast<unsigned char>(s[i]);
      if (i % 8 == 7) word(v), v = 0;
    }
    word(v);
  }
  void colour(const Rgba& c) {
    for (float v : {c.r, c.g, c.b, c.a}) grid(v, 1e4);
  }
};

constexpr double kPositionGrid = 1e3;  // the file keeps 3 decimals of scene px
constexpr double kFractionGrid = 1e4;  // and 4 of a fraction

}  // namespace

std::uint64_t expressionFingerprint(const Model& m, const Extreme& e, const std::vector<std::string>& partIds) {
  std::unordered_set<std::string> curves;
  for (const Part& p : m.parts)
    if (std::find(partIds.begin(), partIds.end(), p.id) != partIds.end()) curves.insert(p.curveIds.begin(), p.curveIds.end());
  Fnv f;
  for (const Stroke& s : e.curves) {
    if (!curves.count(s.id)) continue;
    f.text(s.id);
    f.byte(s.visible), f.byte(s.closed), f.byte(s.style.fill.has_value());
    f.colour(s.style.color);
    if (s.style.fill) f.colour(*s.style.fill);
    f.word(s.path.points.size());
    for (Vec2 p : s.path.points) f.grid(p.x, kPositionGrid), f.grid(p.y, kPositionGrid);
    for (float w : s.path.widths) f.grid(w, kPositionGrid);
    for (float a : s.path.alphas) f.grid(a, kFractionGrid);
  }
  return f.h;
}

std::string fingerprintText(std::uint64_t fingerprint) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(fingerprint));
  return text;
}

}  // namespace ink
