#include "approx_fixtures.hpp"

#include <algorithm>
#include <cmath>

#include "gas_fixtures.hpp"

namespace ink::test {

Stroke closedCircle(const std::string& id, double cx, double cy, double r) {
  // The kappa of a quarter circle (0.552 r) rounded to eighths, exact in binary: every point
  // reads back as the very double written.
  const double k = std::round(0.552 * r * 8) / 8;
  Stroke s;
  s.id = id;
  s.fit.fitterVersion = 1;
  s.closed = true;
  s.path.points = {{cx + r, cy},     {cx + r, cy + k}, {cx + k, cy + r}, {cx, cy + r},     {cx - k, cy + r},
                   {cx - r, cy + k}, {cx - r, cy},     {cx - r, cy - k}, {cx - k, cy - r}, {cx, cy - r},
                   {cx + k, cy - r}, {cx + r, cy - k}, {cx + r, cy}};
  s.path.widths.assign(13, 2);
  s.path.alphas.assign(13, 1);
  return s;
}

namespace {

Stroke curve(const std::string& id, double x, double y) {
  Stroke s;
  s.id = id;
  s.fit.fitterVersion = 1;
  s.path.points = {{x, y}, {x + 30, y}, {x + 60, y + 15}, {x + 90, y}};
  s.path.widths = {2, 2, 2, 2};
  s.path.alphas = {1, 1, 1, 1};
  return s;
}

SurfaceParticle particle(std::uint32_t object, glm::vec3 at, glm::vec3 normal, float radius, float opacity, float angle) {
  SurfaceParticle p;
  p.object = object;
  p.position = at;
  p.normal = normal;
  p.radius = radius;
  p.opacity = opacity;
  p.angle = angle;
  return p;
}

}  // namespace

DocumentModel approxModel() {
  DocumentModel m = makeDocumentModel("m1000", "Head");
  m.parts = {{"p1005", "Head", {"s1003"}}};
  m.extremes.push_back({"e1001", {0, 0}, {curve("s1003", 50, 50), curve("s1004", 60, 120)}, {}, {}});
  m.extremes.push_back({"e1002", {40, 0}, {curve("s1003", 55, 50), curve("s1004", 65, 120)}, {}, {}});
  ApproxSpec& a = m.approx;
  a.pivot = {100, 100, 0};
  ApproxObject head;
  head.id = "o1006";
  head.name = "head";
  head.source = closedCircle("s1007", 100, 100, 60);
  ApproxObject nose;
  nose.id = "o1008";
  nose.name = "nose";
  nose.shape = ApproxShape::Inflated;
  nose.depth = 0.5;
  nose.source = closedCircle("s1009", 100, 120, 12);
  nose.source.style.color = Rgba{0.5f, 0.25f, 0, 1};
  a.objects = {head, nose};
  ApproxPose turned;
  turned.extremeId = "e1002";
  turned.model = {{5, -2.5, 0}, {40, 10, -5}, {1, 1, 1}};
  turned.objects = {{{0, 0, 0}, {0, 0, 0}, {1.25, 1, 0.75}}, {{3, 1.5, -20}, {0, 15, 0}, {1, 1, 1}}};
  a.poses = {turned};
  PaintStroke beard;
  beard.id = "s1010";
  beard.primitive = "s1003";
  beard.style.color = Rgba{0.25f, 0.125f, 0, 0.75f};
  beard.style.brush.kind = BrushKind::Paint;
  beard.particles = {particle(0, {90, 140, -40}, {0, 0, -1}, 3.5f, 0.75f, 0.5f),
                     particle(0, {160, 100, 0}, {1, 0, 0}, 2, 1, -1.25f),
                     particle(1, {100, 120, -6}, {0, -1, 0}, 1.5f, 0.5f, 0)};
  PaintStroke spots;
  spots.id = "s1011";
  spots.style.brush.kind = BrushKind::Air;
  spots.particles = {particle(0, {100, 40, 0}, {0, -1, 0}, 4, 0.25f, 3)};
  a.paint = {beard, spots};
  a.silhouettes = {{"o1006", 0, "s1003"}};
  return m;
}

Document formatElevenDocument() {
  Document d = formatTenDocument();
  d.models.push_back(approxModel());
  d.nextId = std::max<std::uint64_t>(d.nextId, 1012);
  return d;
}

}  // namespace ink::test
