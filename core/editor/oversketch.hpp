#pragma once
// Oversketch: correcting a line by drawing over it, as on paper, by rules an animator can
// predict (and sees before pen-up: the pen tool highlights the stroke a match names).
//
// Distances are on screen, so the same hand movement means the same thing at every zoom. For
// an old stroke S, reach = max(half S's widest width on screen + 3 CSS px, 4 CSS px): a pen
// this close to S's centre line is on S's ink or touching it.
// A new stroke N is matched only against strokes S with the same colour (alpha included, to
// 1/255), brush kind and tip, that are visible and keep raw samples. Strokes are tried from the
// top of the drawing order down; the first that matches wins; none: N is a stroke of its own.
//
// Replace (N corrects a part of S):
// - N runs along S: N is probed at 64 points evenly spaced along it; both ends and at least
//   90% of the probes lie within reach of S, and at 80% of the probes N's direction agrees
//   with S's nearby direction within 30 degrees, all in the same sense (N may be drawn either
//   way along S, but consistently);
// - the part of S between where N's ends meet it is at least 16 CSS px long (and the reach
//   twice), and between half and twice N's length;
// - S goes on beyond that part by at least max(4 * reach, 15% of S's length) in all: a line
//   drawn along (nearly) the whole of another is a new line beside it (hatching), not a redraw;
// - a closed S is corrected along any part, also across its seam; it stays closed.
// S's samples before that part, N's samples (in S's direction), and S's samples after it are
// spliced; over a ramp of min(3 * reach, a third of N) at each joined end N is pulled onto S
// (smoothstep weight), so the splice has no step.
//
// Extend (N goes on from an end of S):
// - S is open, N is at least 6 CSS px long and starts (pen-down) within reach of S's last
//   sample (appended) or first sample (prepended, N reversed);
// - N leaves in the end's direction: N's first stretch and S's last stretch at that end (each
//   max(8 CSS px, 3 * reach) long) differ by at most 60 degrees. Going back along S is not an
//   extension.
// The extended stroke closes if its ends then meet (closing.hpp).
//
// Never: across a different colour, brush kind or tip; into a small closed stroke N lies inside
// (S closed and at most 150 CSS px across on screen, every probe of N inside S's outline, and N
// on average off S's ink, i.e. farther than half S's width from its centre line): a pupil
// drawn in an eye is always its own stroke; a correction of the eye's outline crosses or
// follows its line. Alt at pen-down or the Oversketch toggle off draws a plain stroke.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/doc/document.hpp"
#include "core/editor/stroke_extents.hpp"
#include "core/geom/vec2.hpp"

namespace ink {

class Polyline;

enum class OversketchKind { Replace, ExtendEnd, ExtendStart };

/// What a new stroke would do to an old one: the decision alone, cheap enough for every batch.
struct OversketchMatch {
  std::size_t strokeIndex = 0;  // S, in the drawing's order
  std::string strokeId;
  OversketchKind kind = OversketchKind::Replace;
  bool reversed = false;      // N runs against S's direction (Replace) or is prepended
  double fromArc = 0, toArc = 0;  // the part of S replaced, arc length along its raw samples
                                  // (fromArc > toArc: across a closed S's seam); for an
                                  // extension both sit at the end extended
  double reach = 0;           // scene px
};

/// The new stroke being drawn: its raw samples (scene px), its style, and how many scene px one
/// CSS px is at the current zoom.
struct DrawnStroke {
  const std::vector<Sample>& samples;
  const StrokeStyle& style;
  double scenePerCss = 1;
};

/// The strokes a new stroke begun at `penDown` could oversketch (same ink, visible, raw samples,
/// `penDown` within their extent grown by their reach: both kinds need N's first sample within
/// reach of S), measured once for the stroke, with their segments binned (segment_grid.hpp);
/// match() then decides for the samples drawn so far in a few cells per probe. Valid while the
/// strokes are unchanged (the pen tool builds it again when the document's revision moves).
class OversketchSearch {
 public:
  OversketchSearch(const std::vector<Stroke>& strokes, const std::vector<StrokeExtent>& extents,
                   Vec2 penDown, const StrokeStyle& style, double scenePerCss);
  ~OversketchSearch();
  OversketchSearch(OversketchSearch&&) noexcept;
  OversketchSearch& operator=(OversketchSearch&&) noexcept;
  /// The match of the rules above for N = `drawn` (whose first sample is `penDown`), or none.
  std::optional<OversketchMatch> match(const std::vector<Sample>& drawn) const;

 private:
  struct Candidate;
  std::vector<Candidate> candidates_;  // topmost first
  double scenePerCss_ = 1;
  mutable std::unique_ptr<Polyline> drawn_;  // the stroke being drawn, measured so far
  mutable Vec2 drawnLast_{0, 0};             // its last sample when last measured
};

/// One search for one stroke: OversketchSearch from its first sample, then match.
std::optional<OversketchMatch> findOversketch(const std::vector<Stroke>& strokes,
                                              const std::vector<StrokeExtent>& extents,
                                              const DrawnStroke& drawn);

/// S's new raw samples (scene px, ms increasing) for a match found for these samples.
std::vector<Sample> oversketchSamples(const Stroke& s, const OversketchMatch& m,
                                      const std::vector<Sample>& drawn);

/// Whether a and b paint alike for oversketch: colour (to 1/255), brush kind and tip.
bool sameInk(const StrokeStyle& a, const StrokeStyle& b);

/// How close a pen must be to a stroke of widest width `maxWidth` (scene px) to be on it.
double oversketchReach(double maxWidth, double scenePerCss);

}  // namespace ink
