#include "face_fixtures.hpp"

#include "core/face/emotion_channels.hpp"
#include "tree_fixtures.hpp"

namespace ink::test {

namespace {
// A one-segment curve from (x, y), lifted by `lift` at its middle: enough to tell versions apart.
Stroke faceCurve(const std::string& id, double x, double y, double lift) {
  Stroke s;
  s.id = id;
  s.fit.fitterVersion = 1;
  s.path.points = {{x, y}, {x + 10, y - lift}, {x + 20, y - lift}, {x + 30, y}};
  s.path.widths = {1.5f, 2, 2, 1.5f};
  s.path.alphas = {1, 1, 1, 1};
  return s;
}

Extreme faceExtreme(std::string id, double yaw, double smile, double squint, double mouthLift, double shift) {
  return {std::move(id),
          {yaw, 0, smile, squint},
          {faceCurve("s961", 0 + shift, 0, 0), faceCurve("s962", 40 + shift, 0, 0), faceCurve("s963", 20 + shift, 40, mouthLift)},
          {},
          {}};
}
}  // namespace

DocumentModel faceModel() {
  DocumentModel m = makeDocumentModel("m960", "Face");
  m.channels.push_back({"c964", "smile", ChannelKind::Custom, kNeutralDegree, kFullDegree, kNeutralDegree, {"p965"}});
  m.channels.push_back({"c966", "squint", ChannelKind::Custom, kNeutralDegree, kFullDegree, kNeutralDegree, {"p967"}});
  m.parts = {{"p965", "mouth", {"s963"}}, {"p967", "eyes", {"s961", "s962"}}};
  m.extremes.push_back(faceExtreme("e968", 0, 0, 0, 0, 0));
  m.extremes.push_back(faceExtreme("e969", 30, 0, 0, 0, 5));
  m.extremes.push_back(faceExtreme("e970", 0, 100, 0, 8, 0));
  Extreme generated = faceExtreme("e971", 30, 100, 0, 7.5, 5);
  generated.generated = GeneratedExpression{"c964", 0x0123456789abcdefull};
  m.extremes.push_back(std::move(generated));
  m.emotionGroups.push_back({"g972", "cheeky", {{"c964", 70}, {"c966", 30.5}}});
  return m;
}

Document formatNineDocument() {
  Document d = formatEightDocument();
  d.models.push_back(faceModel());
  d.scene.instances.push_back({"i973", "m960", {-300, 0, 1200}, {}, {{"channel:c964", 40}}});
  Key a, b;
  a.frame = 0, a.value = 0, a.interpolation = KeyInterpolation::Linear;
  b.frame = 24, b.value = 100;
  d.timeline.tracks.push_back({{"i973", "channel:c964"}, {a, b}});
  d.nextId = std::max<std::uint64_t>(d.nextId, 974);
  return d;
}

}  // namespace ink::test
