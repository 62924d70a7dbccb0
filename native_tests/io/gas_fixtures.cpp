#include "gas_fixtures.hpp"

#include "face_fixtures.hpp"

namespace ink::test {

namespace {
// A one-segment curve from (x, y) to (x + dx, y + dy), bowed sideways by `bow` (dx and dy
// multiples of 3, so every point is on the file's grid).
Stroke pathCurve(const std::string& id, double x, double y, double dx, double dy, double bow) {
  Stroke s;
  s.id = id;
  s.fit.fitterVersion = 1;
  s.path.points = {{x, y}, {x + dx / 3 + bow, y + dy / 3}, {x + 2 * dx / 3 + bow, y + 2 * dy / 3}, {x + dx, y + dy}};
  s.path.widths = {2, 2, 2, 2};
  s.path.alphas = {1, 1, 1, 1};
  return s;
}

// A closed round blob of radius r about the origin (a puff, a piece of foam).
Stroke blob(const std::string& id, double r, float alpha) {
  Stroke s;
  s.id = id;
  s.fit.fitterVersion = 1;
  s.closed = true;
  s.style.fill = Rgba{0.9f, 0.9f, 0.92f, 1};
  s.path.points = {{0, -r}, {r, -r}, {r, r}, {0, r}, {-r, r}, {-r, -r}, {0, -r}};
  s.path.widths = {2, 2, 2, 2, 2, 2, 2};
  s.path.alphas = {alpha, alpha, alpha, alpha, alpha, alpha, alpha};
  return s;
}

DocumentModel puff() {
  DocumentModel m = makeDocumentModel("m975", "Puff");
  m.channels.push_back({"age", "Age", ChannelKind::Custom, 0, 100, 0, {}});
  m.extremes.push_back({"e977", {0, 0, 0}, {blob("s978", 10, 1)}, {}, {}});
  m.extremes.push_back({"e979", {0, 0, 100}, {blob("s978", 30, 0.25f)}, {}, {}});
  return m;
}

DocumentModel foam() {
  DocumentModel m = makeDocumentModel("m976", "Foam");
  m.extremes.push_back({"e990", {0, 0}, {blob("s991", 6, 1)}, {}, {}});
  return m;
}
}  // namespace

DocumentModel phenomenonModel() {
  DocumentModel m = makeDocumentModel("m980", "Chimney smoke");
  m.channels.push_back({"age", "Age", ChannelKind::Custom, 0, 100, 0, {}});
  m.parts = {{"p981", "Boundary A", {"s984"}}, {"p982", "Boundary B", {"s985"}}, {"p983", "Acceleration", {"s986"}}};
  auto extreme = [](std::string id, double age, double bend) {
    return Extreme{std::move(id),
                   {0, 0, age},
                   {pathCurve("s984", -10, 0, bend, -300, 20), pathCurve("s985", 10, 0, bend, -300, 40),
                    pathCurve("s986", 0, 400, 210, bend == 0 ? -60 : -90, 0)},
                   {},
                   {}};
  };
  m.extremes.push_back(extreme("e987", 0, 0));
  m.extremes.push_back(extreme("e988", 100, 90));
  GasSpec& g = m.gas;
  g.isGas = true;
  g.boundaryA = "p981";
  g.boundaryB = "p982";
  g.acceleration = "p983";
  g.emission = GasEmission::Count;
  g.rate = 12.5;
  g.count = 40;
  g.replaceFinished = false;
  g.startSeconds = -2.5;
  g.stopSeconds = 30.25;
  g.speed = 150.125;
  g.accelerationHeight = 80.5;
  g.depthScale = 0.75;
  g.speedDeviation = 0.3;
  g.orientationDeviation = 22.5;
  g.massDeviation = 0.125;
  g.massInfluence = 40.5;
  g.size = 1.25;
  g.alignToFlow = true;
  g.components = {"m975"};
  g.speedlines = {"m975"};
  g.speedlineShare = 0.1;
  g.afterPhysics = {"m976"};
  g.outlines = GasOutlines::Each;
  g.bucketDepth = 12.5;
  g.seed = 18'446'744'073'709'551'615ull;  // 2^64 - 1: a seed a double could not hold
  g.physics = {true, 900.5, 120.25, 0.55, 0.7, 2.5};
  return m;
}

Document formatTenDocument() {
  Document d = formatNineDocument();
  d.models.push_back(puff());
  d.models.push_back(foam());
  d.models.push_back(phenomenonModel());
  d.scene.instances.push_back({"i989", "m980", {100, 200, 0}, {}, {{"channel:age", 50}}});
  d.nextId = std::max<std::uint64_t>(d.nextId, 992);
  return d;
}

}  // namespace ink::test
