#pragma once
// A small rigged character for the level-2 tests: a torso bone along +x at the origin and an
// arm bone in front of it (at depth `armZ`), each carrying a part of two one-segment curves,
// plus one curve no bone carries; whole-model extremes at yaw 0 and 90.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/frame/frame_evaluator.hpp"
#include "core/doc/document_model.hpp"
#include "core/rig/bone_property.hpp"

namespace ink::test {

/// A one-segment curve from `a` to `b` (handles at the thirds), widths 2..3.
inline Stroke segment(std::string id, Vec2 a, Vec2 b) {
  Stroke s;
  s.id = std::move(id);
  const float w[4] = {2, 2.5f, 2.75f, 3}, al[4] = {1, 1, 1, 1};
  s.path.append({{a, a + (b - a) / 3.0, a + (b - a) * (2.0 / 3), b}}, w, al);
  return s;
}

inline Bone bone(std::string id, glm::dvec3 head, double length, std::string parent = "") {
  Bone b;
  b.id = std::move(id);
  b.name = b.id;
  b.head = head;
  b.length = length;
  b.parentId = std::move(parent);
  return b;
}

inline BoneBinding bindPart(std::string part, std::string bone) {
  BoneBinding b;
  b.partId = std::move(part);
  b.boneId = std::move(bone);
  return b;
}

/// Curves of one whole-model extreme at `yaw` (the shapes change with the view), in the drawing
/// order torso, arm, unbound.
inline std::vector<Stroke> characterCurves(double yaw) {
  const double k = std::cos(yaw * M_PI / 180);
  return {segment("t0", {0, -20}, {100 * k, -20}), segment("t1", {0, 20}, {100 * k, 25}),
          segment("a0", {0, 45}, {90 * k, 40}),   segment("a1", {0, 55}, {95 * k, 60}),
          segment("u0", {-30, -60}, {-10, -70})};
}

inline DocumentModel character(double armZ = -40) {
  DocumentModel m = makeDocumentModel("m", "character");
  m.parts = {{"torso", "torso", {"t0", "t1"}}, {"arm", "arm", {"a0", "a1"}}};
  for (double yaw : {0.0, 90.0}) {
    Extreme e;
    e.id = yaw == 0 ? "e0" : "e90";
    e.coords = {yaw, 0};
    e.curves = characterCurves(yaw);
    m.extremes.push_back(e);
  }
  m.skeleton.bones = {bone("b1", {0, 0, 0}, 100), bone("b2", {0, 50, armZ}, 100)};
  m.skeleton.bindings = {bindPart("torso", "b1"), bindPart("arm", "b2")};
  return m;
}

inline Instance instanceOf(std::string model, glm::dvec3 at = {0, 0, 0}) {
  Instance i;
  i.id = "i1";
  i.modelId = std::move(model);
  i.position = at;
  return i;
}

/// The strokes of one curve id in a frame's drawing (nullptr if not drawn).
inline const Stroke* strokeOf(const EvaluatedFrame& f, const std::string& id) {
  for (const Stroke& s : f.drawing)
    if (s.id == id) return &s;
  return nullptr;
}

/// True when `front` comes after `back` in a back-to-front order of part ids.
inline bool drawnInFront(const std::vector<std::string>& order, const std::string& front, const std::string& back) {
  auto f = std::find(order.begin(), order.end(), front), b = std::find(order.begin(), order.end(), back);
  return f != order.end() && b != order.end() && f > b;
}

}  // namespace ink::test
