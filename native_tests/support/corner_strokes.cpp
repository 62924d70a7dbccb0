#include "native_tests/support/corner_strokes.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace ink::test {

std::vector<Sample> drawPolyline(const std::vector<Vec2>& corners, const PenMotion& motion) {
  std::vector<Sample> out;
  if (corners.empty()) return out;
  std::vector<double> arc{0.0};
  for (std::size_t i = 1; i < corners.size(); ++i)
    arc.push_back(arc.back() + glm::distance(corners[i - 1], corners[i]));
  double total = arc.back();
  std::mt19937 rng(motion.seed);
  std::normal_distribution<double> jitter(0.0, 1.0);
  auto speedAt = [&](double s) {
    double nearest = 1e300;
    for (double a : arc) nearest = std::min(nearest, std::abs(a - s));
    double f = std::min(1.0, nearest / motion.ramp);
    return motion.slowSpeed + (motion.fastSpeed - motion.slowSpeed) * f;
  };
  constexpr double kStepMs = 4.0;
  double s = 0.0, t = 0.0;
  std::size_t leg = 0;
  while (true) {
    while (leg + 2 < arc.size() && s > arc[leg + 1]) ++leg;
    double f = arc[leg + 1] > arc[leg] ? (s - arc[leg]) / (arc[leg + 1] - arc[leg]) : 0.0;
    Vec2 p = glm::mix(corners[leg], corners[leg + 1], std::clamp(f, 0.0, 1.0));
    Sample sample;
    sample.x = p.x + motion.noise * jitter(rng);
    sample.y = p.y + motion.noise * jitter(rng);
    sample.pressure = float(0.35 + 0.4 * std::sin(3.14159265358979 * std::min(1.0, s / total)));
    sample.time = t;
    out.push_back(sample);
    if (s >= total) break;
    // Land exactly on the next vertex rather than cut the corner.
    double next = s + speedAt(s) * kStepMs;
    std::size_t nextVertex = leg + 1;
    while (nextVertex < arc.size() && arc[nextVertex] <= s) ++nextVertex;
    if (nextVertex < arc.size() && next > arc[nextVertex]) next = arc[nextVertex];
    s = std::min(next, total);
    t += kStepMs;
  }
  return out;
}

std::vector<Vec2> zigZag() {
  std::vector<Vec2> v;
  for (int k = 0; k <= 8; ++k) v.push_back(Vec2{100.0 + 40.0 * k, k % 2 ? 160.0 : 100.0});
  return v;
}

namespace {

std::vector<Vec2> scaled(std::vector<Vec2> v, Vec2 at, double size) {
  for (Vec2& p : v) p = at + p * size;
  return v;
}

std::vector<Vec2> star() {
  std::vector<Vec2> v;
  for (int k = 0; k <= 5; ++k) {
    double a = -3.14159265358979 / 2 + k * 4.0 * 3.14159265358979 / 5.0;
    v.push_back(Vec2{300 + 90 * std::cos(a), 300 + 90 * std::sin(a)});
  }
  return v;
}

std::vector<Vec2> hatching() {
  std::vector<Vec2> v;
  for (int k = 0; k < 9; ++k) v.push_back(Vec2{k % 2 ? 220.0 : 100.0, 100.0 + 7.0 * k});
  return v;
}

CornerStroke make(std::string name, const std::vector<Vec2>& corners, PenMotion motion = {}) {
  return {std::move(name), drawPolyline(corners, motion), int(corners.size()) - 1};
}

}  // namespace

const std::vector<CornerStroke>& cornerStrokes() {
  static const std::vector<CornerStroke> strokes = [] {
    PenMotion noisy;
    noisy.noise = 0.35;
    PenMotion steady;  // no slowing down into corners: few samples at each
    steady.slowSpeed = steady.fastSpeed;
    // Letters on a 100 px body (y down), each one stroke as a letterer draws it.
    std::vector<Vec2> M{{0, 1}, {0, 0}, {0.4, 0.7}, {0.8, 0}, {0.8, 1}};
    std::vector<Vec2> I{{0, 0}, {0, 1}};
    std::vector<Vec2> N{{0, 1}, {0, 0}, {0.7, 1}, {0.7, 0}};
    std::vector<Vec2> K{{0.6, 0}, {0, 0.55}, {0.65, 1}};
    std::vector<Vec2> W{{0, 0}, {0.25, 1}, {0.5, 0.3}, {0.75, 1}, {1, 0}};
    std::vector<Vec2> Z{{0, 0}, {0.7, 0}, {0, 1}, {0.75, 1}};
    Vec2 at{200, 200};
    std::vector<CornerStroke> out{
        make("zigzag", zigZag()),
        make("zigzagNoisy", zigZag(), noisy),
        make("zigzagSteady", zigZag(), steady),
        make("M", scaled(M, at, 100)),
        make("I", scaled(I, at, 100)),
        make("N", scaled(N, at, 100)),
        make("K", scaled(K, at, 100)),
        make("W", scaled(W, at, 100)),
        make("Z", scaled(Z, at, 100)),
        make("Mnoisy", scaled(M, at, 100), noisy),
        make("Wnoisy", scaled(W, at, 100), noisy),
        make("Znoisy", scaled(Z, at, 100), noisy),
        make("star", star()),
        make("starNoisy", star(), noisy),
        make("hatching", hatching()),
        make("hatchingNoisy", hatching(), noisy),
    };
    return out;
  }();
  return strokes;
}

}  // namespace ink::test
