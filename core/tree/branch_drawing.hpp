#pragma once
// DrawBranch and DrawFoliage on real in-betweens (dissertation 8.4.2-8.4.3, Listings 8.2 and
// 8.3), one branch at a time: the element's in-between at the branch's view angles, its anatomy,
// aligned upright and scaled so its mean width is the branch's, flattened, its widths set by
// age, its height stretched to the projected length and placed on the projected base and tip.
// The connection to the parent and the body's redrawing come after every branch is placed
// (core/tree/tree_drawing.hpp): finishBranch.
#include <cstddef>
#include <vector>

#include "core/stroke/stroke.hpp"
#include "core/tree/branch_anatomy.hpp"
#include "core/tree/branch_sides.hpp"
#include "core/tree/tree_repository.hpp"
#include "core/tree/tree_view.hpp"

namespace ink {

/// One branch drawn, in picture px (screen-aligned scene px, as a model instance's strokes).
struct DrawnBranch {
  bool drawn = false;             // in front of the camera, finite, with length
  std::vector<Stroke> strokes;    // its drawing; the first `strokeCount` are this frame's
  std::size_t strokeCount = 0;
  AnatomyInDrawing anatomy;       // where its sides and body are in `strokes`
  BranchSides sides;              // placed, foot first (when anatomy.hasSides())
  std::vector<Stroke> foliage;    // its foliage's drawing, placed; the first `foliageCount`
  std::size_t foliageCount = 0;
};

/// The widths of a branch in picture px: w_age and w_(age-1) (core/tree/branch_widths.hpp)
/// times the picture scale at its middle.
struct BranchWidths {
  double lower = 0, upper = 0;
};

/// The line weight a drawing scaled by `scale` gets at picture scale `pictureScale`: the
/// animator's lines follow the drawing down to a third of their drawn weight at that depth,
/// and never grow beyond it, so twigs keep visible lines and a trunk drawn thin is not inked
/// heavily.
double lineScale(double scale, double pictureScale);

/// The picture direction a branch's drawing points along: its projected base to tip, or where
/// that has no length (seen end-on) the drawing's up turned by the view's roll.
Vec2 branchDirection(const BranchInView& view);

/// DrawBranch up to the connection: `element`'s in-between at the branch's view angles into
/// out.strokes (memory reused), aligned, scaled, flattened, widths set, placed: the midline
/// exactly on the projected base to tip, the widths across it. A drawing without two side
/// curves is placed as a whole (its control points' box: the bottom centre on the base, the top
/// centre on the tip). `coords` is scratch. The sides' and the body's strokes keep the
/// in-between's points until finishBranch gives them theirs from the placed sides.
void drawBranch(const TreeElement& element, const BranchInView& view, BranchWidths widths, DrawnBranch& out,
                std::vector<double>& coords);

/// How firmly a branch holds its children's feet at its top: 1, falling smoothly to 0 as it
/// turns end-on (its projected length below 0.35 of its unforeshortened picture length), where
/// its top's corners spin about its tip as the camera moves.
double jointFirmness(const BranchInView& view, double length);

/// The last steps once the sides are connected: the side curves take the sides' points and
/// the body is redrawn from them (left foot to top, across, right top to foot, closed).
void finishBranch(DrawnBranch& branch);

/// DrawFoliage: `element`'s in-between at the branch's view angles, scaled whole to
/// `foliageScale` branch lengths (the projected length, or half the branch's unforeshortened
/// picture length where that is more, so foliage seen end-on does not vanish), centred on the
/// branch's projected middle and turned along it; into out.foliage.
void drawFoliage(const TreeElement& element, const BranchInView& view, double branchLength, double foliageScale,
                 DrawnBranch& out, std::vector<double>& coords);

/// A branch as a stick (no branch drawing in the repository): one open stroke from base to tip,
/// `widths` wide at its ends, dark brown.
void drawStick(const BranchInView& view, BranchWidths widths, Stroke& out);

}  // namespace ink
