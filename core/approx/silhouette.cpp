// Silhouettes: each object's contour loops (contour.hpp), every point tested against the
// facing triangles of all objects on a grid over the view (view_grid.hpp), the loops cut into
// visible runs whose ends are found by bisection, runs ranked by length per object.
#include "core/approx/silhouette.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/approx/contour.hpp"
#include "core/approx/view_grid.hpp"
#include "core/stroke/closing.hpp"
#include "core/stroke/online_fitter.hpp"

namespace ink {

namespace {

// How much an object's own surface may lie in front of its contour and still not hide it:
// the contour runs through triangles seen edge-on, so the faceted surface beside it is nearer
// than the smooth contour by up to about half the longest edge around (in view). Folds hide by
// far more than that. Other objects hide by any amount beyond rounding.
constexpr double kSelfMarginEdges = 1.0;
constexpr double kOtherMargin = 1e-6;  // share of the larger margin

struct Posed {
  std::vector<ContourLoop> loops;
  std::vector<double> reach;  // per triangle: its longest edge in view
  std::vector<std::array<std::uint32_t, 3>> local;  // neighbours, when the mesh lacks them
};

struct Runs {
  const ViewGrid& grid;
  std::uint32_t object;
  const ApproxMesh& mesh;
  const Posed& posed;
  std::vector<SilhouetteRun>& out;

  double marginAt(const ContourPoint& p) const {
    if (p.triangle >= posed.reach.size()) return 0;
    const auto& nb = posed.local.empty() ? mesh.neighbours : posed.local;
    double m = posed.reach[p.triangle];
    for (std::uint32_t t : nb[p.triangle])
      if (t != kNoNeighbour) m = std::max(m, posed.reach[t]);
    return kSelfMarginEdges * m;
  }
  bool visible(const glm::dvec3& v, double margin) const {
    return !grid.covered({v.x, v.y}, v.z, object, margin, kOtherMargin * margin);
  }

  // The last visible point between a visible a and a hidden b (straight between them).
  glm::dvec3 edgeOfView(glm::dvec3 a, glm::dvec3 b, double margin) const {
    for (int i = 0; i < 8; ++i) {
      const glm::dvec3 m = (a + b) / 2.0;
      (visible(m, margin) ? a : b) = m;
    }
    return a;
  }

  void cut(const ContourLoop& loop) {
    const std::size_t n = loop.points.size();
    std::vector<char> seen(n);
    std::vector<double> margin(n);
    std::size_t hidden = n;
    for (std::size_t i = 0; i < n; ++i) {
      margin[i] = marginAt(loop.points[i]);
      seen[i] = visible(loop.points[i].view, margin[i]);
      if (!seen[i] && hidden == n) hidden = i;
    }
    if (hidden == n) {  // all visible
      emit(loop, 0, n, loop.closed);
      return;
    }
    // Start just after a hidden point, so a closed loop's run across the seam stays whole.
    const std::size_t first = loop.closed ? hidden + 1 : 0;
    std::vector<glm::dvec2> run;
    auto at = [&](std::size_t k) { return (first + k) % n; };
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = at(k), before = at(k + n - 1);
      if (seen[i]) {
        if (run.empty() && (loop.closed || k > 0)) {
          const glm::dvec3 e = edgeOfView(loop.points[i].view, loop.points[before].view, std::max(margin[i], margin[before]));
          run.push_back({e.x, e.y});
        }
        run.push_back({loop.points[i].view.x, loop.points[i].view.y});
      } else if (!run.empty()) {
        const glm::dvec3 e = edgeOfView(loop.points[before].view, loop.points[i].view, std::max(margin[i], margin[before]));
        run.push_back({e.x, e.y});
        push(std::move(run), false);
        run.clear();
      }
    }
    if (!run.empty()) push(std::move(run), false);
  }

  void emit(const ContourLoop& loop, std::size_t from, std::size_t to, bool closed) {
    std::vector<glm::dvec2> pts;
    for (std::size_t i = from; i < to; ++i) pts.push_back({loop.points[i].view.x, loop.points[i].view.y});
    push(std::move(pts), closed);
  }

  void push(std::vector<glm::dvec2> pts, bool closed) {
    SilhouetteRun r;
    r.object = object;
    r.closed = closed;
    r.points = std::move(pts);
    out.push_back(std::move(r));
  }
};

double runLength(const SilhouetteRun& r) {
  double l = 0;
  for (std::size_t i = 1; i < r.points.size(); ++i) l += glm::length(r.points[i] - r.points[i - 1]);
  if (r.closed && r.points.size() > 2) l += glm::length(r.points.front() - r.points.back());
  return l;
}

}  // namespace

std::vector<SilhouetteRun> silhouettes(const std::vector<PosedObject>& objects, double minLength) {
  std::vector<Posed> posed(objects.size());
  std::vector<ViewGrid::Triangle> facing;
  std::vector<glm::dvec3> view;
  for (std::uint32_t i = 0; i < objects.size(); ++i) {
    const ApproxMesh* mesh = objects[i].mesh;
    if (!mesh || mesh->triangles.empty() || !usable(objects[i].place)) continue;
    view.resize(mesh->vertices.size());
    for (std::size_t k = 0; k < view.size(); ++k) view[k] = objects[i].place.point(glm::dvec3(mesh->vertices[k]));
    posed[i].loops = contourLoops(*mesh, objects[i].place);
    if (mesh->neighbours.size() != mesh->triangles.size()) posed[i].local = neighboursOf(mesh->triangles);
    posed[i].reach.reserve(mesh->triangles.size());
    for (const auto& t : mesh->triangles) {
      const glm::dvec3 a = view[t[0]], b = view[t[1]], c = view[t[2]];
      posed[i].reach.push_back(std::sqrt(std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)})));
      if (glm::cross(b - a, c - a).z < 0) facing.push_back({a, b, c, i});
    }
  }
  ViewGrid grid;
  grid.build(std::move(facing));
  std::vector<SilhouetteRun> all;
  for (std::uint32_t i = 0; i < objects.size(); ++i) {
    std::vector<SilhouetteRun> mine;
    if (!objects[i].mesh || posed[i].reach.empty()) continue;
    Runs runs{grid, i, *objects[i].mesh, posed[i], mine};
    for (const ContourLoop& loop : posed[i].loops) runs.cut(loop);
    std::vector<std::pair<double, std::size_t>> byLength;
    for (std::size_t k = 0; k < mine.size(); ++k) {
      const double l = runLength(mine[k]);
      if (l >= minLength && mine[k].points.size() >= 2) byLength.push_back({-l, k});
    }
    std::stable_sort(byLength.begin(), byLength.end());
    for (std::size_t r = 0; r < byLength.size(); ++r) {
      mine[byLength[r].second].rank = std::uint32_t(r);
      all.push_back(std::move(mine[byLength[r].second]));
    }
  }
  return all;
}

StrokePath fitSilhouette(const SilhouetteRun& run, double tolerance, float width) {
  std::vector<Sample> samples;
  double time = 0;
  for (const glm::dvec2& p : run.points) samples.push_back({p.x, p.y, 1.0f, 0, 0, time++});
  if (run.closed && !run.points.empty()) samples.push_back({run.points[0].x, run.points[0].y, 1.0f, 0, 0, time});
  FitSettings settings;
  settings.tolerance = std::max(tolerance, 0.01);
  PressureCurve constant;
  constant.enabled = false;
  constant.maxWidth = width;
  constant.minWidth = width;
  StrokePath path = fitBatch(samples, settings, constant, Device::Mouse);
  if (run.closed) closePath(path);
  return path;
}

}  // namespace ink
