#pragma once
// Oversketch: correcting a line by drawing over it, as on paper.
//
// Rules (D = the "near" distance: max(10 CSS px in scene px, the old stroke's widest width)):
// - Replace: the new stroke starts and ends within D of the same existing stroke S, at least
//   80% of its samples lie within 3D of S, and the stretch of S between its two ends is at least
//   half the new stroke's length and longer than D (so a small loop or scribble on a line stays a
//   stroke of its own). The ends map to arc-length positions s0, s1 on S's raw samples; a stroke
//   drawn against S's direction is reversed first. S's samples before s0, the new samples, and
//   S's samples after s1 are spliced.
// - Extend: the new stroke starts within D of S's last sample (or ends within D of its first
//   one, or either of those reversed) and its other end is not near S (unless it is near S's
//   other end: that closes the shape). S's samples up to where the new stroke meets it are
//   followed by the new samples.
// - Blend: over a ramp of min(3D, a third of the new stroke) at each joined end, the new samples
//   are pulled toward S (smoothstep weight, 1 at the join), so the splice has no step.
// - The topmost qualifying stroke wins; strokes without raw samples are never oversketched.
// The caller refits the spliced samples with S's fit settings and keeps S's id and style.
#include <optional>
#include <vector>

#include "core/doc/document.hpp"
#include "core/editor/stroke_extents.hpp"

namespace ink {

enum class OversketchKind { Replace, ExtendEnd, ExtendStart };

struct Oversketch {
  std::size_t strokeIndex = 0;  // the stroke S that is corrected
  OversketchKind kind = OversketchKind::Replace;
  std::vector<Sample> samples;  // S's new raw samples (scene px, ms from its start)
};

/// `drawn`: the new stroke's raw samples (scene px); `nearScenePx`: 10 CSS px in scene px;
/// `extents`: the strokes' extents, index for index (strokes not reaching the drawn stroke's
/// ends are passed over without a closer look).
std::optional<Oversketch> findOversketch(const std::vector<Stroke>& strokes,
                                         const std::vector<StrokeExtent>& extents,
                                         const std::vector<Sample>& drawn, double nearScenePx);

}  // namespace ink
