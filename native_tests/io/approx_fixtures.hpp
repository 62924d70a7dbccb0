#pragma once
// A document with approximate 3D models (format 11): the v10 fixture plus a head model with
// two objects (an Auto circle and an inflated blob at depth 0.5), two extremes of which the
// second poses the model and both objects, two paint strokes (one after a curve, one on top)
// and a silhouette record; every value on the file's grids, normals unit along the axes.
#include "core/doc/document.hpp"

namespace ink::test {

/// The model of formatElevenDocument() (id "m1000"): extremes "e1001" (at rest) and "e1002"
/// (yaw 40: posed), curves "s1003" (the head's outline) and "s1004".
DocumentModel approxModel();
/// A closed circle of radius r about (cx, cy): 4 segments, 13 points on the file's grid.
Stroke closedCircle(const std::string& id, double cx, double cy, double r);
/// Everything format 11 added (the v11 example).
Document formatElevenDocument();

}  // namespace ink::test
