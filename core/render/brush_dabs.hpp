#pragma once
// The dabs of brush strokes, kept per stroke like the tessellated outlines: a stroke's dabs are
// generated (core/brush/dab.hpp) only when its content changes, and reused otherwise.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/brush/dab.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// Whether `s` is painted with dabs (a paint or air brush) instead of a tessellated outline.
inline bool paintsWithDabs(const Stroke& s) { return s.style.brush.kind != BrushKind::Solid; }

/// 64-bit content key of a brush stroke's dabs: its render key (path, widths, alphas, colour)
/// plus the brush style, the pressure curve and the airbrush flow (with its in-between weights).
std::uint64_t brushDabKey(const Stroke& s);

/// What the last update did (for tests and benchmarks).
struct DabRebuild {
  std::size_t generated = 0;  // strokes whose dabs were generated anew
  std::size_t reused = 0;     // strokes whose cached dabs were used
};

class BrushDabCache {
 public:
  /// Starts an update: strokes looked up until end() are the ones kept.
  void begin();
  /// The dabs of `s`, whose brushDabKey is `key`: from the cache when a stroke with that key was
  /// seen in the previous update, else generated.
  const std::vector<Dab>& dabsOf(const Stroke& s, std::uint64_t key);
  /// Forgets the dabs of strokes not looked up since begin().
  void end();
  const DabRebuild& lastRebuild() const { return stats_; }

 private:
  struct Entry {
    std::vector<Dab> dabs;
    std::uint64_t used = 0;  // update in which it was last looked up
  };
  std::unordered_map<std::uint64_t, Entry> entries_;
  std::uint64_t update_ = 0;
  DabRebuild stats_;
};

}  // namespace ink
