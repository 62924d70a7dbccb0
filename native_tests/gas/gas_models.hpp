#pragma once
// Component models for the gas suites and the benchmark: a smoke puff (a filled round cloud
// and an open curl inside it) whose age extremes grow it, and a drop (a filled teardrop
// pointing up) seen from the front and the side. No GoogleTest.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/doc/document_model.hpp"
#include "core/gas/gas_drawing.hpp"
#include "core/model/inbetween_cache.hpp"

namespace ink::gas_test {

inline Stroke curve(std::string id, std::vector<Vec2> points, float width, bool closed = false) {
  Stroke s;
  s.id = std::move(id);
  s.path.points = std::move(points);
  s.path.widths.assign(s.path.points.size(), width);
  s.path.alphas.assign(s.path.points.size(), 1.0f);
  s.closed = closed;
  s.style.color = Rgba{0.2f, 0.2f, 0.25f, 1};
  return s;
}

/// A circle of radius `r` about `c`, four cubic quarters (13 control points).
inline std::vector<Vec2> circle(Vec2 c, double r) {
  const double k = 0.5523 * r;
  return {c + Vec2{r, 0},  c + Vec2{r, k},   c + Vec2{k, r},   c + Vec2{0, r},   c + Vec2{-k, r},
          c + Vec2{-r, k}, c + Vec2{-r, 0},  c + Vec2{-r, -k}, c + Vec2{-k, -r}, c + Vec2{0, -r},
          c + Vec2{k, -r}, c + Vec2{r, -k},  c + Vec2{r, 0}};
}

/// The puff at one age: a filled cloud of radius `r` centred on its origin (outline 3 px
/// wide), fill alpha `alpha`, and a curl inside.
inline std::vector<Stroke> puffDrawing(double r, float alpha) {
  Stroke cloud = curve("cloud", circle({0, 0}, r), 3, true);
  cloud.style.fill = Rgba{0.9f, 0.9f, 0.92f, alpha};
  cloud.style.color.a = alpha;
  std::vector<Stroke> out;
  out.push_back(std::move(cloud));
  out.push_back(curve("curl", {{-r / 2, 0}, {-r / 4, -r / 3}, {r / 4, -r / 3}, {r / 2, 0}}, 1.5f));
  return out;
}

/// A puff over yaw, pitch and age (0..100): radius 10 at age 0, 30 at age 100, fading.
/// `withAge` false: no age channel, one extreme of radius 10.
inline DocumentModel puffModel(std::string id, bool withAge = true) {
  DocumentModel m = makeDocumentModel(id, id);
  if (withAge) {
    Channel age;
    age.id = "age";
    age.name = "Age";
    age.min = 0;
    age.max = 100;
    m.channels.push_back(age);
  }
  const int ages = withAge ? 2 : 1;
  for (int a = 0; a < ages; ++a) {
    Extreme x;
    x.id = "age" + std::to_string(a);
    x.coords = withAge ? std::vector<double>{0, 0, a * 100.0} : std::vector<double>{0, 0};
    x.curves = puffDrawing(a == 0 ? 10 : 30, a == 0 ? 1.0f : 0.2f);
    m.extremes.push_back(std::move(x));
  }
  return m;
}

/// A drop pointing up (the drawing's -y) from its origin: a filled closed teardrop 12 px tall
/// seen from the front (yaw 0), 6 px wide; from the side (yaw 90) 18 px wide.
inline DocumentModel dropModel(std::string id) {
  DocumentModel m = makeDocumentModel(id, id);
  for (double yaw : {0.0, 90.0, 180.0, 270.0}) {
    const double w = (yaw == 90 || yaw == 270) ? 9 : 3;
    Extreme x;
    x.id = "y" + std::to_string(int(yaw));
    x.coords = {yaw, 0};
    Stroke s = curve("drop", {{0, -12}, {w, -6}, {w, 0}, {0, 0}, {-w, 0}, {-w, -6}, {0, -12}}, 1, true);
    s.style.fill = Rgba{0.3f, 0.5f, 0.9f, 1};
    x.curves.push_back(std::move(s));
    m.extremes.push_back(std::move(x));
  }
  return m;
}

/// A phenomenon: channels yaw, pitch and age (0..100), parts "a", "b", "acc", one extreme at
/// rest whose boundaries run straight up 200 px from its origin, 40 px apart (no acceleration
/// curve: constant speed); its spec lists `components`. 20 particles a second at 200 px/s, a
/// life of one second (no speed deviation).
inline DocumentModel phenomenonModel(std::string id, std::vector<std::string> components) {
  DocumentModel m = makeDocumentModel(id, id);
  Channel age;
  age.id = "age";
  age.name = "Age";
  age.min = 0;
  age.max = 100;
  m.channels.push_back(age);
  m.parts = {{"a", "Boundary A", {id + ".a"}}, {"b", "Boundary B", {id + ".b"}}, {"acc", "Acceleration", {}}};
  Extreme x;
  x.id = "rest";
  x.coords = {0, 0, 0};
  x.curves = {curve(id + ".a", {{-20, 0}, {-20, -200.0 / 3}, {-20, -400.0 / 3}, {-20, -200}}, 2),
              curve(id + ".b", {{20, 0}, {20, -200.0 / 3}, {20, -400.0 / 3}, {20, -200}}, 2)};
  m.extremes.push_back(std::move(x));
  m.gas.isGas = true;
  m.gas.boundaryA = "a";
  m.gas.boundaryB = "b";
  m.gas.acceleration = "acc";
  m.gas.components = std::move(components);
  m.gas.speedDeviation = 0;
  return m;
}

/// Models made components of a repository, their caches owned here.
struct Repository {
  std::vector<DocumentModel> models;
  std::vector<std::unique_ptr<InbetweenCache>> caches;
  GasRepository components;
  explicit Repository(std::vector<DocumentModel> ms) : models(std::move(ms)) {
    for (const DocumentModel& m : models) {
      caches.push_back(std::make_unique<InbetweenCache>());
      caches.back()->build(m);
      components.push_back(gasComponent(m, *caches.back()));
    }
  }
};

/// A particle on its path at (x, y, z), model px.
inline GasParticle particleAt(double x, double y, double z, std::uint64_t number = 0) {
  GasParticle p;
  p.number = number;
  p.position = {x, y, z};
  return p;
}

/// One phenomenon instance of a block: its spec, particles and component lists (repository
/// indices), placed at depth 1000, scale 1.
struct Block {
  GasSpec spec;
  std::vector<GasParticle> particles;
  std::vector<std::int32_t> components{0}, speedlines{0}, afterPhysics;
  GasInstanceToDraw instance() const {
    GasInstanceToDraw d;
    d.spec = &spec;
    d.particles = particles;
    d.components = components;
    d.speedlines = speedlines;
    d.afterPhysics = afterPhysics;
    d.placement.depth = 1000;
    return d;
  }
};

/// The bounding box of strokes' control points: {min x, min y, max x, max y}.
inline std::vector<double> boxOf(const std::vector<Stroke>& strokes, std::size_t first, std::size_t count) {
  std::vector<double> b{1e300, 1e300, -1e300, -1e300};
  for (std::size_t i = first; i < first + count; ++i)
    for (Vec2 q : strokes[i].path.points) {
      b[0] = std::min(b[0], q.x);
      b[1] = std::min(b[1], q.y);
      b[2] = std::max(b[2], q.x);
      b[3] = std::max(b[3], q.y);
    }
  return b;
}

}  // namespace ink::gas_test
