// Approximate 3D models' budgets (issue 14): building an object from a 300-sample free sketch
// at the default detail (<= 20 ms native), and the silhouettes of a head of some 5,000
// triangles in one view, its nose and eyes in front of it, its ears partly behind (<= 2 ms).
#include <cmath>

#include "bench/harness.hpp"
#include "core/approx/approx_mesh.hpp"
#include "core/approx/object_pose.hpp"
#include "core/approx/silhouette.hpp"
#include "core/stroke/online_fitter.hpp"

namespace {

using namespace ink;

// A closed free form as a hand draws it: a lopsided bean with a dent, 300 pen samples.
Stroke freeSketch(Vec2 centre, double size, int samples = 300) {
  Stroke s;
  s.closed = true;
  for (int i = 0; i <= samples; ++i) {
    const double t = 2 * M_PI * (i % samples) / samples;
    const double r = size * (1 + 0.25 * std::cos(2 * t) - 0.18 * std::sin(3 * t) + 0.01 * std::sin(37 * t));
    s.samples.push_back({centre.x + 1.3 * r * std::cos(t), centre.y + r * std::sin(t), 0.6f, 0, 0, i * 4.0});
  }
  s.style.pressure.enabled = false;
  s.path = fitBatch(s.samples, s.fit, s.style.pressure, Device::Pen);
  return s;
}

Stroke ellipseStroke(Vec2 centre, double a, double b) {
  Stroke s;
  s.closed = true;
  for (int i = 0; i <= 120; ++i) {
    const double t = 2 * M_PI * (i % 120) / 120;
    s.samples.push_back({centre.x + a * std::cos(t), centre.y + b * std::sin(t), 0.6f, 0, 0, i * 4.0});
  }
  s.path = fitBatch(s.samples, s.fit, s.style.pressure, Device::Pen);
  return s;
}

ApproxObject object(Stroke source) {
  ApproxObject o;
  o.id = "o";
  o.source = std::move(source);
  return o;
}

static bench::Register build("approx/build_300", [](std::vector<bench::Figure>& out) {
  const ApproxObject o = object(freeSketch({400, 300}, 120));
  const auto first = buildApproxObject(o);
  const std::size_t triangles = first ? first.value().triangles.size() : 0;
  const bool ellipsoid = first && first.value().ellipsoid;
  const auto runs = bench::timeRuns([&] { (void)buildApproxObject(o); }, 300, 10);
  out.push_back({"approx.build_300", bench::median(runs) / 1000, "ms",
                 "buildApproxObject of a 300-sample free closed sketch at the default detail (" +
                     std::to_string(triangles) + " triangles, " + (ellipsoid ? "ellipsoid!" : "inflated") + "), median"});
});

static bench::Register outlines("approx/silhouettes_5k", [](std::vector<bench::Figure>& out) {
  // Head, nose, two eyes, two ears: the fig. 5.5 head of ellipses, the head inflated from a free
  // form so both kinds of mesh are in it.
  struct Part { Stroke source; std::size_t detail; glm::dvec3 move; };
  const std::vector<Part> parts{
      {freeSketch({0, 0}, 100), 2600, {0, 0, 0}},
      {ellipseStroke({0, 30}, 25, 40), 800, {0, 0, -90}},
      {ellipseStroke({-40, -30}, 15, 12), 400, {0, 0, -80}},
      {ellipseStroke({40, -30}, 15, 12), 400, {0, 0, -80}},
      {ellipseStroke({-140, 0}, 30, 50), 550, {0, 0, 20}},
      {ellipseStroke({140, 0}, 30, 50), 550, {0, 0, 20}}};
  std::vector<ApproxMesh> meshes;
  ApproxPose pose;
  pose.model.rotate = {30, 15, 5};
  for (const Part& p : parts) {
    meshes.push_back(buildApproxObject(object(p.source), p.detail).value());
    Transform3 t;
    t.translate = p.move;
    pose.objects.push_back(t);
  }
  std::vector<PosedObject> posed;
  std::size_t triangles = 0;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    posed.push_back({&meshes[i], objectToView(pose, i, glm::dvec3(meshes[i].centre), {0, 0, 0})});
    triangles += meshes[i].triangles.size();
  }
  std::size_t count = silhouettes(posed).size();
  const auto runs = bench::timeRuns([&] { count = silhouettes(posed).size(); }, 300, 20);
  out.push_back({"approx.silhouettes_5k", bench::median(runs) / 1000, "ms",
                 "silhouettes() of a head of 6 objects, " + std::to_string(triangles) + " triangles, one view, " +
                     std::to_string(count) + " visible runs, median"});
});

}  // namespace
