#pragma once
// Repository models for the tree suites and the benchmark: a branch drawn upright (two wavy
// sides, a filled body, a bark mark) and a foliage element (a filled cloud and a leaf mark),
// each with extremes at 4 yaws x 3 pitches whose shapes change with the view. No GoogleTest.
#include <cmath>
#include <string>
#include <vector>

#include <memory>

#include "core/doc/document_model.hpp"
#include "core/model/inbetween_cache.hpp"
#include "core/tree/tree_repository.hpp"

namespace ink::tree_test {

/// A stroke through `points` (3n + 1 control points), `width` wide everywhere.
inline Stroke curve(std::string id, std::vector<Vec2> points, float width, bool closed = false) {
  Stroke s;
  s.id = std::move(id);
  s.path.points = std::move(points);
  s.path.widths.assign(s.path.points.size(), width);
  s.path.alphas.assign(s.path.points.size(), 1.0f);
  s.closed = closed;
  s.style.color = Rgba{0.15f, 0.1f, 0.05f, 1};
  return s;
}

/// The branch seen from (yaw, pitch): 200 px tall from its foot at (0, 0), about 40 px wide at
/// the foot and 28 at the top, drawn leaning a little (the alignment's work), its sides wavier
/// from the side. `variant` 1 is a knobblier branch.
inline std::vector<Stroke> branchDrawing(double yaw, double pitch, int variant) {
  const double side = std::sin(yaw * M_PI / 180), lift = pitch / 90;
  const double wave = 3 + 2 * std::abs(side) + 2 * variant, lean = 6 + 3 * lift;
  const double foot = 20 + 2 * variant, top = 14 - 2 * lift;
  const auto x = [&](double t, double sign) {
    return sign * (foot + (top - foot) * t) + lean * t + wave * std::sin(2 * M_PI * t) * (sign > 0 ? 1 : 0.7);
  };
  const auto sidePoints = [&](double sign) {
    std::vector<Vec2> p;
    for (int k = 0; k <= 6; ++k) p.push_back({x(k / 6.0, sign), -200 * k / 6.0});
    return p;
  };
  const std::vector<Vec2> left = sidePoints(-1), right = sidePoints(1);
  const std::vector<Vec2> rightTopDown(right.rbegin(), right.rend());  // drawn from the top down
  // The body's outline: up the left side, across the top, down the right, across the foot.
  std::vector<Vec2> body = left;
  const auto straight = [&](Vec2 a) {
    const Vec2 f = body.back();
    body.push_back(f + (a - f) / 3.0);
    body.push_back(f + (a - f) * (2.0 / 3.0));
    body.push_back(a);
  };
  straight(right.back());
  for (std::size_t k = right.size() - 1; k-- > 0;) body.push_back(right[k]);
  straight(left.front());
  Stroke fill = curve("body", body, 0.5f, true);
  fill.style.fill = Rgba{0.55f, 0.36f, 0.2f, 1};
  std::vector<Stroke> out;
  out.push_back(std::move(fill));
  out.push_back(curve("left", left, 3));
  out.push_back(curve("right", rightTopDown, 3));
  out.push_back(curve("bark", {{-4 + lean * 0.4, -70}, {-1, -80}, {2, -90}, {3 + lean * 0.5, -100}}, 1.5f));
  return out;
}

/// Foliage seen from (yaw, pitch): a cloud about 120 x 100 px standing on (0, 0), filled, and
/// a leaf mark inside. `variant` 1 is rounder.
inline std::vector<Stroke> foliageDrawing(double yaw, double pitch, int variant) {
  const double w = 60 + 10 * std::cos(yaw * M_PI / 90) + 8 * variant, h = 50 + 6 * (pitch / 90);
  const double bump = 0.55 + 0.1 * variant;
  std::vector<Vec2> p;
  // Four quarter arcs of an ellipse centred at (0, -h), with bumps (the handles pushed out).
  const Vec2 c{0, -h};
  const Vec2 e[4] = {{w, 0}, {0, -h}, {-w, 0}, {0, h}};
  p.push_back(c + e[0]);
  for (int q = 0; q < 4; ++q) {
    const Vec2 a = e[q], b = e[(q + 1) % 4];
    p.push_back(c + a + b * bump);
    p.push_back(c + b + a * bump);
    p.push_back(c + b);
  }
  Stroke cloud = curve("cloud", p, 3, true);
  cloud.style.fill = Rgba{0.25f, 0.55f, 0.2f, 1};
  std::vector<Stroke> out;
  out.push_back(std::move(cloud));
  out.push_back(curve("leaf", {{-20, -h}, {-10, -h - 12}, {10, -h - 12}, {20, -h}}, 2));
  return out;
}

template <class Drawing>
DocumentModel elementModel(std::string id, TreeRole role, Drawing drawing, int variant) {
  DocumentModel m = makeDocumentModel(id, id);
  m.treeRole = role;
  int e = 0;
  for (double yaw : {0.0, 90.0, 180.0, 270.0})
    for (double pitch : {-45.0, 0.0, 45.0}) {
      Extreme x;
      x.id = "e" + std::to_string(e++);
      x.coords = {yaw, pitch};
      x.curves = drawing(yaw, pitch, variant);
      m.extremes.push_back(std::move(x));
    }
  return m;
}

inline DocumentModel branchModel(std::string id, int variant = 0) {
  return elementModel(std::move(id), TreeRole::Branch, branchDrawing, variant);
}
inline DocumentModel foliageModel(std::string id, int variant = 0) {
  return elementModel(std::move(id), TreeRole::Foliage, foliageDrawing, variant);
}

/// Models made elements of a repository, their caches owned here.
struct Repository {
  std::vector<DocumentModel> models;
  std::vector<std::unique_ptr<InbetweenCache>> caches;
  TreeRepository elements;
  explicit Repository(std::vector<DocumentModel> ms) : models(std::move(ms)) {
    for (const DocumentModel& m : models) {
      caches.push_back(std::make_unique<InbetweenCache>());
      caches.back()->build(m);
      const bool branch = m.treeRole == TreeRole::Branch;
      (branch ? elements.branches : elements.foliage).push_back(treeElement(m, *caches.back(), branch));
    }
  }
};

}  // namespace ink::tree_test
