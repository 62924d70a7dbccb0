#pragma once
// A small face for the expression tests: a head outline (a circle: a sphere's silhouette from
// any yaw), a mouth and brows lying on the sphere's front, seen from yaw Y and pitch X by
// projecting their 3D points, so a hint at another viewpoint is a true turn of the neutral, and
// an emotion is a 3D change of the features whose projection is the ground truth at any view.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/face/emotion_channels.hpp"
#include "core/model/model.hpp"

namespace ink::test::viewpoints {

inline constexpr double kHeadRadius = 100;

struct P3 {
  double x, y, z;
};

/// A 3D point of the face (x right, y down, on the sphere's front) as seen from yaw, pitch
/// (degrees), the head rolled by `roll` degrees in the picture (a head tilted sideways).
inline Vec2 seen(P3 p, double yaw, double pitch, double roll = 0) {
  const double a = yaw * M_PI / 180, b = pitch * M_PI / 180, r = roll * M_PI / 180;
  const double x = p.x * std::cos(a) + p.z * std::sin(a), z = -p.x * std::sin(a) + p.z * std::cos(a);
  const double y = p.y * std::cos(b) - z * std::sin(b);
  return {x * std::cos(r) - y * std::sin(r), x * std::sin(r) + y * std::cos(r)};
}

/// On the sphere's surface at (x, y) of the front view.
inline P3 onHead(double x, double y) {
  return {x, y, std::sqrt(std::max(0.0, kHeadRadius * kHeadRadius - x * x - y * y))};
}

/// A stroke through joints, control points a third of the way along each chord.
inline Stroke curveThrough(std::string id, const std::vector<Vec2>& joints, float width = 3.0f) {
  Stroke s;
  s.id = std::move(id);
  for (std::size_t i = 0; i + 1 < joints.size(); ++i) {
    const Vec2 a = joints[i], d = joints[i + 1];
    const float w[4] = {width, width + 0.5f, width + 0.5f, width};
    const float al[4] = {1, 1, 1, 1};
    s.path.append({{a, a + (d - a) / 3.0, d - (d - a) / 3.0, d}}, w, al);
  }
  return s;
}

/// How the features move for an emotion, in the face's 3D (front-view) coordinates.
using Emotion = std::function<P3(P3)>;
inline P3 neutralFace(P3 p) { return p; }
/// Corners up and out: a smile of the mouth.
inline P3 smile(P3 p) {
  const double u = p.x / 40;
  return onHead(p.x * 1.15, p.y - 14 * u * u);
}
/// Brows raised.
inline P3 surprise(P3 p) { return p.y < 0 ? onHead(p.x, p.y - 12) : p; }

/// The face's curves at (yaw, pitch) with `emotion` applied: head outline, upper and lower
/// lip, left and right brow.
inline std::vector<Stroke> faceCurves(double yaw, double pitch, const Emotion& emotion = neutralFace, double roll = 0) {
  std::vector<Vec2> outline;
  for (int k = 0; k <= 8; ++k) {
    const double t = 2 * M_PI * k / 8;
    outline.push_back({kHeadRadius * std::cos(t), kHeadRadius * std::sin(t)});
  }
  Stroke head = curveThrough("head", outline, 4.0f);
  head.closed = true;
  auto through = [&](std::string id, const std::vector<P3>& pts) {
    std::vector<Vec2> joints;
    for (P3 p : pts) joints.push_back(seen(emotion(p), yaw, pitch, roll));
    return curveThrough(std::move(id), joints);
  };
  std::vector<P3> upper, lower, left, right;
  for (double x : {-40.0, -20.0, 0.0, 20.0, 40.0}) {
    upper.push_back(onHead(x, 50));
    lower.push_back(onHead(x, 50 + 12 * (1 - (x / 40) * (x / 40))));
  }
  for (double x : {-55.0, -35.0, -15.0}) left.push_back(onHead(x, -40 - 4 * (1 - std::abs(x + 35) / 20)));
  for (double x : {15.0, 35.0, 55.0}) right.push_back(onHead(x, -40 - 4 * (1 - std::abs(x - 35) / 20)));
  return {head, through("lipUp", upper), through("lipLow", lower), through("browL", left), through("browR", right)};
}

/// The face model: yaw, pitch, then the given emotion channels (name, parts), no extremes.
inline Model faceModel(const std::vector<std::pair<std::string, std::vector<std::string>>>& emotions) {
  Model m = makeModel("face", "Face");
  m.parts = {{"head", "head", {"head"}}, {"mouth", "mouth", {"lipUp", "lipLow"}}, {"brows", "brows", {"browL", "browR"}}};
  int n = 0;
  for (const auto& [name, parts] : emotions) {
    Channel c;
    c.id = "c" + std::to_string(++n);
    c.name = name;
    c.min = kNeutralDegree, c.max = kFullDegree, c.defaultValue = kNeutralDegree;
    c.partIds = parts;
    m.channels.push_back(c);
  }
  return m;
}

/// Coordinates on the model's channels: yaw, pitch, and one degree per emotion channel.
inline std::vector<double> at(const Model& m, double yaw, double pitch, std::vector<double> degrees = {}) {
  std::vector<double> c{yaw, pitch};
  degrees.resize(m.channels.size() - 2, 0.0);
  c.insert(c.end(), degrees.begin(), degrees.end());
  return c;
}

inline void addExtreme(Model& m, std::string id, std::vector<double> coords, std::vector<Stroke> curves) {
  m.extremes.push_back(Extreme{std::move(id), std::move(coords), std::move(curves)});
}

inline const Stroke* strokeOf(const Extreme& e, const std::string& id) {
  for (const Stroke& s : e.curves)
    if (s.id == id) return &s;
  return nullptr;
}

}  // namespace ink::test::viewpoints
