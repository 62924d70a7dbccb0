#pragma once
// Where the camera's output field goes: on the canvas in camera view (fitted, with the frame
// and safe-area guides over the picture) and in a rendered frame (the field filling the output).
#include "core/anim/camera_output.hpp"
#include "core/render/overlay.hpp"
#include "core/render/render_data.hpp"

namespace ink {

/// Fraction of the canvas the fitted field fills along its tighter side: room for the guides.
inline constexpr double kFieldFitFill = 0.92;

/// The view of a rendered frame: the field fills width x height output px, pixel ratio 1.
View outputView(const CameraOutput& output);

/// `canvas` (its size, pixel ratio and rotation kept) panned and zoomed so the field sits
/// centred and whole on it.
View fieldFittedView(const CameraOutput& output, const View& canvas);

/// Camera view's guides, in picture px, added to `overlay`: the paper outside the field dimmed,
/// the field's frame, and the safe areas when the output shows them.
void addFieldGuides(const CameraOutput& output, const View& view, Overlay& overlay);

}  // namespace ink
