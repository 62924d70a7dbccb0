#pragma once
// Test helper: a face model with three facial emotion channels on three parts (smile on the
// mouth, brows up on the brows, squint on the eyes) and one channel of the whole model, drawn
// once at neutral; and a document holding it with one instance. Tests of emotion groups (the
// degrees, not the drawing) build on it.
#include "core/doc/document.hpp"

namespace ink::test {

inline DocumentModel threeEmotionFace(const std::string& id = "m1") {
  DocumentModel m = makeDocumentModel(id, "face");
  m.parts = {{"p1", "mouth", {"s1"}}, {"p2", "brows", {"s2"}}, {"p3", "eyes", {"s3"}}};
  m.channels.push_back({"c1", "smile", ChannelKind::Custom, 0, 100, 0, {"p1"}});
  m.channels.push_back({"c2", "brows up", ChannelKind::Custom, 0, 100, 0, {"p2"}});
  m.channels.push_back({"c3", "squint", ChannelKind::Custom, 0, 100, 0, {"p3"}});
  m.channels.push_back({"c4", "jaw open", ChannelKind::Custom, 0, 1, 0, {}});
  Extreme neutral;
  neutral.id = "e1";
  neutral.coords = {0, 0, 0, 0, 0, 0};
  for (int i = 1; i <= 3; ++i) {
    Stroke s;
    s.id = "s" + std::to_string(i);
    s.path.points = {{0, 10.0 * i}, {20, 10.0 * i}};
    s.path.widths = {2, 2};
    s.path.alphas = {1, 1};
    neutral.curves.push_back(s);
  }
  m.extremes.push_back(neutral);
  return m;
}

/// A document with the face (m1) and one instance of it (i1).
inline Document threeEmotionFaceScene() {
  Document doc;
  doc.models.push_back(threeEmotionFace());
  Instance in;
  in.id = "i1";
  in.modelId = "m1";
  doc.scene.instances.push_back(in);
  doc.nextId = 20;
  return doc;
}

}  // namespace ink::test
