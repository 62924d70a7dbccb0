#include "face_models.hpp"

#include <gtest/gtest.h>

#include "core/face/emotion_channels.hpp"

namespace ink::test {

Stroke faceLine(const std::string& id, double x, double y, double lift, float width) {
  Stroke s;
  s.id = id;
  s.path.points = {{x, y}, {x + 10, y - lift}, {x + 20, y - lift}, {x + 30, y}};
  s.path.widths = {width, width, width, width};
  s.path.alphas = {1, 1, 1, 1};
  return s;
}

namespace {
Extreme version(const std::string& id, double yaw, double smile, double frown, double squint) {
  // Each emotion moves its own part's curve its own way; yaw shifts everything right.
  const double shift = yaw / 3;
  const double mouthLift = 8 * smile / 100 - 6 * frown / 100;
  const double mouthDrop = 4 * frown / 100;
  const double eyeLift = -3 * squint / 100;
  return {id,
          {yaw, 0, smile, frown, squint},
          {faceLine("h1", shift, 0, 20, 3), faceLine("m1", 10 + shift, 40 + mouthDrop, mouthLift, 2 + float(smile) / 50),
           faceLine("y1", 5 + shift, 15, 2 + eyeLift)},
          {},
          {}};
}
}  // namespace

Model face(bool drawn40) {
  Model m = makeModel("m1", "face");
  m.channels.push_back({"smile", "smile", ChannelKind::Custom, kNeutralDegree, kFullDegree, kNeutralDegree, {"mouth"}});
  m.channels.push_back({"frown", "frown", ChannelKind::Custom, kNeutralDegree, kFullDegree, kNeutralDegree, {"mouth"}});
  m.channels.push_back({"squint", "squint", ChannelKind::Custom, kNeutralDegree, kFullDegree, kNeutralDegree, {"eyes"}});
  m.parts = {{"mouth", "Mouth", {"m1"}}, {"eyes", "Eyes", {"y1"}}};
  int n = 0;
  for (double yaw : {0.0, 90.0}) {
    m.extremes.push_back(version("e" + std::to_string(++n), yaw, 0, 0, 0));
    m.extremes.push_back(version("e" + std::to_string(++n), yaw, 100, 0, 0));
    m.extremes.push_back(version("e" + std::to_string(++n), yaw, 0, 100, 0));
    m.extremes.push_back(version("e" + std::to_string(++n), yaw, 0, 0, 100));
  }
  if (drawn40) {
    Extreme e = version("e40", 0, 40, 0, 0);
    // Not the blend: the animator drew the 40 % smile lopsided.
    e.curves[1] = faceLine("m1", 10, 40, 1, 2.8f);
    e.curves[1].path.points[1].y -= 7;
    m.extremes.push_back(e);
  }
  return m;
}

const Extreme& extremeAt(const Model& m, double yaw, double smile, double frown, double squint) {
  for (const Extreme& e : m.extremes)
    if (e.coords == std::vector<double>{yaw, 0, smile, frown, squint}) return e;
  ADD_FAILURE() << "no extreme at yaw " << yaw << ", " << smile << ", " << frown << ", " << squint;
  static const Extreme none;
  return none;
}

const Stroke& curveOf(const std::vector<Stroke>& drawing, const std::string& id) {
  for (const Stroke& s : drawing)
    if (s.id == id) return s;
  ADD_FAILURE() << "no curve " << id;
  static const Stroke none;
  return none;
}

}  // namespace ink::test
