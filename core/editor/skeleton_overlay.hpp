#pragma once
// The skeleton drawn over the canvas: bones as tapered shapes from head to tail (rest frames
// seen in the drawing plane, x and y), joints as circles, the selected bone highlighted; the
// weights of bound control points; a posed instance's bones on the screen.
#include <string>
#include <vector>

#include "core/doc/document_model.hpp"
#include "core/render/overlay.hpp"
#include "core/rig/forward_kinematics.hpp"
#include "core/rig/rigged_model.hpp"

namespace ink {

/// `frames` by bone index; `cssToScene` scales the shapes so they look the same at any zoom.
void drawSkeleton(const Skeleton& skeleton, const std::vector<BoneFrame>& frames, const std::string& selected,
                  double cssToScene, Overlay& out);
/// One bone from `head` to `tail` (scene px).
void drawBone(Vec2 head, Vec2 tail, bool highlighted, double cssToScene, Overlay& out);
/// Every control point of `curves` that a binding of `model`'s skeleton holds, coloured from
/// blue (all its bone) to red (all its second bone).
void drawWeights(const DocumentModel& model, const std::vector<Stroke>& curves, Overlay& out);
/// The share of the second bone at `at` along the binding's bone (0 head, 1 tail).
double secondWeightAt(const BoneBinding& binding, double at);
void drawScreenBones(const std::vector<ScreenBone>& bones, const std::string& selected, double cssToScene,
                     Overlay& out);

}  // namespace ink
