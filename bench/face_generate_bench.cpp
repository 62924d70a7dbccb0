// Expressions for new viewpoints (docs/faces.md): generating 20 versions (5 emotions x 4 hints)
// of a 5-part face of 60 curves; budget <= 5 ms natively, wasm <= 1.5x. The same kernel runs
// natively and as wasm under node (scripts/bench gives the ratio).
#include <cmath>

#include "bench/harness.hpp"
#include "core/commands/expression_edits.hpp"
#include "core/face/expression_generation.hpp"

namespace {

using namespace ink;

constexpr int kParts = 5, kCurvesPerPart = 12, kSegments = 4, kSamples = 40, kEmotions = 5;

// A feature's curve: an arc of kSegments cubics about the part's place, seen from yaw (x
// foreshortened, slid toward the cheek) and pitch, bent by the emotion's `lift`.
Stroke featureCurve(int part, int curve, double yaw, double pitch, double lift) {
  const double a = yaw * M_PI / 180, b = pitch * M_PI / 180;
  const Vec2 centre{-60.0 + 30.0 * part, -40.0 + 20.0 * (part % 3)};
  auto at = [&](double u) {
    const double x = centre.x + 18 * std::cos(u + curve) + 2 * curve, y = centre.y + 8 * std::sin(u) + 3 * curve - lift * u * u;
    const double z = std::sqrt(std::max(0.0, 120.0 * 120.0 - x * x - y * y));
    const double xs = x * std::cos(a) + z * std::sin(a), zs = -x * std::sin(a) + z * std::cos(a);
    return Vec2{xs, y * std::cos(b) - zs * std::sin(b)};
  };
  Stroke s;
  s.id = "p" + std::to_string(part) + "c" + std::to_string(curve);
  for (int k = 0; k < kSegments; ++k) {
    const double u0 = double(k) / kSegments, u1 = double(k + 1) / kSegments;
    const float w[4] = {2, 3, 3, 2}, al[4] = {1, 1, 1, 1};
    s.path.append({{at(u0), at(u0 + (u1 - u0) / 3), at(u1 - (u1 - u0) / 3), at(u1)}}, w, al);
  }
  for (int i = 0; i < kSamples; ++i) {
    const Vec2 p = at(double(i) / (kSamples - 1));
    s.samples.push_back(Sample{p.x, p.y, 0.6f, 0, 0, double(i) * 8});
  }
  return s;
}

std::vector<Stroke> face(double yaw, double pitch, int emotion) {
  std::vector<Stroke> out;
  for (int p = 0; p < kParts; ++p)
    for (int c = 0; c < kCurvesPerPart; ++c) out.push_back(featureCurve(p, c, yaw, pitch, emotion < 0 ? 0 : 4.0 + 3 * emotion));
  return out;
}

DocumentModel faceModel() {
  DocumentModel m = makeDocumentModel("face", "Face");
  for (int p = 0; p < kParts; ++p) {
    Part part{"part" + std::to_string(p), "part " + std::to_string(p), {}};
    for (int c = 0; c < kCurvesPerPart; ++c) part.curveIds.push_back("p" + std::to_string(p) + "c" + std::to_string(c));
    m.parts.push_back(part);
  }
  for (int e = 0; e < kEmotions; ++e) {
    Channel c{"c" + std::to_string(e), "emotion " + std::to_string(e), ChannelKind::Custom, 0, 100, 0, {}};
    for (const Part& p : m.parts) c.partIds.push_back(p.id);
    m.channels.push_back(c);
  }
  auto coords = [&](double yaw, double pitch, int emotion) {
    std::vector<double> c{yaw, pitch};
    c.resize(2 + kEmotions, 0.0);
    if (emotion >= 0) c[2 + emotion] = 100;
    return c;
  };
  int id = 0;
  auto add = [&](double yaw, double pitch, int emotion) {
    m.extremes.push_back(Extreme{"e" + std::to_string(id++), coords(yaw, pitch, emotion), face(yaw, pitch, emotion)});
  };
  add(0, 0, -1);
  for (int e = 0; e < kEmotions; ++e) add(0, 0, e);
  add(30, 0, -1), add(60, 0, -1), add(90, 0, -1), add(0, 30, -1);  // four hints, one a tilt
  return m;
}

static bench::Register generation("face_generate", [](std::vector<bench::Figure>& out) {
  const DocumentModel model = faceModel();
  std::size_t made = 0;
  auto robust = bench::timeRuns([&] { made = generateExpressions(model, ExpressionMethod::Robust).made.size(); }, 300, 5);
  out.push_back({"face_generate.robust", bench::median(robust) / 1000.0, "ms",
                 "generateExpressions, robust: " + std::to_string(made) + " versions of a 5-part face of 60 curves (5 emotions x 4 hints), median"});
  auto ratio = bench::timeRuns([&] { made = generateExpressions(model, ExpressionMethod::Ratio).made.size(); }, 300, 5);
  out.push_back({"face_generate.ratio", bench::median(ratio) / 1000.0, "ms", "the same with the ratio form (eq. 6.6), median"});
  Document doc;
  doc.models.push_back(model);
  auto command = bench::timeRuns([&] { made = planGenerateExpressions(doc, "face", ExpressionMethod::Robust).value().report.made.size(); }, 300, 5);
  out.push_back({"face_generate.command", bench::median(command) / 1000.0, "ms",
                 "planGenerateExpressions: the same as one undoable edit (" + std::to_string(made) + " extremes inserted), median"});
});

}  // namespace
